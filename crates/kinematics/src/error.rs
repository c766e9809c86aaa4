//! The kinematics crate's error type.

use std::path::PathBuf;

/// Everything that can go wrong building a chain or evaluating it; each variant names
/// the file, link or joint involved.
#[derive(Debug, thiserror::Error)]
pub enum KinematicsError {
    /// A robot file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// A D-H robot file (TOML) is malformed.
    #[error("{path}: malformed robot file: {message}")]
    RobotFile {
        /// The file.
        path: PathBuf,
        /// What is wrong, with the TOML location when known.
        message: String,
    },
    /// A URDF file is malformed or unsupported.
    #[error("{path}: malformed URDF: {message}")]
    Urdf {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A link named on the command line or in a file does not exist.
    #[error("{path}: no link named '{link}' (links: {candidates})")]
    UnknownLink {
        /// The file.
        path: PathBuf,
        /// The name asked for.
        link: String,
        /// The names that do exist, comma separated.
        candidates: String,
    },
    /// The default base or tip link is ambiguous; the candidates are listed.
    #[error(
        "{path}: cannot choose the {which} link: candidates are {candidates}; name one with --{which} LINK"
    )]
    Ambiguous {
        /// The file.
        path: PathBuf,
        /// `base` or `tip`.
        which: &'static str,
        /// The candidate link names, comma separated.
        candidates: String,
    },
    /// The tip link is not below the base link.
    #[error("{path}: link '{tip}' is not below link '{base}'")]
    NotAChain {
        /// The file.
        path: PathBuf,
        /// The base link.
        base: String,
        /// The tip link.
        tip: String,
    },
    /// A joint on the chain has a type faultline does not model.
    #[error("{path}: joint '{joint}' is {kind}; only revolute, continuous, prismatic and fixed joints can lie on the chain")]
    UnsupportedJoint {
        /// The file.
        path: PathBuf,
        /// The joint.
        joint: String,
        /// Its URDF type.
        kind: String,
    },
    /// A mimic joint lies on the chain.
    #[error("{path}: joint '{joint}' on the chain mimics '{mimicked}'; mimic joints on the chain are not supported")]
    MimicOnChain {
        /// The file.
        path: PathBuf,
        /// The mimic joint.
        joint: String,
        /// The joint it mimics.
        mimicked: String,
    },
    /// A numeric parameter of a joint or link is invalid (NaN, infinite, zero axis, lower > upper, ...).
    #[error("{path}: {item} '{name}': {message}")]
    InvalidParameter {
        /// The file (empty when the chain was built in code).
        path: PathBuf,
        /// `joint` or `link`.
        item: &'static str,
        /// Its name.
        name: String,
        /// What is wrong.
        message: String,
    },
    /// A `package://` mesh could not be resolved through the search paths.
    #[error("{path}: cannot resolve '{uri}': package '{package}' not found (searched: {searched})")]
    PackageNotFound {
        /// The URDF.
        path: PathBuf,
        /// The mesh URI.
        uri: String,
        /// The package name.
        package: String,
        /// The folders searched, comma separated.
        searched: String,
    },
    /// A configuration vector has the wrong number of entries.
    #[error("configuration has {got} values but the chain has {expected} joints")]
    WrongLength {
        /// The chain's degrees of freedom.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A configuration value is NaN or infinite.
    #[error("joint {joint} ('{name}'): value {value} is not finite")]
    NonFinite {
        /// The joint, numbered 1..n.
        joint: usize,
        /// The joint's name.
        name: String,
        /// The value.
        value: f64,
    },
    /// A named configuration is unknown.
    #[error("no configuration named '{name}' (known: {known})")]
    UnknownConfiguration {
        /// The name asked for.
        name: String,
        /// The named configurations, comma separated.
        known: String,
    },
    /// A configuration string could not be parsed.
    #[error("cannot parse configuration '{text}': {message}")]
    BadConfiguration {
        /// The text given.
        text: String,
        /// What is wrong.
        message: String,
    },
    /// A link index is out of range.
    #[error("link {link} does not exist (the chain has links 0..={n})")]
    LinkOutOfRange {
        /// The link asked for.
        link: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// Inverse kinematics was given a target or settings it cannot work with (not finite,
    /// a non-positive step, negative tolerances or damping).
    #[error("inverse kinematics: {message}")]
    InvalidIkRequest {
        /// What is wrong.
        message: String,
    },
    /// Inverse kinematics did not reach the pose within tolerance.
    #[error("inverse kinematics did not reach the pose after {iterations} iterations: position residual {position_residual:.3e} m, orientation residual {orientation_residual:.3e} rad")]
    Unreachable {
        /// Iterations run.
        iterations: usize,
        /// Final position error, m.
        position_residual: f64,
        /// Final orientation error (rotation angle), rad.
        orientation_residual: f64,
        /// The best configuration found.
        best_q: Vec<f64>,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, KinematicsError>;
