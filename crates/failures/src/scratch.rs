//! The reusable memory of a failure model for one n-joint chain: the per-joint reports every
//! model writes ([`FailureScratch::status`]), and one slot for the scratch a particular model
//! keeps between calls ([`ModelScratch`]) — the free-swinging model's outboard sums,
//! gravity loads and settled-row columns live there, in a type that model defines and
//! makes ([`crate::FreeSwingingScratch`]), not in fields every model carries.

use std::any::Any;
use std::fmt::{self, Debug};

use faultline_composite::check::{self, Input};

use crate::error::Result;
use crate::status::Status;

/// Scratch memory a failure model keeps between calls in a [`FailureScratch`]'s slot: made by
/// the model ([`crate::FailureModel::new_scratch`]), found again by its type
/// ([`FailureScratch::model_scratch`], [`FailureScratch::parts`]).
pub trait ModelScratch: Any + Clone + Debug + Send + Sync {
    /// The number of joints the scratch was made for.
    fn dof(&self) -> usize;
}

/// The erased form of a model's scratch in the slot.
type Erased = dyn Any + Send + Sync;

/// A model's scratch, its type erased, with what a [`FailureScratch`] needs to copy and show it.
struct Slot {
    scratch: Box<Erased>,
    copy: fn(&Erased) -> Option<Box<Erased>>,
    show: fn(&Erased, &mut fmt::Formatter<'_>) -> fmt::Result,
}

impl Slot {
    fn new<T: ModelScratch>(scratch: T) -> Slot {
        Slot { scratch: Box::new(scratch), copy: copy::<T>, show: show::<T> }
    }

    fn try_clone(&self) -> Option<Slot> {
        (self.copy)(&*self.scratch).map(|scratch| Slot { scratch, copy: self.copy, show: self.show })
    }
}

impl Debug for Slot {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        (self.show)(&*self.scratch, f)
    }
}

/// A copy of a `T` behind `scratch`.
fn copy<T: ModelScratch>(scratch: &Erased) -> Option<Box<Erased>> {
    scratch.downcast_ref::<T>().map(|t| Box::new(t.clone()) as Box<Erased>)
}

/// The `Debug` form of a `T` behind `scratch`.
fn show<T: ModelScratch>(scratch: &Erased, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    match scratch.downcast_ref::<T>() {
        Some(t) => t.fmt(f),
        None => f.write_str("?"),
    }
}

/// Reusable memory and per-joint reports of a failure model for one n-joint chain; made
/// once ([`crate::FailureModel::new_scratch`], or [`FailureScratch::new`] for a model without
/// scratch), refilled by every [`crate::FailureModel::evaluate`] without allocating.
#[derive(Debug)]
pub struct FailureScratch {
    /// What the model found for each joint, `status[i-1]` for joint i.
    pub status: Vec<Status>,
    /// The scratch of the model that last needed one, if any.
    scratch: Option<Slot>,
}

impl Clone for FailureScratch {
    fn clone(&self) -> Self {
        FailureScratch {
            status: self.status.clone(),
            scratch: self.scratch.as_ref().and_then(Slot::try_clone),
        }
    }
}

impl FailureScratch {
    /// Memory for an n-joint chain, every joint [`Status::Healthy`], no model scratch yet (a
    /// model that keeps some makes it on its first call; [`crate::FailureModel::new_scratch`]
    /// makes it up front).
    ///
    /// ```
    /// let ws = faultline_failures::FailureScratch::new(3);
    /// assert_eq!(ws.dof(), 3);
    /// ```
    pub fn new(n: usize) -> Self {
        FailureScratch { status: vec![Status::Healthy; n], scratch: None }
    }

    /// Memory for an n-joint chain holding a model's `scratch` (made for n joints).
    pub fn with_model_scratch(n: usize, scratch: impl ModelScratch) -> Self {
        FailureScratch { status: vec![Status::Healthy; n], scratch: Some(Slot::new(scratch)) }
    }

    /// Number of joints n this workspace serves.
    pub fn dof(&self) -> usize {
        self.status.len()
    }

    /// The status of the joint at `index` (0..n, joint index+1), or an error when it
    /// does not exist.
    pub fn status_of(&self, index: usize) -> Result<Status> {
        check::joint_index(index, self.dof())?;
        Ok(self.status[index])
    }

    /// Checks that this workspace was made for an n-joint chain (Pinocchio's
    /// `checkData`); every model's `evaluate` calls it at the door.
    ///
    /// ```
    /// let ws = faultline_failures::FailureScratch::new(3);
    /// assert!(ws.check(3).is_ok() && ws.check(4).is_err());
    /// ```
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::Scratch, n, self.status.len())?;
        Ok(())
    }

    /// The model scratch of type `T` in this workspace, if the slot holds one.
    pub fn model_scratch<T: ModelScratch>(&self) -> Option<&T> {
        self.scratch.as_ref()?.scratch.downcast_ref()
    }

    /// The per-joint reports and the model scratch of type `T`, borrowed together (a model
    /// writes both in one pass). When the slot holds no `T` made for [`FailureScratch::dof`]
    /// joints, `make()` fills it first — the one allocation, on a model's first call with a
    /// workspace it did not make; every later call finds it.
    pub fn parts<T: ModelScratch>(&mut self, make: impl FnOnce() -> T) -> (&mut [Status], &mut T) {
        let n = self.status.len();
        if self.model_scratch::<T>().is_none_or(|s| s.dof() != n) {
            self.scratch = Some(Slot::new(make()));
        }
        match self.scratch.as_mut().and_then(|s| s.scratch.downcast_mut::<T>()) {
            Some(s) => (&mut self.status, s),
            None => unreachable!("the scratch slot was just filled with a T"),
        }
    }

    /// Every joint [`Status::Healthy`] again (each model's first step).
    pub(crate) fn reset(&mut self) {
        self.status.fill(Status::Healthy);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq)]
    struct Counts(Vec<u32>);

    impl ModelScratch for Counts {
        fn dof(&self) -> usize {
            self.0.len()
        }
    }

    #[test]
    fn the_slot_is_made_once_found_by_type_and_cloned_with_the_workspace() {
        let mut ws = FailureScratch::new(2);
        assert!(ws.model_scratch::<Counts>().is_none());
        let (status, counts) = ws.parts(|| Counts(vec![0; 2]));
        assert_eq!(status.len(), 2);
        counts.0[1] = 7;
        // found again, not remade
        let (_, counts) = ws.parts(|| Counts(vec![0; 2]));
        assert_eq!(counts.0, [0, 7]);
        let copy = ws.clone();
        assert_eq!(copy.model_scratch::<Counts>(), Some(&Counts(vec![0, 7])));
        // a scratch for another joint count is remade
        let mut other = FailureScratch::with_model_scratch(3, Counts(vec![1; 2]));
        assert_eq!(other.parts(|| Counts(vec![0; 3])).1 .0, [0, 0, 0]);
        assert!(format!("{copy:?}").contains("Counts([0, 7])"));
    }
}
