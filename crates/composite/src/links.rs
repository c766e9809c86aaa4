//! The link moments a backward pass reads, checked per call or once: a plain slice is
//! scanned for finiteness on every call (209 of the ~2 780 instructions of the Panda's δ̂
//! straight from q), [`LinkMoments`] once when it is made — what a control loop that keeps
//! its robot's moments hands the passes.

use std::ops::Deref;

use faultline_moments::Moments;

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
}

impl LinkMoments {
    /// Checks `moments` (n + 1 entries for an n-joint chain, at least the base's) and keeps
    /// them; [`InputError::NonFiniteMoments`](crate::InputError::NonFiniteMoments) names
    /// the first link with a non-finite entry.
    pub fn new(moments: Vec<Moments>) -> Result<LinkMoments> {
        let n = moments.len().saturating_sub(1);
        check::link_moments(&moments, n)?;
        Ok(LinkMoments { moments })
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

/// Link moments as the passes take them: n + 1 entries, link k's at `[k]` in link frame k,
/// and the check for an n-joint chain that they still need (a slice, `Vec` or array: length
/// and finiteness on every call; [`LinkMoments`]: the length alone).
pub trait Links {
    /// The moments, link k's at `[k]`.
    fn moments(&self) -> &[Moments];
    /// Checks them for an n-joint chain.
    fn check(&self, n: usize) -> Result<()>;
}

impl Links for [Moments] {
    fn moments(&self) -> &[Moments] {
        self
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::link_moments(self, n)
    }
}

impl Links for Vec<Moments> {
    fn moments(&self) -> &[Moments] {
        self
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::link_moments(self, n)
    }
}

impl<const N: usize> Links for [Moments; N] {
    fn moments(&self) -> &[Moments] {
        self
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::link_moments(self, n)
    }
}

/// Through a reference or a smart pointer, as the pointee.
impl<T: Links + ?Sized> Links for &T {
    fn moments(&self) -> &[Moments] {
        (**self).moments()
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        (**self).check(n)
    }
}

impl<T: Links + ?Sized> Links for Box<T> {
    fn moments(&self) -> &[Moments] {
        (**self).moments()
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        (**self).check(n)
    }
}

impl<T: Links + ?Sized> Links for std::sync::Arc<T> {
    fn moments(&self) -> &[Moments] {
        (**self).moments()
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        (**self).check(n)
    }
}

impl Links for LinkMoments {
    fn moments(&self) -> &[Moments] {
        &self.moments
    }
    #[inline]
    fn check(&self, n: usize) -> Result<()> {
        check::length(Input::LinkMoments, n + 1, self.moments.len())
    }
}
