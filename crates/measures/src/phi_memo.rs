//! φ and φ′ at every joint's error, evaluated once per call for all joints, and (opt-in,
//! [`MeasureScratch::memoize`](crate::MeasureScratch::memoize)) kept for the next call while the
//! errors do not change.

use std::any::{Any, TypeId};

use faultline_kinematics::JointKind;

use crate::phi::Phi;

/// φ and φ′ at every joint's error, from one [`Phi::values`] or
/// [`Phi::values_and_derivatives`] call (several joints per instruction), kept for the next
/// call when the scratch was told to remember this φ.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PhiValues {
    /// φ(q̃_i) at `[i-1]`.
    pub(crate) value: Vec<f64>,
    /// φ′(q̃_i) at `[i-1]`, per rad (left as it was by a values-only call).
    pub(crate) derivative: Vec<f64>,
    /// The errors φ was evaluated at, when some joint is prismatic (its entry 0).
    pub(crate) input: Vec<f64>,
    /// The φ whose values may be kept ([`MeasureScratch::memoize`](crate::MeasureScratch::memoize)).
    pub(crate) remembered: Option<Remembered>,
    /// What `value` (and `derivative`) hold, when they are the remembered φ's at the errors
    /// `seen`: whether they came from [`Phi::values_and_derivatives`] (else
    /// [`Phi::values`]); `None` when they are not to be reused. (So two scratch values holding
    /// the same numbers can compare unequal.)
    pub(crate) held: Option<Held>,
    /// The errors (as φ took them) of the evaluation `held` describes.
    pub(crate) seen: Vec<f64>,
}

/// A φ a scratch keeps values of, by identity: its type and its address. Two φ of one type
/// at one address are one object (or, for a φ with no data, two that compute alike).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Remembered {
    /// The φ's concrete type.
    ty: TypeId,
    /// Its address (only compared, never dereferenced).
    at: usize,
}

impl Remembered {
    /// The identity of `phi`.
    #[inline(always)]
    pub(crate) fn of(phi: &dyn Phi) -> Remembered {
        let any: &dyn Any = phi;
        Remembered { ty: any.type_id(), at: (phi as *const dyn Phi).cast::<()>() as usize }
    }

    /// Whether `phi` is this φ.
    #[inline(always)]
    fn is(&self, phi: &dyn Phi) -> bool {
        *self == Remembered::of(phi)
    }
}

/// How much of the remembered φ a [`PhiValues`] holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Held {
    /// Whether they came from `values_and_derivatives` (a values-only call does not reuse
    /// those: a φ need not round its two methods' values alike).
    derivatives: bool,
}

/// The joint errors φ is evaluated at: `errors` as they are when every joint is revolute,
/// else a copy in `scratch` with each prismatic joint's entry (m, which φ does not take) 0.
fn revolute_errors<'a>(kinds: &[JointKind], errors: &'a [f64], scratch: &'a mut [f64]) -> &'a [f64] {
    if !kinds.contains(&JointKind::Prismatic) {
        return errors;
    }
    for ((s, e), kind) in scratch.iter_mut().zip(errors).zip(kinds) {
        *s = if *kind == JointKind::Revolute { *e } else { 0.0 };
    }
    scratch
}

impl PhiValues {
    /// n joints' worth, holding nothing.
    pub(crate) fn new(n: usize) -> PhiValues {
        let zeros = || vec![0.0; n];
        PhiValues {
            value: zeros(),
            derivative: zeros(),
            input: zeros(),
            remembered: None,
            held: None,
            seen: zeros(),
        }
    }

    /// φ(q̃_i) (and φ′(q̃_i) if `derivatives`) for every joint, q̃_i = `errors[i-1]` for a
    /// revolute joint and 0 for a prismatic one; the last call's numbers when φ is the
    /// remembered one and the method (values alone, or with φ′) and the errors' bits are the
    /// same (compared in integer registers, so a calibration model's constant errors cost
    /// no trigonometry after the first call).
    pub(crate) fn evaluate(&mut self, phi: &dyn Phi, kinds: &[JointKind], errors: &[f64], derivatives: bool) {
        let PhiValues { value, derivative, input, remembered, held, seen } = self;
        let q = revolute_errors(kinds, errors, input);
        let keep = remembered.is_some_and(|r| r.is(phi));
        if let (true, Some(h)) = (keep, *held) {
            let same = q.iter().zip(seen.iter()).all(|(a, b)| a.to_bits() == b.to_bits());
            if h.derivatives == derivatives && same {
                return;
            }
        }
        // nothing is held while φ writes (a φ that panics part-way leaves no memo behind)
        *held = None;
        if derivatives {
            phi.values_and_derivatives(q, value, derivative);
        } else {
            phi.values(q, value);
        }
        if keep {
            *held = Some(Held { derivatives });
            seen.copy_from_slice(q);
        }
    }

    /// Joint `i`'s (0-based) φ and φ′.
    #[inline(always)]
    pub(crate) fn at(&self, i: usize) -> (f64, f64) {
        (self.value[i], self.derivative[i])
    }
}
