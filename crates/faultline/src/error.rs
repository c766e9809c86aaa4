//! The application layer's error: bad values given to it (a link or joint number, a name, an
//! orientation, a map's cost key), or a layer's own error passed through unchanged.

use std::path::PathBuf;

use faultline_clearance::ClearanceError;
use faultline_composite::InputError;
use faultline_failures::FailuresError;
use faultline_kinematics::KinematicsError;
use faultline_maps::MapError;
use faultline_measures::MeasuresError;
use faultline_moments::MomentsError;
use faultline_redundancy::RedundancyError;

/// Everything the application layer refuses; `Display` is one line naming the value.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A link number outside 1..n.
    #[error("link {link}: links are 1..={n}")]
    NoSuchLink {
        /// The link asked for.
        link: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A joint number outside 1..n.
    #[error("joint {joint}: joints are 1..={n}")]
    NoSuchJoint {
        /// The joint asked for.
        joint: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A name that is none of the ones a setting takes.
    #[error("{what} '{name}': expected {expected}")]
    UnknownName {
        /// The setting (`task`, `direction`, `method`).
        what: &'static str,
        /// The name as given.
        name: String,
        /// The names it takes, in words.
        expected: &'static str,
    },
    /// A value of a target pose that is NaN or infinite.
    #[error("{what}: {value} is not finite")]
    NotFinite {
        /// Which value (`position`, `rpy`, `rotation`).
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A rotation matrix that is not orthonormal with determinant +1.
    #[error("rotation is not a rotation matrix (orthonormal, determinant +1)")]
    NotARotation,
    /// A pose task's target without an orientation.
    #[error("a pose task holds the orientation too: give the target orientation")]
    PoseTaskNeedsOrientation,
    /// A target orientation without a target position.
    #[error("a target orientation without a target position: give the position too")]
    OrientationWithoutPosition,
    /// A view's scene that could not be written as JSON.
    #[error("cannot write the view's scene as JSON: {problem}")]
    Serialize {
        /// The serialiser's message.
        problem: String,
    },
    /// A map's stored cost key that is not of the form [`crate::cost::CostKey`] writes.
    #[error("cost key '{key}': {problem}")]
    BadCostKey {
        /// The key as stored.
        key: String,
        /// What is wrong with it.
        problem: &'static str,
    },
    /// A kinematics error (robot file, configuration, IK).
    #[error(transparent)]
    Kinematics(Box<KinematicsError>),
    /// A moments error (meshes, primitives, names of weightings and policies).
    #[error(transparent)]
    Moments(Box<MomentsError>),
    /// Inputs of the wrong shape handed to a layer.
    #[error(transparent)]
    Input(#[from] InputError),
    /// A failures error (failure specs, models).
    #[error(transparent)]
    Failures(Box<FailuresError>),
    /// A measures error (φ names, non-finite results).
    #[error(transparent)]
    Measures(#[from] MeasuresError),
    /// A redundancy error (tasks, resolvers, self-motion).
    #[error(transparent)]
    Redundancy(Box<RedundancyError>),
    /// A maps error (grids, shards, map files, merges).
    #[error(transparent)]
    Maps(Box<MapError>),
    /// A scene, a clearance model or a clearance query's error (issue 31).
    #[error(transparent)]
    Clearance(Box<ClearanceError>),
    /// No scene was given and the robot file places nothing around the robot.
    #[error("no scene: give a scene file (TOML); {robot} places nothing around the robot (only an MJCF worldbody's geoms off the chain do)")]
    NoScene {
        /// The robot file.
        robot: PathBuf,
    },
}

/// The layers' errors are boxed (each is over 100 bytes; a `Result` stays small).
macro_rules! boxed_from {
    ($($t:ty => $v:ident),* $(,)?) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error::$v(Box::new(e))
            }
        }
    )*};
}

boxed_from! {
    KinematicsError => Kinematics,
    MomentsError => Moments,
    FailuresError => Failures,
    RedundancyError => Redundancy,
    MapError => Maps,
    ClearanceError => Clearance,
}

/// The application layer's result type.
pub type Result<T> = std::result::Result<T, Error>;
