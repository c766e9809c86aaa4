//! What exactly is wrong, per kind of input: the problem enums that [`KinematicsError`](crate::KinematicsError)'s
//! variants carry (a joint's or link's numbers, a URDF's link tree, an inverse kinematics
//! request, frames built by hand); a D-H robot file's problems, which can nest a
//! `KinematicsError`, stay beside it.

use std::fmt;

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
