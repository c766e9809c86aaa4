//! The kinematics crate's error type: every variant carries the data of what is wrong
//! (file, link, joint, value), and its `Display` is one line naming them.

use std::path::PathBuf;

pub use crate::problems::{Element, FramesProblem, IkProblem, Item, LinkRole, ParameterProblem, UrdfProblem};

/// Everything that can go wrong building a chain or evaluating it; each variant names
/// the file, link or joint involved.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// A robot file could not be read.
    #[error("cannot read {}: {source}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// A D-H robot file is not valid TOML, or a value has the wrong type or is missing.
    #[cfg(feature = "dh-file")]
    #[error("{}{}: malformed robot file: {}", .path.display(), location(*.line, *.column), one_line(.source.message()))]
    Toml {
        /// The file.
        path: PathBuf,
        /// The line (1-based) of the problem, when known.
        line: Option<usize>,
        /// The column (1-based, in characters) of the problem, when known.
        column: Option<usize>,
        /// The TOML parser's error (boxed: it is large).
        source: Box<toml::de::Error>,
    },
    /// A D-H robot file has a key the format does not define.
    #[error("{}: malformed robot file: unknown key '{key}' in {table}", .path.display())]
    UnknownKey {
        /// The file.
        path: PathBuf,
        /// The table holding it (`the top level`, `link 2`, `link 2 inertial`, `tool`, ...).
        table: String,
        /// The key.
        key: String,
    },
    /// A D-H robot file states a `weighting`: that is an analysis choice, not a robot property.
    #[error("{}: the robot file sets 'weighting', which robot files no longer hold: remove it and choose the weighting (geometry or inertial) where the measures are computed", .path.display())]
    WeightingInRobotFile {
        /// The file.
        path: PathBuf,
    },
    /// A D-H robot file is well-formed TOML but describes no valid robot.
    #[error("{}: malformed robot file: {problem}", .path.display())]
    RobotFile {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        problem: RobotFileProblem,
    },
    /// A URDF file is not XML, or not URDF as urdf-rs reads it.
    #[cfg(feature = "urdf")]
    #[error("{}: malformed URDF: {}", .path.display(), one_line(&.source.to_string()))]
    UrdfXml {
        /// The file.
        path: PathBuf,
        /// The URDF reader's error.
        source: urdf_rs::UrdfError,
    },
    /// The URDF reader failed on malformed XML it could not report (it panicked; caught),
    /// e.g. an `xmlns:xmlns` attribute.
    #[cfg(feature = "urdf")]
    #[error("{}: malformed URDF: the XML reader failed on it (e.g. a namespace prefix bound to nothing)", .path.display())]
    UrdfReaderPanicked {
        /// The file.
        path: PathBuf,
    },
    /// A URDF file is XML but its link tree is malformed.
    #[error("{}: malformed URDF: {problem}", .path.display())]
    Urdf {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        problem: UrdfProblem,
    },
    /// An MJCF (MuJoCo XML) file is malformed or uses what faultline does not read.
    #[cfg(feature = "mjcf")]
    #[error("{}: MJCF: {problem}", .path.display())]
    Mjcf {
        /// The file.
        path: PathBuf,
        /// What is wrong (boxed: the variants are large).
        problem: Box<crate::mjcf::MjcfProblem>,
    },
    /// A xacro file could not be expanded.
    #[cfg(feature = "xacro")]
    #[error("{}: xacro: {problem}", .path.display())]
    Xacro {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        problem: crate::xacro::XacroProblem,
    },
    /// xacro arguments were given for a robot file that is not xacro (they would be ignored).
    #[error("{}: xacro arguments ({arguments}) were given, but only a .xacro file takes them", .path.display())]
    XacroArgumentsUnused {
        /// The file.
        path: PathBuf,
        /// The arguments as given, comma-separated.
        arguments: String,
    },
    /// The robot file's extension names no format faultline reads.
    #[error("{}: unknown robot file type '{extension}': expected .toml (D-H), .urdf, .xml (URDF or MJCF) or .xacro", .path.display())]
    UnknownFileType {
        /// The file.
        path: PathBuf,
        /// Its extension (lower case, possibly empty).
        extension: String,
    },
    /// The robot file's format is known but its loader was not built in.
    #[error("{}: {format} files cannot be read: faultline-kinematics was built without its '{feature}' feature", .path.display())]
    FormatDisabled {
        /// The file.
        path: PathBuf,
        /// The format (`D-H robot file`, `URDF`).
        format: &'static str,
        /// The cargo feature that brings its loader.
        feature: &'static str,
    },
    /// A mesh reference uses a URI scheme other than `package://` or `file://`.
    #[error("{}: mesh '{uri}': unsupported URI scheme '{scheme}://' (use package://, file:// or a path)", .path.display())]
    UnsupportedUri {
        /// The robot file.
        path: PathBuf,
        /// The mesh URI.
        uri: String,
        /// Its scheme.
        scheme: String,
    },
    /// A link named on the command line or in a file does not exist.
    #[error("{}: no link named '{link}' (links: {candidates})", .path.display())]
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
        "{}: cannot choose the {which} link: candidates are {}; choose one as the {which} link", .path.display(), one_line(.candidates)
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
    #[error("{}: link '{tip}' is not below link '{base}'", .path.display())]
    NotAChain {
        /// The file.
        path: PathBuf,
        /// The base link.
        base: String,
        /// The tip link.
        tip: String,
    },
    /// The chain from the base to the tip has no movable joint (only fixed joints, or the
    /// base is the tip): there is nothing a joint failure could move.
    #[error("{}: the chain from link '{base}' to link '{tip}' has no movable joint (choose a base and tip link of a chain with revolute, continuous or prismatic joints)", .path.display())]
    NoMovableJoints {
        /// The file.
        path: PathBuf,
        /// The base link.
        base: String,
        /// The tip link.
        tip: String,
    },
    /// A joint on the chain has a type faultline does not model.
    #[error("{}: joint '{joint}' is {kind}; only revolute, continuous, prismatic and fixed joints can lie on the chain", .path.display())]
    UnsupportedJoint {
        /// The file.
        path: PathBuf,
        /// The joint.
        joint: String,
        /// Its URDF type.
        kind: String,
    },
    /// A mimic joint lies on the chain.
    #[error("{}: joint '{joint}' on the chain mimics '{mimicked}'; mimic joints on the chain are not supported", .path.display())]
    MimicOnChain {
        /// The file.
        path: PathBuf,
        /// The mimic joint.
        joint: String,
        /// The joint it mimics.
        mimicked: String,
    },
    /// A numeric parameter of a joint or link is invalid (NaN, infinite, zero axis, lower > upper, ...).
    #[error("{}: {item} '{name}': {problem}", .path.display())]
    InvalidParameter {
        /// The file (empty when the chain was built in code).
        path: PathBuf,
        /// A joint or a link.
        item: Item,
        /// Its name (the chain's name for problems of the whole chain).
        name: String,
        /// What is wrong.
        problem: ParameterProblem,
    },
    /// A `package://` mesh could not be resolved through the search paths.
    #[error("{}: cannot resolve '{uri}': package '{package}' not found (searched: {searched})", .path.display())]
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
    /// A configuration value beyond [`crate::chain::MAX_LENGTH`] (rad or m): its sine and
    /// cosine would have lost every digit.
    #[error("joint {joint} ('{name}'): value {value:e} is beyond the limit {limit:e} (rad or m)")]
    ValueTooLarge {
        /// The joint, numbered 1..n.
        joint: usize,
        /// The joint's name.
        name: String,
        /// The value.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// A named configuration is unknown.
    #[error("no configuration named '{name}' (known: {known})")]
    UnknownConfiguration {
        /// The name asked for.
        name: String,
        /// The named configurations, comma separated.
        known: String,
    },
    /// An entry of a configuration string is not a number.
    #[error("cannot parse configuration '{text}': '{entry}': {source}")]
    BadConfiguration {
        /// The text given.
        text: String,
        /// The entry that is not a number.
        entry: String,
        /// The number parser's error.
        source: std::num::ParseFloatError,
    },
    /// Frames built by hand ([`crate::Frames::from_parts`]) that do not describe a chain.
    #[error("frames: {problem}")]
    InvalidFrames {
        /// What is wrong.
        problem: FramesProblem,
    },
    /// A link index is out of range.
    #[error("link {link} does not exist (the chain has links 0..={n})")]
    LinkOutOfRange {
        /// The link asked for.
        link: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// Inverse kinematics was given a target or settings it cannot work with.
    #[error("inverse kinematics: {problem}")]
    InvalidIkRequest {
        /// What is wrong.
        problem: IkProblem,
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

/// What is wrong with a D-H robot file that is well-formed TOML.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RobotFileProblem {
    /// The file has no `[[link]]`.
    #[error("the robot has no [[link]]")]
    NoLinks,
    /// `gravity` is not finite.
    #[error("gravity {gravity:?} is not finite")]
    GravityNotFinite {
        /// The gravity as written, m/s².
        gravity: [f64; 3],
    },
    /// A named configuration does not fit the chain.
    #[error("configuration '{name}': {source}")]
    Configuration {
        /// The configuration's name.
        name: String,
        /// Why it does not fit (length, finiteness).
        source: Box<KinematicsError>,
    },
}

/// `:LINE:COLUMN` when known, else nothing.
#[cfg(feature = "dh-file")]
fn location(line: Option<usize>, column: Option<usize>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!(":{l}:{c}"),
        (Some(l), None) => format!(":{l}"),
        _ => String::new(),
    }
}

/// The most characters of a dependency's message or of a user's text echoed in an error.
pub const MAX_ECHO: usize = 240;

/// `s` on one line (runs of whitespace made one space), cut to [`MAX_ECHO`] characters with
/// `…` when longer.
pub(crate) fn one_line(s: &str) -> String {
    let joined = s.split_whitespace().collect::<Vec<_>>().join(" ");
    if joined.chars().count() <= MAX_ECHO {
        return joined;
    }
    joined.chars().take(MAX_ECHO).chain(std::iter::once('…')).collect()
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, KinematicsError>;
