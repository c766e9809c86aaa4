//! The multi-object measure δ̂_i = Σ_{k≥i} o_i(Ω_k) (22) for every joint in O(n) (26), (31),
//! and every gradient ∇δ̂_i in O(n²) (32)-(36).

use faultline_composite::check::{self, Input};
use faultline_composite::{outboard_moments_of, JointErrors, Outboard};
use faultline_kinematics::{Frames, JointKind};
use faultline_moments::Moments;
use nalgebra::Vector3;

use crate::error::Result;
use crate::phi::Phi;

/// Reusable scratch memory for the measures of one chain: nothing allocates per call.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    /// The outboard quantities of the last call, `outboard[i-1]` for joint i (world axes).
    pub outboard: Vec<Outboard>,
}

impl Workspace {
    /// Scratch memory for an n-joint chain.
    ///
    /// ```
    /// let ws = faultline_measures::Workspace::new(7);
    /// assert!(ws.check(7).is_ok() && ws.check(6).is_err());
    /// ```
    pub fn new(n: usize) -> Self {
        Workspace { outboard: vec![Outboard::ZERO; n] }
    }

    /// Checks that this workspace was made for an n-joint chain (Pinocchio's
    /// `checkData`): every measure calls it at the door.
    pub fn check(&self, n: usize) -> Result<()> {
        Ok(check::length(Input::Workspace, n, self.outboard.len())?)
    }
}

/// The measures of every joint: `value[i-1]` = δ̂_i (or o_i) for joint i, and row-major
/// n × n `gradient[(i-1)*n + (j-1)]` = ∂δ̂_i/∂q_j (per rad or per m of q_j).
#[derive(Debug, Clone, PartialEq)]
pub struct Measures {
    /// One value per joint, in ρ-units × m² (e.g. m⁵ for ρ = 1 m⁻³ on solids).
    pub value: Vec<f64>,
    /// The gradients, row i-1 for joint i.
    pub gradient: Vec<f64>,
}

impl Measures {
    /// Zeroed output for n joints.
    pub fn new(n: usize) -> Self {
        Measures { value: vec![0.0; n], gradient: vec![0.0; n * n] }
    }
    /// ∇ of the measure of the joint at `index` (0..n, joint index+1): n values,
    /// ∂/∂q_j at `[j-1]`. Panics if `index` ≥ n, like slice indexing.
    pub fn gradient_row(&self, index: usize) -> &[f64] {
        let n = self.value.len();
        &self.gradient[index * n..(index + 1) * n]
    }

    /// Checks that this output was made for an n-joint chain.
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::MeasureValues, n, self.value.len())?;
        Ok(check::length(Input::MeasureGradients, n * n, self.gradient.len())?)
    }
}

/// Checks the inputs every measure shares (joint errors — their gradient too when
/// `gradients` — workspace and output sizes).
pub(crate) fn check_inputs(
    frames: &Frames,
    errors: &JointErrors,
    ws: &Workspace,
    out: &Measures,
    gradients: bool,
) -> Result<()> {
    check::frames(frames)?;
    let n = frames.dof();
    if gradients {
        errors.check(n)?;
    } else {
        errors.check_values(n)?;
    }
    ws.check(n)?;
    out.check(n)
}

/// The one evaluation behind every measure: the outboard pass over the links that
/// `link(k)` gives, the values, and — with `gradients_upto = Some(last)` — the gradients
/// for the joints j ≤ last that move an object. Inputs are already checked.
pub(crate) fn evaluate<'a>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
    gradients_upto: Option<usize>,
) -> Result<()> {
    outboard_moments_of(frames, link, &mut ws.outboard)?;
    values_from_outboard(frames, phi, errors, &ws.outboard, &mut out.value);
    if let Some(last) = gradients_upto {
        gradients_from_outboard(frames, phi, errors, &ws.outboard, last, &mut out.gradient);
    }
    Ok(())
}

/// δ̂_i for all joints i in O(n): φ(q̃_i)·ẑ·I*ẑ for revolute i (26), q̃_i²·U_i for
/// prismatic i (31). `moments` has n + 1 entries, link k's at `[k]` in link frame k (the
/// base's at `[0]` is checked but moves with no joint). Fills `out.value`.
pub fn multi_object_measures(
    frames: &Frames,
    moments: &[Moments],
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    check_inputs(frames, errors, ws, out, false)?;
    check::link_moments(moments, frames.dof())?;
    evaluate(frames, |k| moments.get(k), phi, errors, ws, out, None)
}

/// δ̂_i and ∇δ̂_i for all joints in O(n²) (32)-(36); `out.value` is filled too.
pub fn multi_object_gradients(
    frames: &Frames,
    moments: &[Moments],
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    check_inputs(frames, errors, ws, out, true)?;
    check::link_moments(moments, frames.dof())?;
    evaluate(frames, |k| moments.get(k), phi, errors, ws, out, Some(frames.dof()))
}

/// Values from outboard quantities: (26) and (31).
pub(crate) fn values_from_outboard(
    frames: &Frames,
    phi: &dyn Phi,
    errors: &JointErrors,
    outboard: &[Outboard],
    value: &mut [f64],
) {
    for (i, v) in value.iter_mut().enumerate() {
        let q = errors.value[i];
        *v = match frames.kinds[i] {
            JointKind::Revolute => phi.value(q) * outboard[i].about_axis(&frames.axes[i].direction),
            JointKind::Prismatic => q * q * outboard[i].mass,
        };
    }
}

/// Gradients from outboard quantities, for the joints j ≤ `last` that move anything
/// (`last` = n for δ̂, K for o_i(Ω_K)): (33)-(36), with (35) corrected (see below).
///
/// For revolute i and j > i, with d = p_j − p_i and A = E − ẑ_i ẑ_iᵀ:
/// - revolute j: ∂(ẑ_i·I*_i ẑ_i)/∂q_j = 2[(ẑ_i × ẑ_j)·(I*_j ẑ_i) + dᵀA(ẑ_j × h*_j)] (34);
/// - prismatic j: 2(h*_j + U_j d)ᵀ A ẑ_j. The paper's (35) prints only the U_j d term;
///   the h*_j term is needed whenever the outboard centroid is off joint j's axis point
///   (checked against finite differences in the tests).
pub(crate) fn gradients_from_outboard(
    frames: &Frames,
    phi: &dyn Phi,
    errors: &JointErrors,
    outboard: &[Outboard],
    last: usize,
    gradient: &mut [f64],
) {
    let n = frames.dof();
    for i in 0..n {
        let q = errors.value[i];
        let dq = errors.gradient_row(i);
        let row = &mut gradient[i * n..(i + 1) * n];
        match frames.kinds[i] {
            JointKind::Prismatic => {
                let c = 2.0 * outboard[i].mass * q;
                for (g, d) in row.iter_mut().zip(dq) {
                    *g = c * d;
                }
            }
            JointKind::Revolute => {
                let zi: Vector3<f64> = frames.axes[i].direction.into_inner();
                let pi = frames.axes[i].point;
                let g_i = outboard[i].about_axis(&zi);
                let c = phi.derivative(q) * g_i;
                let phi_i = phi.value(q);
                for (g, d) in row.iter_mut().zip(dq) {
                    *g = c * d;
                }
                if phi_i == 0.0 {
                    continue;
                }
                for j in (i + 1)..last.min(n) {
                    let ob = &outboard[j];
                    let zj: Vector3<f64> = frames.axes[j].direction.into_inner();
                    let d = frames.axes[j].point - pi;
                    let project = |w: Vector3<f64>| d.dot(&w) - d.dot(&zi) * zi.dot(&w);
                    let dg = match frames.kinds[j] {
                        JointKind::Revolute => {
                            2.0 * (zi.cross(&zj).dot(&(ob.inertia * zi))
                                + project(zj.cross(&ob.first_moment)))
                        }
                        JointKind::Prismatic => {
                            let w = ob.first_moment + d * ob.mass;
                            2.0 * (w.dot(&zj) - w.dot(&zi) * zi.dot(&zj))
                        }
                    };
                    row[j] += phi_i * dg;
                }
            }
        }
    }
}
