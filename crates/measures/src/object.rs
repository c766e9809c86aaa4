//! One object Ω_K rigidly attached to link K, as the objects of a measure: δ̂_i over
//! {Ω_K} is the single-object measure o_i(Ω_K) (7), (14), (15), and only joints 1..K move
//! it (18).

use faultline_composite::check;
use faultline_composite::{InputError, Links};
use faultline_moments::Moments;

/// One object on link `link` (0..=n; 0, the base, moves with no joint), its moments in that
/// link's frame: hand it to [`multi_object_measures`](crate::multi_object_measures) or
/// [`multi_object_gradients`](crate::multi_object_gradients) for o_i(Ω_K) and its gradient.
///
/// ```
/// use faultline_measures::{Links, Moments, Object};
/// let m = Moments::default();
/// let object = Object { link: 3, moments: &m };
/// assert!(object.link(3).is_some() && object.link(2).is_none());
/// assert!(object.check(7).is_ok() && object.check(2).is_err()); // link 3 of a 2-joint chain
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Object<'a> {
    /// The link K it is attached to (0..=n).
    pub link: usize,
    /// Its moments in link frame K.
    pub moments: &'a Moments,
}

impl Links for Object<'_> {
    #[inline(always)]
    fn link(&self, k: usize) -> Option<&Moments> {
        (k == self.link).then_some(self.moments)
    }

    fn check(&self, n: usize) -> faultline_composite::Result<()> {
        check::link(self.link, n)?;
        if !self.moments.is_finite() {
            return Err(InputError::NonFiniteMoments { link: self.link });
        }
        Ok(())
    }

    fn last_link(&self, n: usize) -> usize {
        self.link.min(n)
    }
}
