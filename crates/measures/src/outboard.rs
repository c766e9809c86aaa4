//! The composite (outboard) quantities of the links beyond each joint, (25)-(30), in one
//! backward pass — Pinocchio's CRBA accumulation, child into parent, in world axes.

use faultline_kinematics::Frames;
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

use crate::error::{MeasuresError, Result};

/// The links i..n taken together, seen from joint i's axis point p_i (world axes).
///
/// With physical moments (ρ = mass density) these are the outboard mass, first moment and
/// inertia that the free-swinging model and the joint-space inertia matrix use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outboard {
    /// U_i = Σ_{k≥i} m_k (27): the net outboard interest parameter (kg for physical moments).
    pub mass: f64,
    /// h*_i = Σ_{k≥i} ∫ρ (x − p_i) dω (28), world axes; h*/U is the outboard centroid relative to p_i.
    pub first_moment: Vector3<f64>,
    /// I*_i = Σ_{k≥i} ∫ρ (‖x − p_i‖²E − (x − p_i)(x − p_i)ᵀ) dω (25), (29): about p_i, world axes.
    pub inertia: Matrix3<f64>,
}

impl Outboard {
    /// Nothing: zero mass and moments.
    pub const ZERO: Outboard = Outboard {
        mass: 0.0,
        first_moment: Vector3::new(0.0, 0.0, 0.0),
        inertia: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// The same set seen from a point `offset` away: `offset = a − b` moves the reference
    /// from a to b (parallel-axis shift of h and I).
    pub fn shifted(&self, offset: &Vector3<f64>) -> Outboard {
        let d = offset;
        let h = &self.first_moment;
        let inertia = self.inertia + Matrix3::identity() * (2.0 * d.dot(h) + self.mass * d.norm_squared())
            - d * h.transpose()
            - h * d.transpose()
            - self.mass * d * d.transpose();
        Outboard { mass: self.mass, first_moment: h + d * self.mass, inertia }
    }

    /// Adds another set seen from the same point.
    pub fn add(&mut self, other: &Outboard) {
        self.mass += other.mass;
        self.first_moment += other.first_moment;
        self.inertia += other.inertia;
    }

    /// The second moment about the line through the reference point along unit `z`:
    /// z·I z = ∫ρ ‖(x − p) × z‖² dω.
    pub fn about_axis(&self, z: &Vector3<f64>) -> f64 {
        z.dot(&(self.inertia * z))
    }
}

/// Link k's moments (given in frame k) in world axes, seen from link frame k's origin.
pub(crate) fn link_in_world(frames: &Frames, k: usize, m: &Moments) -> Outboard {
    let r = frames.link_poses[k].rotation.to_rotation_matrix();
    let r = r.matrix();
    Outboard { mass: m.m, first_moment: r * m.h, inertia: r * m.inertia * r.transpose() }
}

/// The backward pass over links n..1 with link k's moments given by `link(k)` (`None` = empty).
pub(crate) fn outboard_pass<'a>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    out: &mut [Outboard],
) {
    let n = frames.dof();
    let mut acc = Outboard::ZERO;
    let mut at = nalgebra::Point3::origin();
    for i in (1..=n).rev() {
        let p = frames.axes[i - 1].point;
        acc = acc.shifted(&(at - p));
        if let Some(m) = link(i) {
            let o = nalgebra::Point3::from(frames.link_poses[i].translation.vector);
            acc.add(&link_in_world(frames, i, m).shifted(&(o - p)));
        }
        at = p;
        out[i - 1] = acc;
    }
}

/// Checks the moments: one per link 1..n, all finite.
pub(crate) fn check_moments(frames: &Frames, moments: &[Moments]) -> Result<()> {
    let n = frames.dof();
    if moments.len() != n {
        return Err(MeasuresError::WrongLength { what: "link moments", expected: n, got: moments.len() });
    }
    for (k, m) in moments.iter().enumerate() {
        if !(m.m.is_finite() && m.h.iter().all(|v| v.is_finite()) && m.inertia.iter().all(|v| v.is_finite()))
        {
            return Err(MeasuresError::NonFiniteMoments { link: k + 1 });
        }
    }
    Ok(())
}

/// Fills `out[i-1]` with the outboard quantities of links i..n about joint i's axis point,
/// for all i in O(n) (25)-(30). `moments[k-1]` is link k's, in link frame k.
pub fn outboard_moments(frames: &Frames, moments: &[Moments], out: &mut [Outboard]) -> Result<()> {
    check_moments(frames, moments)?;
    if out.len() != frames.dof() {
        return Err(MeasuresError::WrongLength {
            what: "outboard output",
            expected: frames.dof(),
            got: out.len(),
        });
    }
    outboard_pass(frames, |k| moments.get(k - 1), out);
    Ok(())
}
