//! The kinematics crate's error type: every variant carries the data of what is wrong
//! (file, link, joint, value), and its `Display` is one line naming them.

use std::fmt;
use std::path::PathBuf;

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
    /// The robot file's extension names no format faultline reads.
    #[error("{}: unknown robot file type '{extension}': expected .toml (D-H) or .urdf", .path.display())]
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
        "{}: cannot choose the {which} link: candidates are {}; name one with --{which} LINK", .path.display(), one_line(.candidates)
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

/// What a parameter error is about: a joint or a link.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    /// A joint.
    Joint,
    /// A link (or the chain as a whole, named by the chain's name).
    Link,
}

impl fmt::Display for Item {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Item::Joint => "joint",
            Item::Link => "link",
        })
    }
}

/// What is wrong with a joint's or link's numbers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ParameterProblem {
    /// `bodies.len() != joints.len() + 1`.
    #[error("{bodies} bodies for {joints} joints (need n + 1)")]
    BodyCount {
        /// Bodies given.
        bodies: usize,
        /// Joints given.
        joints: usize,
    },
    /// A joint's `before`/`after` placement is not finite.
    #[error("placement is not finite")]
    PlacementNotFinite,
    /// A joint axis is not a finite unit vector.
    #[error("axis is not a finite unit vector")]
    AxisNotUnit,
    /// A URDF `<axis>` is zero or not finite.
    #[error("<axis> {axis:?} is zero or not finite")]
    AxisZero {
        /// The axis as written.
        axis: [f64; 3],
    },
    /// Limits are not finite or lower > upper.
    #[error("limits [{lower}, {upper}] are not finite and ordered")]
    LimitsInvalid {
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A URDF `<limit>` has a NaN.
    #[error("<limit> [{lower}, {upper}] is not a number")]
    LimitNotANumber {
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A URDF `<limit>` has lower above upper.
    #[error("<limit> lower {lower} is above upper {upper}")]
    LimitReversed {
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A URDF `<limit>` is bounded on one side only.
    #[error("<limit> [{lower}, {upper}] is bounded on one side only; give both or neither")]
    LimitOneSided {
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// A D-H link gives one of `lower`/`upper` without the other.
    #[error("give both lower and upper, or neither")]
    HalfLimits,
    /// The tool or base pose is not finite.
    #[error("tool or base pose is not finite")]
    ToolOrBaseNotFinite,
    /// An inertial is not finite or has a negative mass.
    #[error("inertial is not finite or has negative mass")]
    InertialInvalid,
    /// A D-H parameter (`a`, `d`, `alpha`, `theta`) is not finite.
    #[error("{parameter} = {value} is not finite")]
    DhNotFinite {
        /// The parameter's name.
        parameter: &'static str,
        /// Its value.
        value: f64,
    },
    /// A D-H link's inertia tensor is not symmetric.
    #[error("inertia is not symmetric")]
    InertiaNotSymmetric,
    /// A URDF `<origin>` (of the element named) is not finite.
    #[error("{}<origin> xyz {xyz:?} rpy {rpy:?} is not finite", .element.prefix())]
    OriginNotFinite {
        /// The element holding the origin (the joint itself, or an element of a link).
        element: Element,
        /// xyz as written, m.
        xyz: [f64; 3],
        /// rpy as written, rad.
        rpy: [f64; 3],
    },
    /// A URDF `<mimic>` multiplier or offset is not finite.
    #[error("<mimic> {attribute} is not finite")]
    MimicNotFinite {
        /// `multiplier` or `offset`.
        attribute: &'static str,
    },
    /// A URDF `<inertial>` mass or inertia is not finite.
    #[error("<inertial> mass or inertia is not finite")]
    InertialNotFinite,
    /// A URDF `<inertial>` mass is negative.
    #[error("<inertial> mass {mass} is negative")]
    NegativeMass {
        /// The mass, kg.
        mass: f64,
    },
    /// A URDF geometry's sizes are negative or not finite.
    #[error("{}{geometry} {values:?} must be finite and not negative", .element.prefix())]
    GeometryInvalid {
        /// [`Element::Collision`] or [`Element::Visual`].
        element: Element,
        /// The shape and its attributes (`<box> size`, `<cylinder> radius/length`, ...).
        geometry: &'static str,
        /// The values as written, m.
        values: Vec<f64>,
    },
    /// A URDF `<mesh>` scale is not finite.
    #[error("{}<mesh> scale {scale:?} is not finite", .element.prefix())]
    MeshScaleNotFinite {
        /// [`Element::Collision`] or [`Element::Visual`].
        element: Element,
        /// The scale as written.
        scale: [f64; 3],
    },
    /// An interest object (`[[link.objects]]`) of the link has a NaN or infinite number.
    #[error("object {object}: {field} is not finite")]
    ObjectNotFinite {
        /// The object, numbered 1.. in the order of the file.
        object: usize,
        /// The field holding the bad number.
        field: &'static str,
    },
    /// More joints than a chain accepts.
    #[error("{joints} joints is more than the limit of {limit}")]
    TooManyJoints {
        /// Joints given.
        joints: usize,
        /// The limit, [`crate::chain::MAX_JOINTS`].
        limit: usize,
    },
    /// Two joints, or two links, of the chain have the same name.
    #[error("the name is used twice")]
    DuplicateName,
    /// A length (m) or mass (kg) beyond what the chain accepts.
    #[error("{value:e} is beyond the limit {limit:e} (lengths in m, masses in kg)")]
    TooLarge {
        /// The value as given.
        value: f64,
        /// The limit ([`crate::chain::MAX_LENGTH`] or [`crate::chain::MAX_MASS`]).
        limit: f64,
    },
    /// An inertia tensor about the centre of mass that no rigid body has.
    #[error("inertia has principal moments {principal:?} kg·m²: they must be symmetric, non-negative and each at most the sum of the other two")]
    InertiaNotPhysical {
        /// Its principal moments (of the symmetric part), kg·m².
        principal: [f64; 3],
    },
    /// A shape's density is negative or not finite.
    #[error("density {density} must be finite and not negative")]
    DensityInvalid {
        /// The density as given.
        density: f64,
    },
    /// A placement composed while merging links overflowed.
    #[error("a merged placement is not finite")]
    MergedPlacementNotFinite,
}

/// The URDF element a parameter problem lies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Element {
    /// The joint itself (its `<origin>`).
    Joint,
    /// A link's `<inertial>`.
    Inertial,
    /// A link's `<collision>`.
    Collision,
    /// A link's `<visual>`.
    Visual,
}

impl Element {
    /// The element's tag followed by a space (`""` for the joint itself), to prefix a message.
    pub fn prefix(self) -> &'static str {
        match self {
            Element::Joint => "",
            Element::Inertial => "<inertial> ",
            Element::Collision => "<collision> ",
            Element::Visual => "<visual> ",
        }
    }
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

/// Which end of a URDF joint a link is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinkRole {
    /// `<parent link>`.
    Parent,
    /// `<child link>`.
    Child,
}

impl fmt::Display for LinkRole {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LinkRole::Parent => "parent",
            LinkRole::Child => "child",
        })
    }
}

/// What is wrong with a URDF's link tree.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum UrdfProblem {
    /// The XML nests deeper than the reader accepts.
    #[error("XML nested deeper than {max} elements")]
    TooDeep {
        /// The deepest nesting accepted.
        max: usize,
    },
    /// The file is empty (or whitespace only).
    #[error("the file is empty")]
    Empty,
    /// The file does not start with an XML element (TOML, binary data, …).
    #[error("not XML: the first non-blank character is '{first}', not '<'")]
    NotXml {
        /// The first non-blank character.
        first: char,
    },
    /// The root element is not `<robot>`.
    #[error("the root element is <{root}>, not <robot>")]
    RootNotRobot {
        /// The root element's name.
        root: String,
    },
    /// The XML ends with elements still open (a truncated file).
    #[error("the XML ends with {open} element(s) not closed (truncated file?)")]
    Truncated {
        /// Elements left open.
        open: usize,
    },
    /// The robot has no `<link>`.
    #[error("the robot has no <link>")]
    NoLinks,
    /// A `<geometry>` with no shape in it.
    #[error("link '{link}': <{element}> has an empty <geometry> (it needs one of box, cylinder, capsule, sphere, mesh)")]
    EmptyGeometry {
        /// The link holding it.
        link: String,
        /// `collision` or `visual`.
        element: &'static str,
    },
    /// A `<geometry>` whose shape element URDF does not have.
    #[error(
        "link '{link}': <{element}> geometry <{shape}> is not one of box, cylinder, capsule, sphere, mesh"
    )]
    UnknownShape {
        /// The link holding it.
        link: String,
        /// `collision` or `visual`.
        element: &'static str,
        /// The element found.
        shape: String,
    },
    /// A shape without an attribute it needs (`<box>` without `size`, …).
    #[error("link '{link}': <{element}> geometry <{shape}> has no {attribute}=\"…\"")]
    ShapeAttributeMissing {
        /// The link holding it.
        link: String,
        /// `collision` or `visual`.
        element: &'static str,
        /// The shape element.
        shape: String,
        /// The attribute it needs.
        attribute: &'static str,
    },
    /// Two links share a name.
    #[error("two links are named '{link}'")]
    DuplicateLink {
        /// The name.
        link: String,
    },
    /// Two joints share a name.
    #[error("two joints are named '{joint}'")]
    DuplicateJoint {
        /// The name.
        joint: String,
    },
    /// A `<mimic>` names its own joint.
    #[error("joint '{joint}' mimics itself")]
    MimicSelf {
        /// The joint.
        joint: String,
    },
    /// A `<mimic>` names a joint that does not exist.
    #[error("joint '{joint}' mimics joint '{mimicked}', which does not exist")]
    MimicMissing {
        /// The joint.
        joint: String,
        /// The joint named.
        mimicked: String,
    },
    /// Following `<mimic>` from a joint comes back to a joint already passed.
    #[error("the <mimic> chain from joint '{joint}' is a cycle")]
    MimicCycle {
        /// The joint whose mimic chain loops.
        joint: String,
    },
    /// A joint names a link that does not exist.
    #[error("joint '{joint}' names {role} link '{link}', which does not exist")]
    MissingLink {
        /// The joint.
        joint: String,
        /// Parent or child.
        role: LinkRole,
        /// The link named.
        link: String,
    },
    /// A joint connects a link to itself.
    #[error("joint '{joint}' connects link '{link}' to itself (a cycle)")]
    SelfLoop {
        /// The joint.
        joint: String,
        /// The link.
        link: String,
    },
    /// A link is the child of two joints.
    #[error("link '{link}' has two parents: joints '{first}' and '{second}'")]
    TwoParents {
        /// The link.
        link: String,
        /// The first joint naming it as child.
        first: String,
        /// The second.
        second: String,
    },
    /// Every link has a parent.
    #[error("the links form a cycle: no link is without a parent")]
    NoRoot,
    /// Some links are not reachable from any root.
    #[error("the links {} form a cycle", .links.join(", "))]
    Cycle {
        /// The links on cycles.
        links: Vec<String>,
    },
}

/// What is wrong with an inverse kinematics request.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IkProblem {
    /// The target pose is not finite.
    #[error("target pose (translation {translation:?}, rotation {rotation:?}) is not finite")]
    TargetNotFinite {
        /// Translation, m.
        translation: [f64; 3],
        /// Rotation quaternion coordinates (i, j, k, w).
        rotation: [f64; 4],
    },
    /// A tolerance is NaN or negative.
    #[error("{option} = {value} must be a non-negative number")]
    Tolerance {
        /// `position_tolerance` or `orientation_tolerance`.
        option: &'static str,
        /// The value given.
        value: f64,
    },
    /// The damping is not finite or negative.
    #[error("damping = {value} must be finite and non-negative")]
    Damping {
        /// The value given.
        value: f64,
    },
    /// The largest step is not finite or not positive.
    #[error("max_step = {value} must be finite and positive")]
    MaxStep {
        /// The value given.
        value: f64,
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

/// What is wrong with frames built by hand ([`crate::Frames::from_parts`]).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FramesProblem {
    /// Link k's pose has a non-finite entry.
    #[error("link {link}'s pose is not finite")]
    LinkPose {
        /// The link, 0..=n (0 the base).
        link: usize,
    },
    /// The tool pose has a non-finite entry.
    #[error("the tool pose is not finite")]
    ToolPose,
    /// Joint i's axis point, direction or value is not finite.
    #[error("joint {joint}'s axis or value is not finite")]
    NotFinite {
        /// The joint, numbered 1..n.
        joint: usize,
    },
    /// Joint i's axis direction is not a unit vector.
    #[error("joint {joint}'s axis direction has length {norm}, not 1")]
    NotUnit {
        /// The joint, numbered 1..n.
        joint: usize,
        /// Its length.
        norm: f64,
    },
}
