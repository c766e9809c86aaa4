//! The measures crate's error type.

use faultline_composite::InputError;

/// Bad input to a measure: wrong lengths, non-finite values, out-of-range joints or links
/// (through the shared [`InputError`] checks), or an unknown φ name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeasuresError {
    /// An input failed one of the shared checks (length, finiteness, index).
    #[error(transparent)]
    Input(#[from] InputError),
    /// A measure or gradient came out NaN or infinite although the joint errors and link
    /// moments are finite: the frames hold a non-finite pose (a hand-edited `Frames`).
    #[error("the measure of joint {joint} is not finite (the frames hold a non-finite pose?)")]
    NonFiniteResult {
        /// The joint, 1..n.
        joint: usize,
    },
    /// A φ name that is not one of the paper's.
    #[error("unknown phi '{name}': use euclidean or path-length")]
    UnknownPhi {
        /// The name given.
        name: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, MeasuresError>;
