//! The failures crate's error type.

use faultline_kinematics::KinematicsError;
use faultline_measures::MeasuresError;
use faultline_moments::MomentsError;

/// Bad input to a failure model or a failure spec; every variant names what is wrong.
#[derive(Debug, thiserror::Error)]
pub enum FailuresError {
    /// An input has the wrong number of entries.
    #[error("{what} has {got} entries but the chain needs {expected}")]
    WrongLength {
        /// Which input.
        what: &'static str,
        /// Entries needed.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A value (joint value, bound, locked value, gravity, ...) is NaN or infinite.
    #[error("joint {joint}: {what} is not finite ({value})")]
    NonFinite {
        /// The joint, 1..n (0 when the value belongs to no joint, e.g. gravity).
        joint: usize,
        /// Which quantity.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A joint number is outside 1..=n.
    #[error("joint {joint} does not exist (joints are 1..={n})")]
    JointOutOfRange {
        /// The joint asked for.
        joint: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A calibration bound is negative (a bound is a magnitude).
    #[error("joint {joint}: calibration bound {value} is negative (a bound is a magnitude)")]
    NegativeBound {
        /// The joint, 1..n.
        joint: usize,
        /// The bound.
        value: f64,
    },
    /// A link's physical moments are not finite or its mass is negative.
    #[error("link {link}: physical moments are not finite or the mass is negative")]
    BadMoments {
        /// The link, 1..n.
        link: usize,
    },
    /// A free-swinging prismatic joint would slide without end: gravity drives it toward
    /// a side with no stop.
    #[error(
        "joint {joint}: free-swinging prismatic joint slides {direction} along its axis under gravity and has no stop there"
    )]
    Unbounded {
        /// The joint, 1..n.
        joint: usize,
        /// `up` (toward +z) or `down` (toward −z), the sense it slides in.
        direction: &'static str,
    },
    /// A failure spec string could not be understood.
    #[error("bad failure spec '{spec}': {message} (expected calibration:B, calibration:B1,...,Bn, locked:J=V[,J=V...], locked:V1,...,Vn with - for free joints, free-swinging or free-swinging:J)")]
    BadSpec {
        /// The spec as given.
        spec: String,
        /// What is wrong with it.
        message: String,
    },
    /// An error from the kinematics crate (loading, forward kinematics).
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// An error from the moments crate (the physical moments of the links).
    #[error(transparent)]
    Moments(#[from] MomentsError),
    /// An error from the measures crate (outboard quantities).
    #[error(transparent)]
    Measures(#[from] MeasuresError),
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, FailuresError>;
