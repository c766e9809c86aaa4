//! The redundancy crate's error type.

use faultline_kinematics::KinematicsError;

/// Bad input to, or a failure of, a redundancy-resolution method. Joints are numbered 1..n.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RedundancyError {
    /// The task leaves no self-motion: the chain has `dof` joints and the task `rows` rows.
    #[error("no redundancy: the chain has {dof} joints and the task constrains {rows} (need more joints than task rows{extra})")]
    NoRedundancy {
        /// Joints n.
        dof: usize,
        /// Task rows m.
        rows: usize,
        /// What else the method needs (e.g. ", exactly one degree of redundancy").
        extra: &'static str,
    },
    /// Newton projection could not bring the task error below tolerance.
    #[error("unreachable target: task error {residual:.3e} after {iterations} Newton steps (tolerance {tolerance:.1e})")]
    Unreachable {
        /// Remaining task error norm (m and rad mixed as in the task vector).
        residual: f64,
        /// Newton steps taken.
        iterations: usize,
        /// The tolerance asked for.
        tolerance: f64,
    },
    /// The criterion does not vary (no limited joint, or an exactly zero gradient).
    #[error("constant criterion '{name}': {reason}")]
    ConstantCriterion {
        /// The criterion's name.
        name: String,
        /// Why it is considered constant.
        reason: String,
    },
    /// The (task or extended) Jacobian is singular where the method needs it regular.
    #[error("singular {what}: smallest singular value {sigma_min:.3e}")]
    Singular {
        /// Which matrix.
        what: &'static str,
        /// Its smallest singular value.
        sigma_min: f64,
    },
    /// An input value is NaN or infinite.
    #[error("{what} is not finite (entry {index}: {value})")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// 1-based entry (joint number for q).
        index: usize,
        /// The value.
        value: f64,
    },
    /// The criterion returned NaN or infinity at q.
    #[error("criterion '{name}' is not finite at the current configuration ({what} = {value})")]
    NonFiniteCriterion {
        /// The criterion's name.
        name: String,
        /// Value or gradient.
        what: &'static str,
        /// The offending number.
        value: f64,
    },
    /// An input has the wrong length.
    #[error("{what} has {got} entries but needs {expected}")]
    WrongLength {
        /// Which input.
        what: &'static str,
        /// Entries needed.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A start configuration lies outside the joint limits.
    #[error("joint {joint}: start value {value} lies outside its limits [{lower}, {upper}]")]
    OutsideLimits {
        /// The joint, 1..n.
        joint: usize,
        /// Its value (rad or m).
        value: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// An option is out of its range.
    #[error("invalid option {name} = {value}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// Tracing a self-motion manifold failed (the step shrank below its minimum).
    #[error("self-motion trace failed after {steps} steps at arc length {length:.4}: {reason}")]
    TraceFailed {
        /// Steps taken.
        steps: usize,
        /// Arc length reached (joint-space metric, rad/m).
        length: f64,
        /// Why.
        reason: &'static str,
    },
    /// A failure model refused the configuration (e.g. a free-swinging prismatic joint
    /// with no stop on the side gravity drives it to).
    #[error("failure cost: {0}")]
    Failures(#[from] faultline_failures::FailuresError),
    /// A measure refused its inputs.
    #[error("failure cost: {0}")]
    Measures(#[from] faultline_measures::MeasuresError),
    /// An index or value check of the shared input layer failed (e.g. a joint index
    /// outside 0..n for a single-joint cost).
    #[error("failure cost: {0}")]
    Input(#[from] faultline_composite::InputError),
    /// An error from the kinematics layer.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, RedundancyError>;

/// Checks q has `n` finite entries (joint numbers 1-based in the error).
pub fn check_finite(what: &'static str, q: &[f64], n: usize) -> Result<()> {
    if q.len() != n {
        return Err(RedundancyError::WrongLength { what, expected: n, got: q.len() });
    }
    match q.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RedundancyError::NonFinite { what, index: i + 1, value: q[i] }),
        None => Ok(()),
    }
}
