//! The crate's one error type, [`MomentsError`]; every variant names what it is about.

use std::path::PathBuf;

/// Everything that can go wrong while reducing an object to its moments.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MomentsError {
    /// A primitive or source parameter is not finite or out of range.
    #[error("invalid {shape}: {message}")]
    InvalidShape {
        /// The kind of source (`box`, `cylinder`, `points`, ...).
        shape: &'static str,
        /// What is wrong with it.
        message: String,
    },
    /// A value that must be finite is not (a weighting, a factor ρ″, a vertex).
    #[error("{what} is not finite ({value})")]
    NonFinite {
        /// What was evaluated.
        what: String,
        /// The offending value.
        value: f64,
    },
    /// A triangle refers to a vertex that does not exist.
    #[error("{path}: triangle {triangle} refers to vertex {index}, but there are only {len} vertices")]
    IndexOutOfRange {
        /// The mesh (file path, or `<memory>`).
        path: PathBuf,
        /// Index of the triangle.
        triangle: usize,
        /// The bad vertex index.
        index: usize,
        /// Number of vertices.
        len: usize,
    },
    /// The mesh file could not be read.
    #[error("{path}: cannot read mesh file: {source}")]
    Io {
        /// The mesh file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The mesh file could not be parsed (garbage, truncated, unknown format).
    #[error("{path}: cannot parse mesh file: {message}")]
    Parse {
        /// The mesh file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// The mesh's per-axis scale has a zero or non-finite entry.
    #[error("{path}: mesh scale {scale:?} must have finite, non-zero entries")]
    InvalidScale {
        /// The mesh file.
        path: PathBuf,
        /// The scale, per axis.
        scale: [f64; 3],
    },
    /// The mesh encloses no volume at all: empty, all vertices coplanar, or not finite.
    #[error("{path}: mesh has no volume: {reason}")]
    NoVolume {
        /// The mesh file.
        path: PathBuf,
        /// Why (empty, coplanar, NaN vertex, ...).
        reason: String,
    },
    /// The mesh is not closed (some edges bound only one triangle), under [`MeshPolicy::Error`](crate::MeshPolicy::Error).
    #[error("{path}: mesh is open ({boundary_edges} boundary edges)")]
    OpenMesh {
        /// The mesh file.
        path: PathBuf,
        /// Number of edges used by one triangle only.
        boundary_edges: usize,
    },
    /// The mesh is closed but its triangles are not consistently oriented, under [`MeshPolicy::Error`](crate::MeshPolicy::Error).
    #[error("{path}: mesh is not consistently oriented ({misoriented_edges} edges traversed twice in the same direction)")]
    NotOriented {
        /// The mesh file.
        path: PathBuf,
        /// Number of edges whose two triangles traverse them in the same direction.
        misoriented_edges: usize,
    },
    /// Some edges bound more than two triangles, under [`MeshPolicy::Error`](crate::MeshPolicy::Error).
    #[error("{path}: mesh is not manifold ({edges} edges shared by more than two triangles)")]
    NonManifold {
        /// The mesh file.
        path: PathBuf,
        /// Number of such edges.
        edges: usize,
    },
    /// The convex hull of a mesh could not be built.
    #[error("{path}: convex hull failed: {message}")]
    Hull {
        /// The mesh file.
        path: PathBuf,
        /// The hull builder's message.
        message: String,
    },
    /// A list of factors or densities does not match the number of terms.
    #[error("expected {expected} {what}, got {got}")]
    WrongLength {
        /// What was counted.
        what: &'static str,
        /// How many were expected.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// An error while reducing one link's objects; names the link.
    #[error("link {link} ({index}): {source}")]
    Link {
        /// The link's index k (0 = base).
        index: usize,
        /// The link's name.
        link: String,
        /// What went wrong.
        #[source]
        source: Box<MomentsError>,
    },
}

/// `Result` with [`MomentsError`].
pub type Result<T, E = MomentsError> = std::result::Result<T, E>;
