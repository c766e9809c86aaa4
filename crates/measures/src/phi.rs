//! φ, the shape of the point error of a revolute joint: e² = φ(q̃)·‖r*‖² (1).

/// A point-error shape φ(q̃): even, non-negative and differentiable, φ(0) = 0.
pub trait Phi: Sync {
    /// φ(q̃), dimensionless; q̃ in rad.
    fn value(&self, q: f64) -> f64;
    /// dφ/dq̃, per rad.
    fn derivative(&self, q: f64) -> f64;
    /// φ(q) and φ′(q) together, sharing their trigonometry where they have some (the
    /// gradient pass calls this once per joint); by default `value` then `derivative`.
    fn value_and_derivative(&self, q: f64) -> (f64, f64) {
        (self.value(q), self.derivative(q))
    }
    /// The name used in output (`path-length`, `euclidean`, ...).
    fn name(&self) -> &str;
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

impl Phi for EuclideanDistance {
    fn value(&self, q: f64) -> f64 {
        // 2(1 − cos q) = 4 sin²(q/2), without the cancellation near 0.
        let s = libm::sin(0.5 * q);
        4.0 * s * s
    }
    fn derivative(&self, q: f64) -> f64 {
        2.0 * libm::sin(q)
    }
    fn value_and_derivative(&self, q: f64) -> (f64, f64) {
        // 4 sin²(q/2) and 2 sin q = 4 sin(q/2) cos(q/2), one argument reduction
        let (s, c) = libm::sincos(0.5 * q);
        (4.0 * s * s, 4.0 * s * c)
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
