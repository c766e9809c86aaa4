//! The backward pass (25)-(30), child into parent — Pinocchio's composite-inertia
//! accumulation (`crba.hxx`) in world axes — generic over what is accumulated: the full
//! set ([`Sym`] → [`Outboard`]) or its mass part ([`OutboardMass`]).

use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Axis, Frames};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Point3, Vector3};

use crate::check::{self, Input, Result};
use crate::quantities::{AxialMoments, Outboard, OutboardMass};
use crate::sym::Sym;

/// A set of link moments as the backward pass accumulates it (world axes, about a point).
pub(crate) trait Accumulator: Copy {
    /// What the pass writes per joint.
    type Out;
    const ZERO: Self;
    /// Whether a shift changes the set: its mass or its first moment is not zero (a
    /// massless set with a first moment — a signed weighting — still shifts).
    fn shifts(&self) -> bool;
    /// A link's moments (in its frame, whose world rotation is `r`) in world axes about
    /// the frame's origin.
    fn of_link(r: &Matrix3<f64>, m: &Moments) -> Self;
    /// The same set seen from a point `d` = a − b away (reference moved from a to b).
    fn shift(&mut self, d: &Vector3<f64>);
    fn add(&mut self, other: &Self);
    fn out(&self) -> Self::Out;
}

/// The backward pass (25)-(30), child into parent: `out[i-1]` = links i..n about joint i's
/// axis point, link k's moments from `link(k)`; checks the frames and `out`'s length.
#[inline(always)]
pub(crate) fn backward_pass<'a, A: Accumulator>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    out: &mut [A::Out],
) -> Result<()> {
    check::frames(frames)?;
    check::length(Input::Outboard, frames.dof(), out.len())?;
    backward_visit::<A>(
        frames,
        link,
        #[inline(always)]
        |index, _, acc| out[index] = acc.out(),
    );
    Ok(())
}

/// The backward pass itself, for consistent frames (checked by the caller): `visit(i - 1,
/// joint i's axis, links i..n about p_i)` for joint i = n down to 1.
#[inline(always)]
pub(crate) fn backward_visit<'a, A: Accumulator>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    visit: impl FnMut(usize, &Axis, &A),
) {
    backward_visit_rotated(
        frames,
        #[inline(always)]
        |k, r| link(k).map(|m| A::of_link(r, m)),
        visit,
    )
}

/// [`backward_visit`] with link k's moments in world axes about its frame origin given by
/// `link(k, R_k)` (R_k its frame's world rotation).
#[inline(always)]
pub(crate) fn backward_visit_rotated<A: Accumulator>(
    frames: &Frames,
    link: impl Fn(usize, &Matrix3<f64>) -> Option<A>,
    visit: impl FnMut(usize, &Axis, &A),
) {
    // compiled for the CPU's widest vector instructions, `link` and `visit` with it
    vectorized(
        #[inline(always)]
        || backward_loop(frames, link, visit),
    )
}

/// [`backward_visit_rotated`]'s loop.
#[inline(always)]
fn backward_loop<A: Accumulator>(
    frames: &Frames,
    link: impl Fn(usize, &Matrix3<f64>) -> Option<A>,
    mut visit: impl FnMut(usize, &Axis, &A),
) {
    // the accumulator about the previous joint's axis point `at`
    let mut acc = A::ZERO;
    let mut at = Point3::origin();
    // joint i's axis and link i's pose and rotation, last joint first, each slice n long
    // (the frames are consistent): indices below n need no bounds checks
    let n = frames.dof();
    let (axes, poses, rotations) =
        (&frames.axes()[..n], &frames.link_poses()[1..=n], &frames.link_rotations()[1..=n]);
    for index in (0..n).rev() {
        let axis = &axes[index];
        let p = axis.point;
        if acc.shifts() {
            acc.shift(&(at - p));
        }
        if let Some(mut l) = link(index + 1, &rotations[index]) {
            let o = Point3::from(poses[index].translation.vector);
            // a URDF joint's axis point is its link's origin: no shift
            if o != p {
                l.shift(&(o - p));
            }
            acc.add(&l);
        }
        at = p;
        visit(index, axis, &acc);
    }
}

/// The mass pass: the same operations on mass and h as [`Sym`] (so h* is bit-identical to
/// the full pass's); the polar moment J shifts as J_b = J_a + 2 d·h_a + m|d|², d = a − b,
/// and a link's is ½ tr of its inertia, which the rotation keeps.
impl Accumulator for OutboardMass {
    type Out = OutboardMass;
    const ZERO: OutboardMass = OutboardMass::ZERO;

    #[inline(always)]
    fn shifts(&self) -> bool {
        self.mass != 0.0 || self.first_moment != Vector3::zeros()
    }

    #[inline(always)]
    fn of_link(r: &Matrix3<f64>, m: &Moments) -> OutboardMass {
        let h = &m.h;
        let rh = |b: usize| r[(b, 0)] * h.x + r[(b, 1)] * h.y + r[(b, 2)] * h.z;
        OutboardMass {
            mass: m.m,
            first_moment: Vector3::new(rh(0), rh(1), rh(2)),
            polar: 0.5 * m.inertia.trace(),
        }
    }

    #[inline(always)]
    fn shift(&mut self, d: &Vector3<f64>) {
        let (m, h) = (self.mass, self.first_moment);
        self.polar += 2.0 * d.dot(&h) + m * d.norm_squared();
        self.first_moment += d * m;
    }

    #[inline(always)]
    fn add(&mut self, o: &OutboardMass) {
        self.mass += o.mass;
        self.first_moment += o.first_moment;
        self.polar += o.polar;
    }

    #[inline(always)]
    fn out(&self) -> OutboardMass {
        *self
    }
}

/// The full pass's accumulator: the inherent methods above.
impl Accumulator for Sym {
    type Out = Outboard;
    const ZERO: Sym = Sym::ZERO;

    #[inline(always)]
    fn shifts(&self) -> bool {
        self.mass != 0.0 || self.h != Vector3::zeros()
    }

    #[inline(always)]
    fn of_link(r: &Matrix3<f64>, m: &Moments) -> Sym {
        Sym::of_link(r, m)
    }

    #[inline(always)]
    fn shift(&mut self, d: &Vector3<f64>) {
        Sym::shift(self, d)
    }

    #[inline(always)]
    fn add(&mut self, other: &Sym) {
        Sym::add(self, other)
    }

    #[inline(always)]
    fn out(&self) -> Outboard {
        self.outboard()
    }
}

/// The values-only passes' visitor: joint i's U_i and ẑ_i·I*_i ẑ_i into `out[i-1]`.
#[inline(always)]
pub(crate) fn write_axial(out: &mut [AxialMoments]) -> impl FnMut(usize, &Axis, &Sym) + '_ {
    #[inline(always)]
    |index, axis, acc| {
        out[index] = AxialMoments { mass: acc.mass, about_axis: acc.about_axis(&axis.direction) }
    }
}
