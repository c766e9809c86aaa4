//! The composite (outboard) quantities of the links beyond each joint, paper (25)-(30),
//! with the frames given: one backward pass, child into parent, in world axes. Each public
//! function is one quantity; which pass computes it (a [`LinkMoments`]' split rotation or
//! the plain one) is chosen here from the moments handed in.
//!
//! They are a property of the chain's configuration and its link moments alone, and are
//! read by the multi-object measures (weighting ρ of the interest objects), by the
//! free-swinging failure model (physical masses), and by the redundancy resolvers through
//! both; so they live here, below all three.

use faultline_kinematics::{Axis, Frames};

use crate::check::{self, Input, Result};
#[cfg(doc)]
use crate::links::LinkMoments;
use crate::links::Links;
use crate::pass::{backward_pass, backward_visit, backward_visit_rotated, write_axial};
use crate::quantities::{AxialMoments, Outboard, OutboardMass};
use crate::sym::Sym;

/// Fills `out[i-1]` with the outboard set U_i, h*_i, I*_i of links i..n about joint i's axis
/// point, world axes, for every joint i in O(n) (25)-(30). `links` holds link k's moments
/// in link frame k (n + 1 entries for a slice; the base's at `[0]`, which no joint moves, is
/// not read): a slice is checked here, a [`LinkMoments`] was checked when made and is
/// rotated in its split form (the same sets to rounding).
///
/// ```
/// use faultline_composite::{outboard_moments, Outboard};
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let mut out = [Outboard::ZERO; 2];
/// outboard_moments(&frames, &[Moments::default(), bob, bob], &mut out).unwrap();
/// assert_eq!(out[0].mass, 2.0);
/// assert!((out[0].about_axis(&Vector3::z()) - 5.0).abs() < 1e-12); // 1² + 2²
/// ```
pub fn outboard_moments<L: Links + ?Sized>(frames: &Frames, links: &L, out: &mut [Outboard]) -> Result<()> {
    check::length(Input::Outboard, frames.dof(), out.len())?;
    outboard_moments_each(frames, links, |index, o| out[index] = *o)
}

/// [`outboard_moments`] handing each joint's set to `visit(i - 1, &outboard)` as the pass
/// reaches it, joint n first and joint 1 last, instead of writing them to a slice: for a
/// caller that uses joint i's set at once (the gradient rows of the multi-object measure
/// start while the pass is still on the joints before them).
///
/// ```
/// use faultline_composite::outboard_moments_each;
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let mut seen = vec![];
/// outboard_moments_each(&frames, &[Moments::default(), bob, bob], |i, o| seen.push((i, o.mass))).unwrap();
/// assert_eq!(seen, [(1, 1.0), (0, 2.0)]);
/// ```
pub fn outboard_moments_each<L: Links + ?Sized>(
    frames: &Frames,
    links: &L,
    mut visit: impl FnMut(usize, &Outboard),
) -> Result<()> {
    check::frames(frames)?;
    links.check(frames.dof())?;
    world_pass(
        frames,
        links,
        #[inline(always)]
        |index, _, acc| visit(index, &acc.outboard()),
    )
}

/// The outboard pass reduced to what the multi-object measure's values (26), (31) read:
/// `out[i-1]` gets U_i and ẑ_i·I*_i ẑ_i of links i..n about joint i's axis line (ẑ_i its
/// direction in `frames`); each joint's six inertia entries are read where the pass makes
/// them, none written out. `links` as for [`outboard_moments`].
/// [`outboard_axial_moments_from_q`](crate::outboard_axial_moments_from_q) gives the same
/// numbers straight from q, without frames.
///
/// ```
/// use faultline_composite::{outboard_axial_moments, AxialMoments};
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.3, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let mut out = [AxialMoments::ZERO; 2];
/// outboard_axial_moments(&frames, &[Moments::default(), bob, bob], &mut out).unwrap();
/// assert_eq!(out[0].mass, 2.0);
/// assert!((out[0].about_axis - 5.0).abs() < 1e-12); // 1² + 2²: the bobs 1 m and 2 m out
/// assert!((out[1].about_axis - 1.0).abs() < 1e-12);
/// ```
pub fn outboard_axial_moments<L: Links + ?Sized>(
    frames: &Frames,
    links: &L,
    out: &mut [AxialMoments],
) -> Result<()> {
    check::frames(frames)?;
    links.check(frames.dof())?;
    check::length(Input::Outboard, frames.dof(), out.len())?;
    world_pass(frames, links, write_axial(out))
}

/// [`outboard_moments`] without the inertia: `out[i-1]` gets the mass, first moment and
/// polar moment of links i..n about joint i's axis point (world axes), in O(n), a fraction
/// of the full pass's arithmetic (a link's polar moment is ½ tr of its inertia, which the
/// rotation keeps): what a gravity model reads. `links` as for [`outboard_moments`].
///
/// ```
/// use faultline_composite::{outboard_mass_moments, OutboardMass};
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let mut out = [OutboardMass::ZERO; 2];
/// outboard_mass_moments(&frames, &[Moments::default(), bob, bob], &mut out).unwrap();
/// assert_eq!((out[0].mass, out[0].first_moment.x), (2.0, 3.0)); // bobs 1 m and 2 m out
/// assert!((out[0].polar - 5.0).abs() < 1e-12); // 1² + 2²
/// ```
pub fn outboard_mass_moments<L: Links + ?Sized>(
    frames: &Frames,
    links: &L,
    out: &mut [OutboardMass],
) -> Result<()> {
    check::frames(frames)?;
    links.check(frames.dof())?;
    backward_pass::<OutboardMass>(
        frames,
        #[inline(always)]
        |k| links.link(k),
        out,
    )
}

/// The full world-axes pass over `links` for checked frames and links, each joint's set
/// handed to `visit(i - 1, joint i's axis, links i..n about p_i)`: each link rotated in its
/// split form where `links` keeps one (checked for length here), else as R I Rᵀ.
#[inline(always)]
fn world_pass<L: Links + ?Sized>(
    frames: &Frames,
    links: &L,
    visit: impl FnMut(usize, &Axis, &Sym),
) -> Result<()> {
    match links.split() {
        Some(split) => {
            check::length(Input::LinkMoments, frames.dof() + 1, split.len())?;
            backward_visit_rotated::<Sym>(
                frames,
                #[inline(always)]
                |k, r| Some(Sym::of_split(r, &split[k])),
                visit,
            )
        }
        None => backward_visit::<Sym>(
            frames,
            #[inline(always)]
            |k| links.link(k),
            visit,
        ),
    }
    Ok(())
}
