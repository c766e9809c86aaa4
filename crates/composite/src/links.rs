//! The link moments a backward pass reads, checked per call or once: a plain slice is
//! scanned for finiteness on every call, [`LinkMoments`] once when it is made — what a
//! control loop that keeps its robot's moments hands the passes. `LinkMoments` also keeps
//! each link split for rotation ([`SplitMoments`]), which every world-axes pass reads when
//! handed one.

use std::ops::Deref;

use faultline_moments::{principal_of, Moments};
use nalgebra::{Matrix3, Vector3};

use crate::check::{self, Input, Result};

/// A chain's link moments, checked once: n + 1 entries, link k's at `[k]` in link frame k
/// (the base's at `[0]`, which no joint moves), every m, h and I finite.
///
/// ```
/// use faultline_composite::{LinkMoments, Links};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let links = LinkMoments::new(vec![Moments::default(), bob, bob]).unwrap();
/// assert_eq!(links.dof(), 2);
/// assert!(links.check(2).is_ok() && links.check(3).is_err());
/// let bad = Moments::from_inertial(f64::NAN, Vector3::zeros(), Matrix3::zeros());
/// assert!(LinkMoments::new(vec![Moments::default(), bad]).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LinkMoments {
    moments: Vec<Moments>,
    /// The same moments split for rotation, link k's at `[k]`; `None` if one would not
    /// split to within [`SplitMoments::TOLERANCE`] (e.g. entries near f64::MAX or
    /// subnormal, or an I asymmetric beyond rounding), and then every pass rotates I.
    split: Option<Vec<SplitMoments>>,
}

/// A link's moments as a world-axes pass rotates them fastest (link frame): mass, first
/// moment, and the inertia about the frame origin split as I = λE + a aᵀ + b bᵀ, with λ its
/// smallest principal moment and a, b the other two principal axes scaled by √(λ₂ − λ) and
/// √(λ₃ − λ). Then R I Rᵀ = λE + (Ra)(Ra)ᵀ + (Rb)(Rb)ᵀ: with R h, three products R v and
/// 21 flops for the six entries, 66 flops against 90 for R h and R I Rᵀ.
///
/// ```
/// use faultline_composite::SplitMoments;
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let rod = Moments::from_inertial(2.0, Vector3::new(0.5, 0.0, 0.0), Matrix3::from_diagonal(&Vector3::new(0.0, 0.1, 0.1)));
/// let split = SplitMoments::of(&rod).unwrap();
/// assert!((split.inertia() - rod.inertia).norm() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitMoments {
    /// m = ∫ρ dω (ρ-units: kg for physical moments).
    pub mass: f64,
    /// h = ∫ρ r dω, link frame (ρ-units × m).
    pub first_moment: Vector3<f64>,
    /// λ: the smallest principal moment of the inertia about the frame origin (ρ-units × m²).
    pub floor: f64,
    /// a: the middle principal axis, scaled by √(λ₂ − λ), link frame (√(ρ-units) × m).
    pub a: Vector3<f64>,
    /// b: the largest principal axis, scaled by √(λ₃ − λ), link frame (√(ρ-units) × m).
    pub b: Vector3<f64>,
}

impl SplitMoments {
    /// How far λE + a aᵀ + b bᵀ may be from I, relative to I's largest entry, for the split
    /// to stand in for I (nalgebra's symmetric eigensolver: up to ~22 ε on physical
    /// tensors, ~60 ε on tiny ones, in the review's 10⁶ samples).
    pub const TOLERANCE: f64 = 64.0 * f64::EPSILON;

    /// `m` split; `None` if its inertia is not finite or does not split to within
    /// [`SplitMoments::TOLERANCE`].
    pub fn of(m: &Moments) -> Option<SplitMoments> {
        let principal = principal_of(&m.inertia)?;
        let [low, mid, high] = [principal.values.x, principal.values.y, principal.values.z];
        let axes = principal.axes.matrix();
        let scaled = |c: usize, value: f64| axes.column(c) * (value - low).max(0.0).sqrt();
        let split =
            SplitMoments { mass: m.m, first_moment: m.h, floor: low, a: scaled(1, mid), b: scaled(2, high) };
        // (an eigensolver overflow can leave NaN in λ or the axes, which `amax` may skip)
        let finite = split.floor.is_finite() && split.a.iter().chain(split.b.iter()).all(|v| v.is_finite());
        let scale = m.inertia.amax();
        let off = (split.inertia() - m.inertia).amax();
        (finite && off <= Self::TOLERANCE * scale).then_some(split)
    }

    /// λE + a aᵀ + b bᵀ: the inertia about the frame origin this split stands for (link
    /// frame, ρ-units × m²).
    pub fn inertia(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal_element(self.floor) + self.a * self.a.transpose() + self.b * self.b.transpose()
    }
}

impl LinkMoments {
    /// Checks `moments` (n + 1 entries for an n-joint chain, at least the base's) and keeps
    /// them; [`InputError::NonFiniteMoments`](crate::InputError::NonFiniteMoments) names
    /// the first link with a non-finite entry.
    pub fn new(moments: Vec<Moments>) -> Result<LinkMoments> {
        let n = moments.len().saturating_sub(1);
        check::link_moments(&moments, n)?;
        let split = moments.iter().map(SplitMoments::of).collect();
        Ok(LinkMoments { moments, split })
    }

    /// The moments split for a world-axes pass, link k's at `[k]` ([`SplitMoments`]); `None`
    /// if a link's inertia did not split to within [`SplitMoments::TOLERANCE`].
    pub fn split(&self) -> Option<&[SplitMoments]> {
        self.split.as_deref()
    }

    /// The joint count n of the chain these are for (entries − 1).
    pub fn dof(&self) -> usize {
        self.moments.len() - 1
    }

    /// The moments, link k's at `[k]`.
    pub fn as_slice(&self) -> &[Moments] {
        &self.moments
    }

    /// The moments back, for editing (make a new `LinkMoments` to use them again).
    pub fn into_inner(self) -> Vec<Moments> {
        self.moments
    }
}

impl Deref for LinkMoments {
    type Target = [Moments];

    fn deref(&self) -> &[Moments] {
        &self.moments
    }
}

/// Link moments as the passes take them: link k's moments in link frame k for k = 0..=n
/// (the base's, k = 0, moves with no joint), and the check for an n-joint chain that they
/// still need. A slice, `Vec` or array of n + 1 [`Moments`] is checked (length and
/// finiteness) on every call; a [`LinkMoments`] was checked once when made and is rotated in
/// its split form. Implement it for another source of moments (one object on one link, say).
pub trait Links {
    /// Link k's moments in link frame k, or `None` for a link that carries nothing.
    fn link(&self, k: usize) -> Option<&Moments>;
    /// Checks them for an n-joint chain.
    fn check(&self, n: usize) -> Result<()>;
    /// The same moments split for rotation, link k's at `[k]`, if kept ([`LinkMoments`]
    /// keeps them; a slice does not).
    fn split(&self) -> Option<&[SplitMoments]> {
        None
    }
    /// The outermost link carrying moments, of an n-joint chain (n unless fewer): the
    /// joints beyond it move nothing.
    fn last_link(&self, n: usize) -> usize {
        n
    }
}

impl Links for [Moments] {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        self.get(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::link_moments(self, n)
    }
}

impl Links for Vec<Moments> {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        self.get(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::link_moments(self, n)
    }
}

impl<const N: usize> Links for [Moments; N] {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        self.get(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::link_moments(self, n)
    }
}

/// Through a reference or a smart pointer, as the pointee.
impl<T: Links + ?Sized> Links for &T {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        (**self).link(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        (**self).check(n)
    }
    fn split(&self) -> Option<&[SplitMoments]> {
        (**self).split()
    }
    fn last_link(&self, n: usize) -> usize {
        (**self).last_link(n)
    }
}

impl<T: Links + ?Sized> Links for Box<T> {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        (**self).link(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        (**self).check(n)
    }
    fn split(&self) -> Option<&[SplitMoments]> {
        (**self).split()
    }
    fn last_link(&self, n: usize) -> usize {
        (**self).last_link(n)
    }
}

impl<T: Links + ?Sized> Links for std::sync::Arc<T> {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        (**self).link(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        (**self).check(n)
    }
    fn split(&self) -> Option<&[SplitMoments]> {
        (**self).split()
    }
    fn last_link(&self, n: usize) -> usize {
        (**self).last_link(n)
    }
}

impl Links for LinkMoments {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        self.moments.get(k)
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::length(Input::LinkMoments, n + 1, self.moments.len())
    }
    fn split(&self) -> Option<&[SplitMoments]> {
        LinkMoments::split(self)
    }
}
