//! The measures crate's error type.

/// Bad input to a measure: wrong lengths, non-finite values, out-of-range links.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeasuresError {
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
    /// A joint error or its gradient is NaN or infinite.
    #[error("joint {joint}: {what} is not finite ({value})")]
    NonFinite {
        /// The joint, 1..n.
        joint: usize,
        /// Which quantity.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A bound that must be non-negative is negative.
    #[error("joint {joint}: bound {value} is negative (a calibration bound is a magnitude)")]
    NegativeBound {
        /// The joint, 1..n.
        joint: usize,
        /// The bound.
        value: f64,
    },
    /// A link index is out of range.
    #[error("link {link} does not exist (links are 1..={n})")]
    LinkOutOfRange {
        /// The link asked for.
        link: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A link's moments are not finite.
    #[error("link {link}: moments are not finite")]
    NonFiniteMoments {
        /// The link, 1..n.
        link: usize,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, MeasuresError>;
