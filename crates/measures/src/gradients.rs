//! The gradients ∇δ̂_i of the multi-object measure for every joint in O(n²) (32)-(36), and
//! one joint's row alone in O(n).

use faultline_composite::check::{self, Input, Quantity};
use faultline_composite::{outboard_moments, outboard_moments_each, JointErrors, Links, Outboard};
use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Frames, JointKind};
use nalgebra::Vector3;

use crate::error::{MeasuresError, Result};
use crate::layout::{pair_row, revolute_pairs, JointTerms};
use crate::phi::Phi;
use crate::phi_memo::PhiValues;
use crate::scratch::{MeasureScratch, Measures};
use crate::values::non_finite_result;

/// δ̂_i and ∇δ̂_i for every joint in O(n²) (32)-(36): `out.value[i-1]` = δ̂_i and row i−1
/// of `out.gradient` = ∂δ̂_i/∂q_j (per rad or per m of q_j), for the objects `objects`
/// ([`multi_object_measures`](crate::multi_object_measures) says which), φ and each joint's error q̃_i with its gradient
/// ∇q̃_i (`errors`, from any failure model). For one [`Object`](crate::Object) on link K
/// only the joints j ≤ K move it (18). From [`MeasureScratch::PARALLEL_FROM`] joints the rows
/// run on rayon's threads (feature `parallel`); below, each row starts as soon as the
/// backward pass reaches its joint.
///
/// ```
/// use faultline_measures::{multi_object_gradients, Frames, JointErrors, Measures, Moments, PathLength, MeasureScratch};
/// use faultline_kinematics::{dh_chain, DhLink};
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let errors = JointErrors::new(vec![0.5, 0.5], vec![0.0; 4]).unwrap();
/// let (mut ws, mut out) = (MeasureScratch::new(2), Measures::new(2));
/// multi_object_gradients(&frames, &[Moments::default(), bob, bob], &PathLength, &errors, &mut ws, &mut out).unwrap();
/// assert!((out.value[0] - 0.25 * 5.0).abs() < 1e-12); // q̃² (1² + 2²)
/// // turning joint 2 by q_2 moves the outer bob: |p_3 − p_1|² = 2 + 2 cos q_2, ∂/∂q_2 = 0 at q_2 = 0
/// assert!(out.gradient_row(0)[1].abs() < 1e-12);
/// ```
pub fn multi_object_gradients<L: Links + ?Sized>(
    frames: &Frames,
    objects: &L,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut MeasureScratch,
    out: &mut Measures,
) -> Result<()> {
    let n = frames.dof();
    ws.check_call(n, errors, out)?;
    let last = objects.last_link(n);
    ws.phi.evaluate(phi, frames.kinds(), &errors.value, true);
    let bad = if n >= MeasureScratch::PARALLEL_FROM && MeasureScratch::gradient_threads() > 1 {
        outboard_moments(frames, objects, &mut ws.outboard)?;
        gradients_from_outboard(frames, &ws.phi, errors, &ws.outboard, &mut ws.terms, last, out)
    } else {
        gradients_in_the_pass(frames, objects, &ws.phi, errors, &mut ws.outboard, &mut ws.terms, last, out)?
    };
    non_finite_result(bad, errors, n)
}

/// Gradients from outboard quantities, for the joints j ≤ `last` that move anything
/// (`last` = n for δ̂, K for o_i(Ω_K)): (33)-(36), with (35) corrected (see below); fills
/// the values too. Returns the first joint (0-based) whose value or row is not finite.
///
/// For revolute i and j > i, with d = p_j − p_i and A = E − ẑ_i ẑ_iᵀ:
/// - revolute j: ∂(ẑ_i·I*_i ẑ_i)/∂q_j = 2[(ẑ_i × ẑ_j)·(I*_j ẑ_i) + dᵀA(ẑ_j × h*_j)] (34),
///   the first term being ẑ_iᵀ sym([ẑ_j]ₓ I*_j) ẑ_i;
/// - prismatic j: 2(h*_j + U_j d)ᵀ A ẑ_j. The paper's (35) prints only the U_j d term;
///   the h*_j term is needed whenever the outboard centroid is off joint j's axis point
///   (checked against finite differences in the tests).
///
/// Rows are independent: from [`MeasureScratch::PARALLEL_FROM`] joints (feature `parallel`) they are
/// computed on rayon's threads.
fn gradients_from_outboard(
    frames: &Frames,
    phi: &PhiValues,
    errors: &JointErrors,
    outboard: &[Outboard],
    terms: &mut JointTerms,
    last: usize,
    out: &mut Measures,
) -> Option<usize> {
    let n = frames.dof();
    let last = last.min(n);
    terms.fill(frames, outboard, 1, last);
    let pass = RowPass { frames, outboard, terms, last };
    #[cfg(feature = "parallel")]
    if n >= MeasureScratch::PARALLEL_FROM {
        use rayon::prelude::*;
        return out
            .gradient
            .par_chunks_mut(n)
            .zip(out.value.par_iter_mut())
            .enumerate()
            .filter_map(|(i, (row, value))| {
                let (e, dq) = (errors.value[i], errors.gradient_row(i));
                // each row compiled for the CPU's widest vector instructions
                let ok = vectorized(
                    #[inline(always)]
                    || pass.row(i, &outboard[i], e, phi.at(i), dq, row, value),
                );
                (!ok).then_some(i)
            })
            .min();
    }
    let rows = out.gradient.chunks_mut(n.max(1)).zip(out.value.iter_mut()).enumerate();
    // compiled for the CPU's widest vector instructions
    vectorized(
        #[inline(always)]
        || {
            let mut bad = None;
            for (i, (row, value)) in rows {
                if !pass.row(i, &outboard[i], errors.value[i], phi.at(i), errors.gradient_row(i), row, value)
                    && bad.is_none()
                {
                    bad = Some(i);
                }
            }
            bad
        },
    )
}

/// [`gradients_from_outboard`] one thread, each row computed as soon as the backward pass
/// has reached its joint (joint n's row first): row i reads joint i's outboard set and the
/// per-joint terms of the joints after it, all written by then, so the rows' work overlaps
/// the pass's serial chain of shifts instead of waiting for its end. The same arithmetic,
/// bit for bit. Returns the first joint (0-based) whose value or row is not finite.
#[allow(clippy::too_many_arguments)]
fn gradients_in_the_pass<L: Links + ?Sized>(
    frames: &Frames,
    objects: &L,
    phi: &PhiValues,
    errors: &JointErrors,
    outboard: &mut [Outboard],
    terms: &mut JointTerms,
    last: usize,
    out: &mut Measures,
) -> Result<Option<usize>> {
    // the frames' shape before `choose_layout` and the closure index them (the pass would
    // check it too, but only once it starts)
    check::frames(frames)?;
    let n = frames.dof();
    let last = last.min(n);
    terms.choose_layout(frames, last);
    let mut bad = None;
    // every length is n (or n²), checked at the door: sliced once, not per row
    let (error, error_gradient) = (&errors.value[..n], &errors.gradient[..n * n]);
    let (phi_value, phi_derivative) = (&phi.value[..n], &phi.derivative[..n]);
    let (value, gradient) = (&mut out.value[..n], &mut out.gradient[..n * n]);
    let outboard = &mut outboard[..n];
    let prismatic = frames.kinds().contains(&JointKind::Prismatic);
    // inlined into the pass, and compiled for its vector instructions
    let visit = {
        #[inline(always)]
        |i: usize, ob: &Outboard| {
            // only a prismatic joint's pair term reads another joint's set
            if prismatic {
                outboard[i] = *ob;
            }
            if i >= 1 && i < last {
                terms.fill_joint(frames, ob, i);
            }
            let pass = RowPass { frames, outboard, terms, last };
            let (row, dq) = (&mut gradient[i * n..(i + 1) * n], &error_gradient[i * n..(i + 1) * n]);
            if !pass.row(i, ob, error[i], (phi_value[i], phi_derivative[i]), dq, row, &mut value[i]) {
                // joint n first: the last one found is the first joint
                bad = Some(i);
            }
        }
    };
    outboard_moments_each(frames, objects, visit)?;
    Ok(bad)
}

/// δ̂_i and ∇δ̂_i of one joint (`index` 0..n, joint index+1) in O(n) time and memory — no
/// n × n matrix anywhere, for chains where only one failure is anticipated: its error
/// `error` = q̃_i and gradient `error_gradient` = ∇q̃_i (n entries, e.g. from
/// `FreeSwinging::settle_one`), `moments` as for [`multi_object_gradients`]. Fills `row`
/// (n entries) and returns δ̂_i; equals row i of the all-joint pass (tested).
///
/// ```
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_measures::{multi_object_gradient_row, PathLength, MeasureScratch};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let (mut ws, mut row) = (MeasureScratch::new(2), [0.0; 2]);
/// let d1 = multi_object_gradient_row(&frames, &[Moments::default(), bob, bob], &PathLength, 0, 1.0, &[0.0; 2], &mut ws, &mut row).unwrap();
/// assert!((d1 - 5.0).abs() < 1e-12); // 1² + 2²
/// ```
#[allow(clippy::too_many_arguments)]
pub fn multi_object_gradient_row<L: Links + ?Sized>(
    frames: &Frames,
    moments: &L,
    phi: &dyn Phi,
    index: usize,
    error: f64,
    error_gradient: &[f64],
    ws: &mut MeasureScratch,
    row: &mut [f64],
) -> Result<f64> {
    let n = frames.dof();
    check::joint_index(index, n)?;
    check::length(Input::JointErrorGradient, n, error_gradient.len())?;
    check::length(Input::MeasureGradients, n, row.len())?;
    check::finite(Quantity::JointError, &[error], None)?;
    ws.check(n)?;
    // checks the moments, and rotates a LinkMoments' split as the all-joint pass does
    outboard_moments(frames, moments, &mut ws.outboard)?;
    let last = moments.last_link(n).min(n);
    ws.terms.fill(frames, &ws.outboard, index + 1, last);
    let pass = RowPass { frames, outboard: &ws.outboard, terms: &ws.terms, last };
    let mut value = 0.0;
    let own = &ws.outboard[index];
    let phi_q = phi.value_and_derivative(error);
    // compiled for the CPU's widest vector instructions
    let ok = vectorized(
        #[inline(always)]
        || pass.row(index, own, error, phi_q, error_gradient, row, &mut value),
    );
    if !ok {
        check::finite(Quantity::JointErrorGradient, error_gradient, None)?;
        return Err(MeasuresError::NonFiniteResult { joint: index + 1 });
    }
    Ok(value)
}

/// What every gradient row reads.
struct RowPass<'a> {
    frames: &'a Frames,
    outboard: &'a [Outboard],
    terms: &'a JointTerms,
    last: usize,
}

impl RowPass<'_> {
    /// δ̂_i into `value` and ∇δ̂_i into `row` (n entries) for joint error q = q̃_i, with
    /// φ(q) and φ′(q) `phi_q` and gradient `dq` = ∇q̃_i, and `own` joint i's outboard set;
    /// whether all are finite. Inlined into the pass that calls it, so that it is compiled
    /// for the pass's vector instructions.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn row(
        &self,
        i: usize,
        own: &Outboard,
        q: f64,
        phi_q: (f64, f64),
        dq: &[f64],
        row: &mut [f64],
        value: &mut f64,
    ) -> bool {
        let RowPass { frames, terms, last, .. } = *self;
        match frames.kinds()[i] {
            JointKind::Prismatic => {
                *value = q * q * own.mass;
                let c = 2.0 * own.mass * q;
                for (g, d) in row.iter_mut().zip(dq) {
                    *g = c * d;
                }
            }
            JointKind::Revolute => {
                let zi: Vector3<f64> = frames.axes()[i].direction.into_inner();
                let pi = frames.axes()[i].point.coords;
                let g_i = own.about_axis(&zi);
                let (phi_i, dphi_i) = phi_q;
                *value = phi_i * g_i;
                let c = dphi_i * g_i;
                // the pair terms j > i, added to c·∂q̃_i/∂q_j in one pass over the row
                let pairs = phi_i != 0.0 && i + 1 < last;
                let own_part = if pairs { i + 1 } else { row.len() };
                for (g, d) in row[..own_part].iter_mut().zip(dq) {
                    *g = c * d;
                }
                if pairs {
                    if terms.columns {
                        let a = pair_row(&zi, &(pi - terms.origin), 2.0 * phi_i);
                        revolute_pairs(terms, i + 1, &a, c, &dq[i + 1..last], &mut row[i + 1..last]);
                    } else {
                        self.pairs(i, &zi, &pi, 2.0 * phi_i, c, dq, row);
                    }
                    for (g, d) in row[last..].iter_mut().zip(&dq[last..]) {
                        *g = c * d;
                    }
                }
            }
        }
        check::all_finite(row) & value.is_finite()
    }

    /// Row i's entries j > i, c·∂q̃_i/∂q_j plus the pair terms (34), from the per-joint
    /// records, each joint by its kind, in the factored form (`two_phi` = 2φ(q̃_i)).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn pairs(
        &self,
        i: usize,
        zi: &Vector3<f64>,
        pi: &Vector3<f64>,
        two_phi: f64,
        c: f64,
        dq: &[f64],
        row: &mut [f64],
    ) {
        let RowPass { frames, outboard, terms, last, .. } = *self;
        let (x, y, z) = (zi.x, zi.y, zi.z);
        let quad = [x * x, y * y, z * z, 2.0 * x * y, 2.0 * x * z, 2.0 * y * z];
        let later = (i + 1)..last;
        let joints = frames.axes()[later.clone()].iter().zip(&frames.kinds()[later.clone()]);
        let with = joints.zip(&terms.records[later.clone()]).zip(&outboard[later.clone()]);
        for ((g, d), (((axis, kind), t), ob)) in row[later.clone()].iter_mut().zip(&dq[later]).zip(with) {
            let pj = axis.point.coords;
            let dg = match kind {
                JointKind::Revolute => {
                    let s = &t.s;
                    let form = s[0] * quad[0]
                        + s[1] * quad[1]
                        + s[2] * quad[2]
                        + s[3] * quad[3]
                        + s[4] * quad[4]
                        + s[5] * quad[5];
                    // d = p_j − p_i first: p_j·w − p_i·w would cancel |p|/|d| digits
                    let d = pj - pi;
                    form + d.dot(&t.w) - d.dot(zi) * zi.dot(&t.w)
                }
                JointKind::Prismatic => {
                    // (h*_j + U_j d)ᵀ A ẑ_j
                    let zj: Vector3<f64> = axis.direction.into_inner();
                    let w = ob.first_moment + (pj - pi) * ob.mass;
                    w.dot(&zj) - w.dot(zi) * zi.dot(&zj)
                }
            };
            *g = c * d + two_phi * dg;
        }
    }
}
