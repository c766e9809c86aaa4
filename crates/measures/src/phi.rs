//! φ, the shape of the point error of a revolute joint: e² = φ(q̃)·‖r*‖² (1).

use std::any::Any;

use faultline_kinematics::trig::{self, small_cos, small_sin};

/// A point-error shape φ(q̃): even, non-negative and differentiable, φ(0) = 0. A φ of your
/// own implements [`Phi::value`] and [`Phi::derivative`]; the other methods have defaults
/// (a φ with trigonometry may override the batch ones to evaluate several joints at once).
/// A measure [`MeasureScratch`](crate::MeasureScratch) evaluates φ on every call unless told
/// to keep its values ([`MeasureScratch::memoize`](crate::MeasureScratch::memoize)). A φ is
/// `'static` (`Any`): the memo tells two φ apart by their type.
pub trait Phi: Any + Sync {
    /// φ(q̃), dimensionless; q̃ in rad.
    fn value(&self, q: f64) -> f64;
    /// dφ/dq̃, per rad.
    fn derivative(&self, q: f64) -> f64;
    /// φ(q) and φ′(q) together, sharing their trigonometry where they have some (the
    /// gradient pass calls this once per joint); by default `value` then `derivative`.
    fn value_and_derivative(&self, q: f64) -> (f64, f64) {
        (self.value(q), self.derivative(q))
    }
    /// φ(`q[i]`) into `value[i]` for every i (the shorter length): what the all-joint values
    /// read of φ, in one call so that a φ with trigonometry can evaluate several joints per
    /// instruction; by default `value` per joint, and it must give the same numbers. The
    /// measures pass every revolute joint's error, and 0 for a prismatic joint's (metres).
    fn values(&self, q: &[f64], value: &mut [f64]) {
        for (v, qi) in value.iter_mut().zip(q) {
            *v = self.value(*qi);
        }
    }
    /// φ(`q[i]`) into `value[i]` and φ′(`q[i]`) into `derivative[i]` for every i (the shortest
    /// length): [`Phi::values`] for the all-joint gradients; by default
    /// `value_and_derivative` per joint, and it must give the same numbers.
    fn values_and_derivatives(&self, q: &[f64], value: &mut [f64], derivative: &mut [f64]) {
        for ((v, d), qi) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
            (*v, *d) = self.value_and_derivative(*qi);
        }
    }
    /// The name used in output (`path-length`, `euclidean`, ...); `custom φ` unless given.
    fn name(&self) -> &str {
        "custom φ"
    }
}

/// Path length with healthy joints stationary, φ = q̃² (2).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PathLength;

/// Euclidean distance between the point before and after, φ = 2(1 − cos q̃) (3).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EuclideanDistance;

impl Phi for PathLength {
    fn value(&self, q: f64) -> f64 {
        q * q
    }
    fn derivative(&self, q: f64) -> f64 {
        2.0 * q
    }
    fn name(&self) -> &str {
        "path-length"
    }
}

/// The half angles up to which [`EuclideanDistance`]'s batches evaluate the polynomials
/// alone: |q̃/2| ≤ π/4, any calibration or small free-swinging error. There
/// [`trig::sin_cos`] (which the one-joint methods call) takes k = 0 and gives the same
/// numbers bit for bit; beyond, each joint goes through it.
const POLYNOMIAL_UP_TO: f64 = trig::POLYNOMIAL_UP_TO;

/// Whether every half angle of `q` is within [`POLYNOMIAL_UP_TO`] (NaN is not): one branch
/// for a whole batch.
#[inline(always)]
fn all_small(q: &[f64]) -> bool {
    q.iter().fold(true, |ok, v| ok & ((0.5 * v).abs() <= POLYNOMIAL_UP_TO))
}

impl Phi for EuclideanDistance {
    fn value(&self, q: f64) -> f64 {
        // 2(1 − cos q) = 4 sin²(q/2), without the cancellation near 0.
        let s = trig::sin_cos(0.5 * q).0;
        4.0 * s * s
    }
    fn derivative(&self, q: f64) -> f64 {
        // 2 sin q = 4 sin(q/2) cos(q/2): the value's half angle
        let (s, c) = trig::sin_cos(0.5 * q);
        4.0 * s * c
    }
    fn value_and_derivative(&self, q: f64) -> (f64, f64) {
        let (s, c) = trig::sin_cos(0.5 * q);
        (4.0 * s * s, 4.0 * s * c)
    }
    fn values(&self, q: &[f64], value: &mut [f64]) {
        // the same numbers as `value`; with every half angle small, a loop without
        // branches that runs two joints per instruction instead of a libm call per joint
        if all_small(q) {
            for (v, qi) in value.iter_mut().zip(q) {
                let s = small_sin(0.5 * qi);
                *v = 4.0 * s * s;
            }
        } else {
            for (v, qi) in value.iter_mut().zip(q) {
                *v = self.value(*qi);
            }
        }
    }
    fn values_and_derivatives(&self, q: &[f64], value: &mut [f64], derivative: &mut [f64]) {
        if all_small(q) {
            for ((v, d), qi) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
                let (s, c) = (small_sin(0.5 * qi), small_cos(0.5 * qi));
                (*v, *d) = (4.0 * s * s, 4.0 * s * c);
            }
        } else {
            for ((v, d), qi) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
                (*v, *d) = self.value_and_derivative(*qi);
            }
        }
    }
    fn name(&self) -> &str {
        "euclidean"
    }
}

/// The two φ of the paper, as a value (for command lines and configuration files).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhiKind {
    /// φ = q̃² (2).
    PathLength,
    /// φ = 2(1 − cos q̃) (3).
    Euclidean,
}

impl PhiKind {
    /// The φ this names.
    pub fn phi(self) -> &'static dyn Phi {
        match self {
            PhiKind::PathLength => &PathLength,
            PhiKind::Euclidean => &EuclideanDistance,
        }
    }
}

impl PhiKind {
    /// The name used in output and on the command line (`path-length`, `euclidean`).
    pub fn as_str(self) -> &'static str {
        self.phi().name()
    }
}

impl std::str::FromStr for PhiKind {
    type Err = crate::error::MeasuresError;
    /// `path-length` (or `path_length`, `pathlength`) and `euclidean` (or `distance`).
    fn from_str(s: &str) -> crate::error::Result<Self> {
        match s {
            "path-length" | "path_length" | "pathlength" => Ok(PhiKind::PathLength),
            "euclidean" | "distance" => Ok(PhiKind::Euclidean),
            _ => Err(crate::error::MeasuresError::UnknownPhi { name: s.to_string() }),
        }
    }
}
