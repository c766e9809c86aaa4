//! The crate's one error enum: a bad scene (file, obstacle and what is wrong with it), a mesh
//! that does not load (link or obstacle), a query handed inputs out of step with the model.

use std::path::PathBuf;

use faultline_moments::MomentsError;

/// What is wrong with one obstacle of a scene.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ObstacleProblem {
    /// `shape` is none of box, cylinder, capsule, sphere, mesh, half-space.
    #[error("unknown shape '{shape}' (expected box, cylinder, capsule, sphere, mesh or half-space)")]
    UnknownShape {
        /// The shape as written.
        shape: String,
    },
    /// A field the shape needs is absent.
    #[error("missing '{field}'")]
    Missing {
        /// The field's name.
        field: &'static str,
    },
    /// A key the schema does not know.
    #[error("unknown key '{key}'")]
    UnknownKey {
        /// The key as written.
        key: String,
    },
    /// A field with the wrong number of entries.
    #[error("'{field}' has {got} entries, expected {expected}")]
    WrongLength {
        /// The field's name.
        field: &'static str,
        /// Entries the shape needs.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A size (extent, radius, length, scale) that is negative or zero.
    #[error("'{field}' = {value}: must be positive")]
    NotPositive {
        /// The field's name.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A number that is NaN or infinite.
    #[error("'{field}' is not finite")]
    NotFinite {
        /// The field's name.
        field: &'static str,
    },
    /// A field that should be a number (or numbers) is of another type.
    #[error("'{field}' must be a number or an array of numbers")]
    NotANumber {
        /// The field's name.
        field: &'static str,
    },
    /// A half-space normal of zero length.
    #[error("'normal' is the zero vector")]
    ZeroNormal,
    /// Two obstacles share the name.
    #[error("the name is used by another obstacle")]
    DuplicateName,
    /// An obstacle without a name.
    #[error("missing 'name'")]
    NoName,
    /// A mesh with no triangles or whose convex hull fails.
    #[error("the mesh has no usable triangles")]
    EmptyMesh,
}

/// Everything that can go wrong building a scene or a model, or querying one.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ClearanceError {
    /// The scene file could not be read.
    #[error("scene file {}: {source}", path.display())]
    Io {
        /// The scene file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The scene file is not TOML of the scene schema (outside any one obstacle).
    #[error("scene file {}: {message}", path.display())]
    Syntax {
        /// The scene file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// One obstacle is wrong; `file` is the scene file when there is one.
    #[error("{}obstacle '{obstacle}': {problem}", file.as_ref().map(|p| format!("scene file {}: ", p.display())).unwrap_or_default())]
    Obstacle {
        /// The scene file, if the scene came from one.
        file: Option<PathBuf>,
        /// The obstacle's name (or `#k`, its position from 1, when it has none).
        obstacle: String,
        /// What is wrong.
        problem: ObstacleProblem,
    },
    /// An obstacle's mesh file does not load.
    #[error("obstacle '{obstacle}': {source}")]
    ObstacleMesh {
        /// The obstacle's name.
        obstacle: String,
        /// The mesh loader's error (it names the file).
        source: Box<MomentsError>,
    },
    /// A scene with no obstacles.
    #[error("{}the scene has no obstacles", file.as_ref().map(|p| format!("scene file {}: ", p.display())).unwrap_or_default())]
    EmptyScene {
        /// The scene file, if the scene came from one.
        file: Option<PathBuf>,
    },
    /// A link's collision mesh does not load.
    #[error("link '{link}': {source}")]
    LinkMesh {
        /// The link's name.
        link: String,
        /// The mesh loader's error (it names the file).
        source: Box<MomentsError>,
    },
    /// A link mesh with no triangles, or whose convex hull fails.
    #[error("link '{link}': the collision mesh has no usable triangles")]
    EmptyLinkMesh {
        /// The link's name.
        link: String,
    },
    /// parry has no distance query for this pair of shapes.
    #[error("link '{link}' against obstacle '{obstacle}': no distance query for this pair of shapes")]
    Unsupported {
        /// The link's name.
        link: String,
        /// The obstacle's name.
        obstacle: String,
    },
    /// A joint index past the chain (a slice position, 0..n).
    #[error("joint index {index}: the chain has {n} joints")]
    JointIndexOutOfRange {
        /// The index given.
        index: usize,
        /// Joints of the chain.
        n: usize,
    },
    /// Frames or joint errors of another length than the model's chain.
    #[error("{what} has {got} entries, the chain has {expected} joints")]
    WrongLength {
        /// What was handed in.
        what: &'static str,
        /// The model's joint count.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A joint error q̃_i that is NaN or infinite.
    #[error("joint {joint}: the joint error {value} is not finite")]
    NotFinite {
        /// The joint, 1..n.
        joint: usize,
        /// The value.
        value: f64,
    },
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, ClearanceError>;
