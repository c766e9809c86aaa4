//! The reusable memory of a failure model for one n-joint chain: the per-joint reports every
//! model writes ([`Workspace::status`]), and one slot for the scratch a particular model
//! keeps between calls ([`ModelScratch`]) — the free-swinging model's outboard sums,
//! gravity loads and settled-row columns live there, in a type that model defines and
//! makes ([`crate::FreeSwingingScratch`]), not in fields every model carries.

use std::any::Any;
use std::fmt::Debug;

use faultline_composite::check::{self, Input};

use crate::error::Result;
use crate::status::Status;

/// Scratch memory a failure model keeps between calls in a [`Workspace`]'s slot: made by
/// the model ([`crate::FailureModel::workspace`]), found again by its type
/// ([`Workspace::scratch`], [`Workspace::parts`]).
pub trait ModelScratch: Any + Debug + Send + Sync {
    /// The number of joints the scratch was made for.
    fn dof(&self) -> usize;

    /// A boxed copy (so that a [`Workspace`] can be cloned).
    fn boxed_clone(&self) -> Box<dyn ModelScratch>;
}

/// Reusable memory and per-joint reports of a failure model for one n-joint chain; made
/// once ([`crate::FailureModel::workspace`], or [`Workspace::new`] for a model without
/// scratch), refilled by every [`crate::FailureModel::evaluate`] without allocating.
#[derive(Debug)]
pub struct Workspace {
    /// What the model found for each joint, `status[i-1]` for joint i.
    pub status: Vec<Status>,
    /// The scratch of the model that last needed one, if any.
    scratch: Option<Box<dyn ModelScratch>>,
}

impl Clone for Workspace {
    fn clone(&self) -> Self {
        Workspace { status: self.status.clone(), scratch: self.scratch.as_ref().map(|s| s.boxed_clone()) }
    }
}

impl Workspace {
    /// Memory for an n-joint chain, every joint [`Status::Healthy`], no model scratch yet (a
    /// model that keeps some makes it on its first call; [`crate::FailureModel::workspace`]
    /// makes it up front).
    ///
    /// ```
    /// let ws = faultline_failures::Workspace::new(3);
    /// assert_eq!(ws.dof(), 3);
    /// ```
    pub fn new(n: usize) -> Self {
        Workspace { status: vec![Status::Healthy; n], scratch: None }
    }

    /// Memory for an n-joint chain holding a model's `scratch` (made for n joints).
    pub fn with_scratch(n: usize, scratch: impl ModelScratch) -> Self {
        Workspace { status: vec![Status::Healthy; n], scratch: Some(Box::new(scratch)) }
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
    /// let ws = faultline_failures::Workspace::new(3);
    /// assert!(ws.check(3).is_ok() && ws.check(4).is_err());
    /// ```
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::Workspace, n, self.status.len())?;
        Ok(())
    }

    /// The model scratch of type `T` in this workspace, if the slot holds one.
    pub fn scratch<T: ModelScratch>(&self) -> Option<&T> {
        let any: &dyn Any = self.scratch.as_deref()?;
        any.downcast_ref()
    }

    /// The per-joint reports and the model scratch of type `T`, borrowed together (a model
    /// writes both in one pass). When the slot holds no `T` made for [`Workspace::dof`]
    /// joints, `make()` fills it first — the one allocation, on a model's first call with a
    /// workspace it did not make; every later call finds it.
    pub fn parts<T: ModelScratch>(&mut self, make: impl FnOnce() -> T) -> (&mut [Status], &mut T) {
        let n = self.status.len();
        if self.scratch::<T>().is_none_or(|s| s.dof() != n) {
            self.scratch = Some(Box::new(make()));
        }
        let slot: Option<&mut dyn Any> = self.scratch.as_deref_mut().map(|s| s as &mut dyn Any);
        match slot.and_then(|s| s.downcast_mut::<T>()) {
            Some(s) => (&mut self.status, s),
            None => unreachable!("the scratch slot was just filled with a T"),
        }
    }

    /// Every joint [`Status::Healthy`] again (each model's first step).
    pub(crate) fn reset(&mut self) {
        self.status.fill(Status::Healthy);
    }
}
