//! [`MjcfProblem`]: what is wrong with an MJCF file, naming the element, body, joint,
//! class or file concerned.

use std::path::PathBuf;

/// What is wrong with an MJCF (MuJoCo XML) file; every variant names the element, body,
/// joint, class or file it concerns.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MjcfProblem {
    /// The text is not well-formed XML.
    #[error("malformed XML: {message}")]
    Xml {
        /// The XML reader's message (with line and column).
        message: String,
    },
    /// The XML nests deeper than the reader accepts.
    #[error("XML nested deeper than {max} elements")]
    TooDeep {
        /// The deepest nesting accepted.
        max: usize,
    },
    /// The root element is not `<mujoco>`.
    #[error("the root element is <{root}>, not <mujoco>")]
    RootNotMujoco {
        /// The root element's name.
        root: String,
    },
    /// An `<include>` names a file that (directly or through others) includes itself.
    #[error("<include file=\"{file}\"> includes itself (through {chain})")]
    IncludeCycle {
        /// The included file as written.
        file: String,
        /// The files on the include path, outermost first.
        chain: String,
    },
    /// An `<include>` file cannot be read.
    #[error("<include file=\"{file}\">: cannot read {}: {source}", .resolved.display())]
    IncludeUnreadable {
        /// The file as written.
        file: String,
        /// Where it was looked for.
        resolved: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// More nested `<include>` files or elements than the reader accepts.
    #[error("more than {max} elements after expanding <include> files")]
    TooManyElements {
        /// The limit.
        max: usize,
    },
    /// An element lacks an attribute it needs.
    #[error("{element}: missing attribute '{attribute}'")]
    MissingAttribute {
        /// The element (kind and name or position).
        element: String,
        /// The attribute.
        attribute: &'static str,
    },
    /// An attribute's value is not what the element needs (wrong count, not a number, not finite, ...).
    #[error("{element}: attribute {attribute}=\"{value}\": {expected}")]
    BadAttribute {
        /// The element.
        element: String,
        /// The attribute.
        attribute: String,
        /// Its value as written (one line, cut).
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// Two `<default>` classes share a name (MJCF classes inherit by nesting only, so a
    /// class nested in itself is this too).
    #[error("<default class=\"{class}\"> is defined twice (classes inherit by nesting: a class cannot contain itself)")]
    ClassRepeated {
        /// The class.
        class: String,
    },
    /// An element names a class no `<default>` defines.
    #[error("{element}: class '{class}' is not defined by any <default>")]
    UnknownClass {
        /// The element.
        element: String,
        /// The class.
        class: String,
    },
    /// A geom of a type faultline does not read.
    #[error("{element}: unknown geom type '{kind}' (known: plane, sphere, capsule, ellipsoid, cylinder, box, mesh)")]
    UnknownGeomType {
        /// The geom.
        element: String,
        /// The type as written.
        kind: String,
    },
    /// A geom type MuJoCo knows but faultline does not model (hfield, sdf).
    #[error("{element}: geom type '{kind}' is not supported")]
    UnsupportedGeomType {
        /// The geom.
        element: String,
        /// The type.
        kind: String,
    },
    /// A geom size is negative or not finite.
    #[error("{element}: size {size:?} must be finite and not negative")]
    BadSize {
        /// The geom.
        element: String,
        /// The sizes as read.
        size: Vec<f64>,
    },
    /// A geom names a mesh no `<asset><mesh>` declares.
    #[error("{element}: mesh '{mesh}' is not declared in <asset>")]
    UnknownMesh {
        /// The geom.
        element: String,
        /// The mesh name.
        mesh: String,
    },
    /// A mesh file does not exist.
    #[error("<mesh name=\"{mesh}\">: file {} not found", .file.display())]
    MissingMeshFile {
        /// The mesh asset's name.
        mesh: String,
        /// The resolved file.
        file: PathBuf,
    },
    /// A body without `<inertial>` whose inertia would come from a mesh geom
    /// (MuJoCo computes a mesh's volume inertia at compile time; faultline does not).
    #[error("body '{body}': its inertia would come from mesh geom {geom} (inertiafromgeom); give the body an <inertial>")]
    MeshInertia {
        /// The body.
        body: String,
        /// The mesh geom.
        geom: String,
    },
    /// A joint type faultline does not read.
    #[error(
        "joint '{joint}' in body '{body}': unknown joint type '{kind}' (known: hinge, slide, ball, free)"
    )]
    UnknownJointType {
        /// The joint.
        joint: String,
        /// Its body.
        body: String,
        /// The type as written.
        kind: String,
    },
    /// A hinge or slide joint's axis is zero.
    #[error("joint '{joint}' in body '{body}': axis {axis:?} is zero")]
    ZeroAxis {
        /// The joint.
        joint: String,
        /// Its body.
        body: String,
        /// The axis as written.
        axis: [f64; 3],
    },
    /// A joint range has lower > upper.
    #[error("joint '{joint}': range [{lower}, {upper}] is reversed")]
    RangeReversed {
        /// The joint.
        joint: String,
        /// Lower bound (rad or m).
        lower: f64,
        /// Upper bound.
        upper: f64,
    },
    /// A free joint not at the top of the tree (only a free-floating base is read, as fixed).
    #[error("joint '{joint}' in body '{body}' is a free joint below the top of the body tree")]
    FreeJointInside {
        /// The joint.
        joint: String,
        /// Its body.
        body: String,
    },
    /// Two bodies share a name.
    #[error("two bodies are named '{body}'")]
    DuplicateBody {
        /// The name.
        body: String,
    },
    /// An MJCF element faultline does not expand (it would change the tree silently).
    #[error("<{element}> in body '{body}' is not supported (expand it into plain bodies first)")]
    UnsupportedElement {
        /// The element's name.
        element: String,
        /// The body holding it.
        body: String,
    },
    /// A `<key qpos>` has the wrong number of values.
    #[error("<key name=\"{key}\">: qpos has {got} values, the model has nq = {expected}")]
    KeyLength {
        /// The key's name.
        key: String,
        /// Values given.
        got: usize,
        /// The model's nq.
        expected: usize,
    },
    /// The file has no `<worldbody>`.
    #[error("the model has no <worldbody>")]
    NoWorldbody,
}
