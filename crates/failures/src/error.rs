//! The failures crate's error type.

use faultline_composite::InputError;
use faultline_kinematics::KinematicsError;
use faultline_moments::MomentsError;

/// Bad input to a failure model or a failure spec; every variant names what is wrong.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FailuresError {
    /// An input failed one of the shared checks (length, finiteness, bound, index).
    #[error(transparent)]
    Input(#[from] InputError),
    /// A joint number (1..n, as written in a spec or on a command line) does not exist.
    #[error("joint {joint} does not exist (joints are 1..={n})")]
    NoSuchJoint {
        /// The joint number asked for.
        joint: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A link's physical moments are not finite, its mass is negative, or it is massless
    /// with a first moment.
    #[error("link {link}: physical moments are not finite, the mass is negative, or a massless link has a first moment")]
    BadMoments {
        /// The link, 0 (base) ..= n.
        link: usize,
    },
    /// The gravity vector is not finite, or its length is not representable.
    #[error("gravity [{}, {}, {}] m/s² is not finite or its length overflows", .gravity[0], .gravity[1], .gravity[2])]
    BadGravity {
        /// The vector given, world axes, m/s².
        gravity: [f64; 3],
    },
    /// A neutral tolerance that is negative or not finite.
    #[error("neutral tolerance {value} must be finite and non-negative")]
    BadTolerance {
        /// The tolerance given.
        value: f64,
    },
    /// A free-swinging prismatic joint would slide without end: gravity drives it toward
    /// a side with no stop.
    #[error(
        "joint {joint}: free-swinging prismatic joint slides {} along its axis under gravity and has no stop there",
        if *.upward { "up" } else { "down" }
    )]
    Unbounded {
        /// The joint, 1..n.
        joint: usize,
        /// Whether it slides toward +z of its axis (else −z).
        upward: bool,
    },
    /// A free-swinging joint's error or gradient came out non-finite (a degenerate
    /// configuration the neutral tests did not catch).
    #[error("joint {joint}: free-swinging {} is not finite ({value})", if *.gradient { "gradient" } else { "joint error" })]
    NonFiniteResult {
        /// The joint, 1..n.
        joint: usize,
        /// Whether it is the gradient (else the value q̃).
        gradient: bool,
        /// The value.
        value: f64,
    },
    /// A failure spec string could not be understood.
    #[error("bad failure spec '{spec}': {problem} (expected calibration:B, calibration:B1,...,Bn, locked:J=V[,J=V...], locked:V1,...,Vn with - for free joints, free-swinging or free-swinging:J)")]
    BadSpec {
        /// The spec as given.
        spec: String,
        /// What is wrong with it.
        problem: SpecProblem,
    },
    /// A failure spec's per-joint list (`calibration:B1,...,Bn`, `locked:V1,...,Vn`) has
    /// a different number of entries than the robot has joints.
    #[error("failure spec '{spec}': expected {expected} values (one per joint), got {got}")]
    SpecLength {
        /// The spec as given.
        spec: String,
        /// The robot's joints.
        expected: usize,
        /// The entries in the spec's list.
        got: usize,
    },
    /// An error from the kinematics crate (loading, forward kinematics).
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// An error from the moments crate (the physical moments of the links).
    #[error(transparent)]
    Moments(#[from] MomentsError),
}

/// What is wrong with a failure spec string.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SpecProblem {
    /// The spec is empty.
    Empty,
    /// The model name is not one of `calibration`, `locked`, `free-swinging`.
    UnknownModel {
        /// The name given.
        name: String,
    },
    /// The model needs arguments after a colon.
    MissingArguments {
        /// The model.
        model: &'static str,
    },
    /// An item is not a finite decimal number.
    NotANumber {
        /// The item as written.
        text: String,
    },
    /// An item is not a joint number 1..n.
    NotAJoint {
        /// The item as written.
        text: String,
    },
    /// J=V pairs and positional values are mixed.
    Mixed {
        /// The offending item.
        item: String,
    },
    /// A joint is locked twice.
    LockedTwice {
        /// The joint, 1..n.
        joint: usize,
    },
    /// `locked:` with every entry `-`.
    LocksNothing,
}

impl std::fmt::Display for SpecProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SpecProblem::Empty => write!(f, "empty spec"),
            SpecProblem::UnknownModel { name } => write!(f, "unknown failure model '{name}'"),
            SpecProblem::MissingArguments { model: "calibration" } => {
                write!(f, "calibration needs bounds: calibration:B")
            }
            SpecProblem::MissingArguments { model } => {
                write!(f, "{model} needs values: {model}:J=V or {model}:V1,...,Vn")
            }
            SpecProblem::NotANumber { text } => write!(f, "'{text}' is not a finite number"),
            SpecProblem::NotAJoint { text } => write!(f, "'{text}' is not a joint number 1..n"),
            SpecProblem::Mixed { item } => {
                write!(f, "'{item}' is not J=V (do not mix J=V and positional values)")
            }
            SpecProblem::LockedTwice { joint } => write!(f, "joint {joint} is locked twice"),
            SpecProblem::LocksNothing => write!(f, "locks no joint (every entry is -)"),
        }
    }
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, FailuresError>;
