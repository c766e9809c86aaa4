//! The crate's one error type, [`MomentsError`]; every variant carries the data of what
//! is wrong (file, shape, value) and displays as one line naming it.

use std::fmt;
use std::path::PathBuf;

#[cfg(feature = "mesh-files")]
pub use crate::collada::ColladaProblem;

/// Everything that can go wrong while reducing an object to its moments.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MomentsError {
    /// A primitive or source parameter is not finite or out of range.
    #[error("invalid {shape}: {problem}")]
    InvalidShape {
        /// The kind of source (`box`, `cylinder`, `points`, `shape`, ...).
        shape: &'static str,
        /// What is wrong with it.
        problem: ShapeProblem,
    },
    /// A value that must be finite is not (a weighting, a factor ρ″, a density value).
    #[error("{what}{} is not finite ({value})", at_point(.at))]
    NonFinite {
        /// What was evaluated (`shape density`, `point weight`, `weighting factor ρ″`, `density`).
        what: &'static str,
        /// Where it was evaluated (object frame, m), for a density.
        at: Option<[f64; 3]>,
        /// The offending value.
        value: f64,
    },
    /// A triangle refers to a vertex that does not exist.
    #[error("{}: triangle {triangle} refers to vertex {index}, but there are only {len} vertices", .path.display())]
    IndexOutOfRange {
        /// The mesh (file path, or what an in-memory mesh is, e.g. `` `triangles` object ``).
        path: PathBuf,
        /// Index of the triangle.
        triangle: usize,
        /// The bad vertex index.
        index: usize,
        /// Number of vertices.
        len: usize,
    },
    /// The mesh file could not be read.
    #[error("{}: cannot read mesh file: {source}", .path.display())]
    Io {
        /// The mesh file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The mesh parser rejected the file (garbage, truncated, unknown format).
    #[error("{}: cannot parse mesh file: {source}", .path.display())]
    MeshParse {
        /// The mesh file.
        path: PathBuf,
        /// The parser's error.
        #[source]
        source: std::io::Error,
    },
    /// The mesh parser panicked on the file (caught).
    #[error("{}: cannot parse mesh file: malformed content (the mesh parser failed on it, e.g. an index past the vertex count or a reference to a missing source)", .path.display())]
    ParserPanicked {
        /// The mesh file.
        path: PathBuf,
    },
    /// A mesh file with more triangles than [`crate::load::MAX_TRIANGLES`].
    #[error("{}: {triangles} triangles is more than the limit of {limit}", .path.display())]
    TooManyTriangles {
        /// The mesh file.
        path: PathBuf,
        /// Triangles in the file.
        triangles: usize,
        /// The limit.
        limit: usize,
    },
    /// A mesh file whose extension is none of STL, OBJ, DAE, and whose content is not COLLADA.
    #[error("{}: unsupported mesh format '{extension}' (faultline reads .stl, .obj and .dae)", .path.display())]
    UnsupportedFormat {
        /// The mesh file.
        path: PathBuf,
        /// Its extension as written (empty when it has none).
        extension: String,
    },
    /// A mesh path that names a directory (e.g. an empty `filename` in a URDF).
    #[error("{}: the mesh path names a directory, not a file (is the filename empty?)", .path.display())]
    IsDirectory {
        /// The path.
        path: PathBuf,
    },
    /// A binary STL whose length disagrees with the triangle count in its header (a
    /// truncated or padded file), and that is not ASCII STL either.
    #[error("{}: binary STL is {got} bytes but its header counts {triangles} triangles ({expected} bytes): the file is truncated or corrupt", .path.display())]
    StlLength {
        /// The mesh file.
        path: PathBuf,
        /// Triangles the header counts (0 when the file is shorter than the 84-byte header).
        triangles: u64,
        /// Bytes that count needs (84 + 50 per triangle).
        expected: u64,
        /// Bytes in the file.
        got: u64,
    },
    /// A COLLADA file is not UTF-8 or UTF-16 text.
    #[error("{}: cannot parse mesh file: the file is not UTF-8 or UTF-16 text", .path.display())]
    NotText {
        /// The mesh file.
        path: PathBuf,
    },
    /// A COLLADA file's XML or scene graph is malformed or unsupported.
    #[cfg(feature = "mesh-files")]
    #[error("{}: cannot parse mesh file: {problem}", .path.display())]
    Collada {
        /// The mesh file.
        path: PathBuf,
        /// What is wrong.
        problem: ColladaProblem,
    },
    /// A mesh file was to be read but the crate was built without its `mesh-files` feature.
    #[error("{}: mesh files cannot be read: faultline-moments was built without its 'mesh-files' feature", .path.display())]
    MeshFilesDisabled {
        /// The mesh file.
        path: PathBuf,
    },
    /// The mesh's per-axis scale has a zero or non-finite entry.
    #[error("{}: mesh scale {scale:?} must have finite, non-zero entries", .path.display())]
    InvalidScale {
        /// The mesh file.
        path: PathBuf,
        /// The scale, per axis.
        scale: [f64; 3],
    },
    /// The mesh encloses no volume at all: empty, all vertices coplanar, or not finite.
    #[error("{}: mesh has no volume: {reason}", .path.display())]
    NoVolume {
        /// The mesh file.
        path: PathBuf,
        /// Why.
        reason: NoVolumeReason,
    },
    /// The mesh is not closed (some edges bound only one triangle), under [`MeshPolicy::Error`](crate::MeshPolicy::Error).
    #[error("{}: mesh is open ({boundary_edges} boundary edges)", .path.display())]
    OpenMesh {
        /// The mesh file.
        path: PathBuf,
        /// Number of edges used by one triangle only.
        boundary_edges: usize,
    },
    /// The mesh is closed but its triangles are not consistently oriented, under [`MeshPolicy::Error`](crate::MeshPolicy::Error).
    #[error("{}: mesh is not consistently oriented ({misoriented_edges} edges traversed twice in the same direction)", .path.display())]
    NotOriented {
        /// The mesh file.
        path: PathBuf,
        /// Number of edges whose two triangles traverse them in the same direction.
        misoriented_edges: usize,
    },
    /// Some edges bound more than two triangles, under [`MeshPolicy::Error`](crate::MeshPolicy::Error).
    #[error("{}: mesh is not manifold ({edges} edges shared by more than two triangles)", .path.display())]
    NonManifold {
        /// The mesh file.
        path: PathBuf,
        /// Number of such edges.
        edges: usize,
    },
    /// The convex hull of a mesh could not be built.
    #[error("{}: convex hull failed: {problem}", .path.display())]
    Hull {
        /// The mesh file.
        path: PathBuf,
        /// Why.
        problem: HullProblem,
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
    /// A weighting name is neither `geometry` nor `inertial`.
    #[error("unknown weighting '{text}' (expected geometry or inertial)")]
    UnknownWeighting {
        /// The text given.
        text: String,
    },
    /// A mesh policy name is not `error`, `hull` or `surface`.
    #[error("unknown mesh policy '{text}' (expected error, hull or surface)")]
    UnknownMeshPolicy {
        /// The text given.
        text: String,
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

/// What is wrong with a source's parameters.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ShapeProblem {
    /// A size must be finite and positive.
    #[error("{parameter} must be finite and positive, got {value}")]
    NotPositive {
        /// The parameter (`radius`, `length`, `size.x`, ...).
        parameter: &'static str,
        /// Its value, m.
        value: f64,
    },
    /// A size must be finite and not negative.
    #[error("{parameter} must be finite and non-negative, got {value}")]
    Negative {
        /// The parameter.
        parameter: &'static str,
        /// Its value, m.
        value: f64,
    },
    /// A point is not finite.
    #[error("point {point:?} is not finite")]
    PointNotFinite {
        /// The point, m.
        point: [f64; 3],
    },
    /// The pose is not finite.
    #[error("pose is not finite")]
    PoseNotFinite,
}

/// Why a mesh has no volume.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NoVolumeReason {
    /// The file is empty (or blank).
    #[error("the file is empty")]
    EmptyFile,
    /// The file holds no triangles.
    #[error("the file holds no triangles")]
    FileHoldsNoTriangles,
    /// The mesh has no triangles.
    #[error("no triangles")]
    NoTriangles,
    /// No triangle is left after welding.
    #[error("no (non-degenerate) triangles")]
    NoNonDegenerateTriangles,
    /// All vertices lie in one plane.
    #[error("all vertices lie in one plane")]
    Flat,
    /// A vertex is not finite.
    #[error("vertex {vertex:?} is not finite")]
    NonFiniteVertex {
        /// The vertex, m.
        vertex: [f64; 3],
    },
    /// The enclosed volume is (numerically) zero or NaN.
    #[error("enclosed volume is {volume:e} m³")]
    Enclosed {
        /// The volume, m³.
        volume: f64,
    },
}

/// Why a convex hull could not be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum HullProblem {
    /// Fewer than four points.
    #[error("{count} points cannot enclose a volume")]
    TooFewPoints {
        /// How many points.
        count: usize,
    },
    /// The hull builder panicked (caught).
    #[error("the hull builder panicked")]
    Panicked,
    /// The hull builder gave up on the input.
    #[error("{kind}")]
    Failed {
        /// The builder's failure, as its error variant names it (`DuplicatePoints(3, 7)`, ...).
        kind: HullFailure,
    },
}

/// The hull builder's failures (parry3d's `ConvexHullError`, without its type).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum HullFailure {
    /// An internal error of the builder.
    Internal(&'static str),
    /// A support point was missing.
    MissingSupportPoint,
    /// The input is incomplete.
    IncompleteInput,
    /// An unreachable state was reached.
    Unreachable,
    /// A triangle was left unfinished.
    UnfinishedTriangle,
    /// A T-junction (triangle, edge ends).
    TJunction(usize, u32, u32),
    /// Two points coincide (their indices).
    DuplicatePoints(usize, usize),
    /// Another failure.
    Other,
}

impl fmt::Display for HullFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HullFailure::Internal(s) => write!(f, "InternalError({s:?})"),
            other => write!(f, "{other:?}"),
        }
    }
}

/// ` at [x, y, z]` when known, else nothing.
fn at_point(at: &Option<[f64; 3]>) -> String {
    at.map(|p| format!(" at {p:?}")).unwrap_or_default()
}

/// `Result` with [`MomentsError`].
pub type Result<T, E = MomentsError> = std::result::Result<T, E>;
