//! The composite (outboard) quantities of the links beyond each joint, paper (25)-(30),
//! in one backward pass — Pinocchio's composite-inertia accumulation (`crba.hxx`), child
//! into parent, in world axes.
//!
//! They are a property of the chain's configuration and its link moments alone, and are
//! read by the multi-object measures (weighting ρ of the interest objects), by the
//! free-swinging failure model (physical masses), and by the redundancy resolvers through
//! both; so they live here, below all three.

use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Axis, Frames};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Point3, Vector3};

use crate::axial::AxialMoments;
use crate::check::{self, Input, Result};
use crate::links::{Links, SplitMoments};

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
    /// from a to b (parallel-axis shift of h and I; I read by its upper triangle, symmetric
    /// as every outboard inertia is), m.
    ///
    /// ```
    /// use faultline_composite::Outboard;
    /// use nalgebra::{Matrix3, Vector3};
    /// let point = Outboard { mass: 2.0, first_moment: Vector3::zeros(), inertia: Matrix3::zeros() };
    /// let seen = point.shifted(&Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(seen.about_axis(&Vector3::z()), 2.0); // m·d² about a parallel axis 1 m away
    /// ```
    #[inline]
    pub fn shifted(&self, offset: &Vector3<f64>) -> Outboard {
        let mut s = Sym::of(self);
        s.shift(offset);
        s.outboard()
    }

    /// Adds another set seen from the same point.
    #[inline]
    pub fn add(&mut self, other: &Outboard) {
        self.mass += other.mass;
        self.first_moment += other.first_moment;
        self.inertia += other.inertia;
    }

    /// The second moment about the line through the reference point along unit `z`:
    /// z·I z = ∫ρ ‖(x − p) × z‖² dω (ρ-units × m²).
    #[inline]
    pub fn about_axis(&self, z: &Vector3<f64>) -> f64 {
        z.dot(&(self.inertia * z))
    }

    /// Link k's moments (given in link frame k) in world axes, seen from frame k's origin.
    #[inline]
    pub fn of_link(frames: &Frames, k: usize, m: &Moments) -> Outboard {
        Sym::of_link(&frames.link_rotations[k], m).outboard()
    }
}

/// Fills `out[i-1]` with the outboard quantities of links i..n about joint i's axis point,
/// for every joint i in O(n) (25)-(30). `moments` has n + 1 entries, link k's at `[k]` in
/// link frame k (the base's at `[0]`, which no joint moves, is not read): a slice, checked
/// here, or [`LinkMoments`](crate::LinkMoments), checked once when made and rotated in its
/// split form ([`outboard_moments_split`]; the same sets to rounding).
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
pub fn outboard_moments<L: Links + ?Sized>(frames: &Frames, moments: &L, out: &mut [Outboard]) -> Result<()> {
    check::frames(frames)?;
    moments.check(frames.dof())?;
    match moments.split() {
        Some(split) => outboard_moments_split(frames, split, out),
        None => outboard_moments_of(frames, |k| moments.moments().get(k), out),
    }
}

/// The same backward pass with link k's moments given by `link(k)` for k = 1..n (`None`
/// = an empty link), e.g. one object alone for the single-object measure; checks only
/// `out`'s length (n) and the frames.
pub fn outboard_moments_of<'a>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    out: &mut [Outboard],
) -> Result<()> {
    // The inertia kept as the six entries of a symmetric matrix (the hot loop of every
    // measure: no 3×3 products that compute both triangles).
    backward_pass::<Sym>(frames, link, out)
}

/// The same backward pass, handing each joint's outboard set to `visit(i - 1, &outboard)`
/// as it is reached, joint n first and joint 1 last, instead of writing them to a slice:
/// for a caller that uses joint i's set at once (the gradient rows of the multi-object
/// measure start while the pass is still on the joints before them). Checks the frames.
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
/// outboard_moments_each(&frames, |_| Some(&bob), |i, o| seen.push((i, o.mass))).unwrap();
/// assert_eq!(seen, [(1, 1.0), (0, 2.0)]);
/// ```
pub fn outboard_moments_each<'a>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    mut visit: impl FnMut(usize, &Outboard),
) -> Result<()> {
    check::frames(frames)?;
    backward_visit::<Sym>(
        frames,
        link,
        #[inline(always)]
        |index, _, acc| visit(index, &acc.outboard()),
    );
    Ok(())
}

/// [`outboard_moments`] over a chain's split link moments (link k's at `[k]`, n + 1
/// entries, as [`LinkMoments::split`](crate::LinkMoments::split) keeps them): each link
/// rotated as λE + (Ra)(Ra)ᵀ + (Rb)(Rb)ᵀ, ~⅔ of R I Rᵀ's arithmetic; the same sets to
/// rounding. Checks the frames and the lengths of `split` and `out`.
///
/// ```
/// use faultline_composite::{outboard_moments_split, LinkMoments, Outboard};
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let links = LinkMoments::new(vec![Moments::default(), bob, bob]).unwrap();
/// let mut out = [Outboard::ZERO; 2];
/// outboard_moments_split(&frames, links.split().unwrap(), &mut out).unwrap();
/// assert!((out[0].about_axis(&Vector3::z()) - 5.0).abs() < 1e-12); // 1² + 2²
/// ```
pub fn outboard_moments_split(frames: &Frames, split: &[SplitMoments], out: &mut [Outboard]) -> Result<()> {
    check::length(Input::Outboard, frames.dof(), out.len())?;
    outboard_moments_each_split(frames, split, |index, o| out[index] = *o)
}

/// [`outboard_moments_each`] over split link moments ([`outboard_moments_split`]): each
/// joint's set handed to `visit(i - 1, &outboard)` as the pass reaches it, joint n first.
/// Checks the frames and the length of `split`.
pub fn outboard_moments_each_split(
    frames: &Frames,
    split: &[SplitMoments],
    mut visit: impl FnMut(usize, &Outboard),
) -> Result<()> {
    check::frames(frames)?;
    check::length(Input::LinkMoments, frames.dof() + 1, split.len())?;
    backward_visit_rotated::<Sym>(
        frames,
        #[inline(always)]
        |k, r| Some(Sym::of_split(r, &split[k])),
        #[inline(always)]
        |index, _, acc| visit(index, &acc.outboard()),
    );
    Ok(())
}

/// The same backward pass reduced to what the multi-object measure's values (26), (31)
/// read: `out[i-1]` gets U_i and ẑ_i·I*_i ẑ_i of links i..n about joint i's world axis
/// line (ẑ_i its direction in `frames`), link k's moments from `link(k)` for k = 1..n
/// (`None` = an empty link). The numbers [`outboard_axial_moments`](crate::outboard_axial_moments)
/// gives from q, for a caller that has the frames; each joint's six inertia entries are
/// read where the pass makes them, none written out. Checks the frames and `out`'s length.
///
/// ```
/// use faultline_composite::{outboard_axial_moments_in_frames, AxialMoments};
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.3, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let mut out = [AxialMoments::ZERO; 2];
/// outboard_axial_moments_in_frames(&frames, |_| Some(&bob), &mut out).unwrap();
/// assert_eq!(out[0].mass, 2.0);
/// assert!((out[0].about_axis - 5.0).abs() < 1e-12); // 1² + 2²: the bobs 1 m and 2 m out
/// assert!((out[1].about_axis - 1.0).abs() < 1e-12);
/// ```
pub fn outboard_axial_moments_in_frames<'a>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    out: &mut [AxialMoments],
) -> Result<()> {
    check::frames(frames)?;
    check::length(Input::Outboard, frames.dof(), out.len())?;
    backward_visit::<Sym>(frames, link, write_axial(out));
    Ok(())
}

/// [`outboard_axial_moments_in_frames`] over a chain's split link moments (link k's at
/// `[k]`, n + 1 entries, as [`LinkMoments::split`](crate::LinkMoments::split) keeps them):
/// each link rotated as λE + (Ra)(Ra)ᵀ + (Rb)(Rb)ᵀ, ~⅔ of R I Rᵀ's arithmetic; the same
/// numbers to rounding. Checks the frames and the lengths of `split` and `out`.
///
/// ```
/// use faultline_composite::{outboard_axial_moments_split, AxialMoments, LinkMoments};
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.3, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let links = LinkMoments::new(vec![Moments::default(), bob, bob]).unwrap();
/// let mut out = [AxialMoments::ZERO; 2];
/// outboard_axial_moments_split(&frames, links.split().unwrap(), &mut out).unwrap();
/// assert!((out[0].about_axis - 5.0).abs() < 1e-12); // 1² + 2²: the bobs 1 m and 2 m out
/// ```
pub fn outboard_axial_moments_split(
    frames: &Frames,
    split: &[SplitMoments],
    out: &mut [AxialMoments],
) -> Result<()> {
    check::frames(frames)?;
    check::length(Input::LinkMoments, frames.dof() + 1, split.len())?;
    check::length(Input::Outboard, frames.dof(), out.len())?;
    backward_visit_rotated::<Sym>(
        frames,
        #[inline(always)]
        |k, r| Some(Sym::of_split(r, &split[k])),
        write_axial(out),
    );
    Ok(())
}

/// The values-only passes' visitor: joint i's U_i and ẑ_i·I*_i ẑ_i into `out[i-1]`.
#[inline(always)]
fn write_axial(out: &mut [AxialMoments]) -> impl FnMut(usize, &Axis, &Sym) + '_ {
    #[inline(always)]
    |index, axis, acc| {
        out[index] = AxialMoments { mass: acc.mass, about_axis: acc.about_axis(&axis.direction) }
    }
}

/// The links i..n's mass, first moment and polar second moment about joint i's axis point
/// p_i (world axes): what a gravity model reads, without the inertia's rotations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutboardMass {
    /// U_i = Σ_{k≥i} m_k (27) (kg for physical moments).
    pub mass: f64,
    /// h*_i = Σ_{k≥i} ∫ρ (x − p_i) dω (28), world axes: the same value as
    /// [`Outboard::first_moment`], to the last bit.
    pub first_moment: Vector3<f64>,
    /// Σ_{k≥i} ∫ρ ‖x − p_i‖² dω = ½ tr I*_i (ρ-units × m², kg·m² for physical moments).
    pub polar: f64,
}

impl OutboardMass {
    /// Nothing: zero mass and moments.
    pub const ZERO: OutboardMass =
        OutboardMass { mass: 0.0, first_moment: Vector3::new(0.0, 0.0, 0.0), polar: 0.0 };
}

/// [`outboard_moments`] without the inertia: `out[i-1]` gets the mass, first moment and
/// polar moment of links i..n about joint i's axis point, in O(n), ~⅕ of the full pass's
/// arithmetic (a link's polar moment is ½ tr of its inertia, which the rotation keeps).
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
    moments: &L,
    out: &mut [OutboardMass],
) -> Result<()> {
    check::frames(frames)?;
    moments.check(frames.dof())?;
    let moments = moments.moments();
    outboard_mass_moments_of(frames, |k| moments.get(k), out)
}

/// The same pass with link k's moments given by `link(k)` for k = 1..n (`None` = an empty
/// link), for a caller whose moments were checked once already (a model that owns them);
/// checks only `out`'s length (n) and the frames.
pub fn outboard_mass_moments_of<'a>(
    frames: &Frames,
    link: impl Fn(usize) -> Option<&'a Moments>,
    out: &mut [OutboardMass],
) -> Result<()> {
    backward_pass::<OutboardMass>(frames, link, out)
}

/// A set of link moments as the backward pass accumulates it (world axes, about a point).
trait Accumulator: Copy {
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
fn backward_pass<'a, A: Accumulator>(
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
fn backward_visit<'a, A: Accumulator>(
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
fn backward_visit_rotated<A: Accumulator>(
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
        (&frames.axes[..n], &frames.link_poses[1..=n], &frames.link_rotations[1..=n]);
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

/// Mass, first moment and a symmetric inertia as its six distinct entries (world axes):
/// the outboard pass's working form.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sym {
    pub(crate) mass: f64,
    pub(crate) h: Vector3<f64>,
    /// xx, yy, zz, xy, xz, yz.
    pub(crate) i: [f64; 6],
}

impl Sym {
    pub(crate) const ZERO: Sym = Sym { mass: 0.0, h: Vector3::new(0.0, 0.0, 0.0), i: [0.0; 6] };

    /// A link's moments in its own frame, about that frame's origin.
    #[inline(always)]
    pub(crate) fn of_moments(m: &Moments) -> Sym {
        Sym { mass: m.m, h: m.h, i: upper_triangle(&m.inertia) }
    }

    /// A link's moments (in its frame, of world rotation `r`) in world axes about the
    /// frame's origin: h → R h and I → R I Rᵀ, each of its six entries once.
    #[inline(always)]
    fn of_link(r: &Matrix3<f64>, m: &Moments) -> Sym {
        Sym::rotated(r, m.m, &m.h, &m.inertia)
    }

    /// A link's split moments (link frame, of world rotation `r`) in world axes about the
    /// frame's origin: h → R h (as [`Sym::rotated`] sums it) and
    /// I → λE + (Ra)(Ra)ᵀ + (Rb)(Rb)ᵀ.
    #[inline(always)]
    fn of_split(r: &Matrix3<f64>, s: &SplitMoments) -> Sym {
        let turn = |v: &Vector3<f64>| {
            let row = |b: usize| r[(b, 0)] * v.x + r[(b, 1)] * v.y + r[(b, 2)] * v.z;
            [row(0), row(1), row(2)]
        };
        let (a, b, h) = (turn(&s.a), turn(&s.b), turn(&s.first_moment));
        let e = |x: usize, y: usize| a[x] * a[y] + b[x] * b[y];
        let l = s.floor;
        Sym {
            mass: s.mass,
            h: Vector3::new(h[0], h[1], h[2]),
            i: [l + e(0, 0), l + e(1, 1), l + e(2, 2), e(0, 1), e(0, 2), e(1, 2)],
        }
    }

    /// Mass `mass`, first moment `h` and inertia `i` (about a point, in some axes) in the
    /// axes turned by `r`: h → R h and I → R I Rᵀ, each of its six entries once.
    #[inline(always)]
    pub(crate) fn rotated(r: &Matrix3<f64>, mass: f64, h: &Vector3<f64>, i: &Matrix3<f64>) -> Sym {
        // row b of R, and of A = R I (each entry summed over k = 0, 1, 2 in order, as
        // nalgebra's product); (R I Rᵀ)_bc = A_b · R_c
        let rr = |b: usize| [r[(b, 0)], r[(b, 1)], r[(b, 2)]];
        let (r0, r1, r2) = (rr(0), rr(1), rr(2));
        let ai = |x: &[f64; 3]| {
            let col = |c: usize| x[0] * i[(0, c)] + x[1] * i[(1, c)] + x[2] * i[(2, c)];
            [col(0), col(1), col(2)]
        };
        let (a0, a1, a2) = (ai(&r0), ai(&r1), ai(&r2));
        let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let rh = |x: &[f64; 3]| x[0] * h.x + x[1] * h.y + x[2] * h.z;
        Sym {
            mass,
            h: Vector3::new(rh(&r0), rh(&r1), rh(&r2)),
            i: [dot(&a0, &r0), dot(&a1, &r1), dot(&a2, &r2), dot(&a0, &r1), dot(&a0, &r2), dot(&a1, &r2)],
        }
    }

    /// An [`Outboard`]'s moments, its inertia by the six entries of its upper triangle
    /// (symmetric by construction).
    #[inline(always)]
    fn of(o: &Outboard) -> Sym {
        Sym { mass: o.mass, h: o.first_moment, i: upper_triangle(&o.inertia) }
    }

    /// The second moment about the line through the reference point along unit `z`:
    /// z·(I z) in [`Outboard::about_axis`]'s order, so the values alone equal those a
    /// gradient call returns for the same pass, bit for bit.
    #[inline(always)]
    fn about_axis(&self, z: &Vector3<f64>) -> f64 {
        z.dot(&(self.inertia() * z))
    }

    /// The inertia as a full symmetric 3×3 matrix.
    #[inline(always)]
    pub(crate) fn inertia(&self) -> Matrix3<f64> {
        let [xx, yy, zz, xy, xz, yz] = self.i;
        Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }

    /// The same set seen from a point `d` = a − b away (reference moved from a to b):
    /// I += (2 d·h + m|d|²)E − d hᵀ − h dᵀ − m d dᵀ, h += m d — [`Outboard::shifted`].
    /// With g = h + (m/2) d the inertia's change is 2(d·g)E − d gᵀ − g dᵀ: 43 flops, not 58.
    #[inline(always)]
    pub(crate) fn shift(&mut self, d: &Vector3<f64>) {
        let (m, h) = (self.mass, self.h);
        let g = h + d * (0.5 * m);
        let s = 2.0 * d.dot(&g);
        // d_a g_b + g_a d_b, subtracted (−x − y rounds as −(x + y): no negations)
        let off = |a: usize, b: usize| d[a] * g[b] + g[a] * d[b];
        let diagonal = |a: usize| 2.0 * (d[a] * g[a]);
        self.i[0] += s - diagonal(0);
        self.i[1] += s - diagonal(1);
        self.i[2] += s - diagonal(2);
        self.i[3] -= off(0, 1);
        self.i[4] -= off(0, 2);
        self.i[5] -= off(1, 2);
        self.h += d * m;
    }

    #[inline(always)]
    pub(crate) fn add(&mut self, o: &Sym) {
        self.mass += o.mass;
        self.h += o.h;
        for (a, b) in self.i.iter_mut().zip(&o.i) {
            *a += b;
        }
    }

    #[inline(always)]
    fn outboard(&self) -> Outboard {
        Outboard { mass: self.mass, first_moment: self.h, inertia: self.inertia() }
    }
}

/// The six entries xx, yy, zz, xy, xz, yz of a symmetric matrix's upper triangle.
#[inline(always)]
fn upper_triangle(i: &Matrix3<f64>) -> [f64; 6] {
    [i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]]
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
