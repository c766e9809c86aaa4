//! [`Notice`]: what reducing objects to moments reports without failing (policy choices,
//! fallbacks, reoriented shells, likely-millimetre meshes), with the link and mesh file it
//! concerns; `Display` gives the one-line text shown to users.

use std::fmt;
use std::path::PathBuf;

/// One notice, naming the link (when the object belongs to one) and the mesh file.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Notice {
    /// A link has no inertial: its inertial-weighted moments are zero.
    NoInertial {
        /// The link's name.
        link: String,
    },
    /// A link has no objects, collision or visual geometry: its moments are zero.
    NoGeometry {
        /// The link's name.
        link: String,
    },
    /// A link has no collision geometry: its visual geometry is used.
    VisualFallback {
        /// The link's name.
        link: String,
    },
    /// Something about a mesh file.
    Mesh {
        /// The link whose object the mesh is, when known.
        link: Option<String>,
        /// The mesh file (or what an in-memory mesh is, e.g. `` `triangles` object ``).
        path: PathBuf,
        /// What happened.
        kind: MeshNotice,
    },
}

impl Notice {
    /// The link the notice concerns, if known.
    pub fn link(&self) -> Option<&str> {
        match self {
            Notice::NoInertial { link } | Notice::NoGeometry { link } | Notice::VisualFallback { link } => {
                Some(link)
            }
            Notice::Mesh { link, .. } => link.as_deref(),
        }
    }

    /// The notice attributed to `link` (mesh notices without a link get it; others keep theirs).
    pub fn on_link(self, name: &str) -> Notice {
        match self {
            Notice::Mesh { link: None, path, kind } => {
                Notice::Mesh { link: Some(name.to_string()), path, kind }
            }
            other => other,
        }
    }
}

/// What happened to a mesh (see [`Notice::Mesh`]).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum MeshNotice {
    /// Triangles with a repeated vertex were dropped after welding.
    DegenerateTrianglesDropped {
        /// How many.
        count: usize,
    },
    /// The mesh bounds no solid: the solid of its convex hull is used (policy `hull`).
    ConvexHull {
        /// Why it bounds no solid.
        defect: MeshDefect,
        /// The hull's volume, m³.
        volume: f64,
    },
    /// The mesh bounds no solid: its surface is used, weighting per m² (policy `surface`).
    Surface {
        /// Why it bounds no solid.
        defect: MeshDefect,
    },
    /// A shell of a closed mesh was kept as a cavity or reversed.
    Shell {
        /// The shell, 1-based.
        shell: usize,
        /// Number of shells.
        shells: usize,
        /// What was done with it.
        change: ShellChange,
        /// Its signed volume as written, m³.
        volume: f64,
    },
    /// A closed mesh has several shells, summed.
    ShellsSummed {
        /// Number of shells.
        shells: usize,
    },
    /// The mesh is larger than `LARGE_MESH` (10) m: likely in millimetres.
    LikelyMillimetres {
        /// Its bounding-box diagonal after scaling, m.
        size: f64,
        /// The scale applied.
        scale: [f64; 3],
    },
}

/// Why a mesh bounds no solid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshDefect {
    /// Some edges bound one triangle only.
    Open {
        /// How many.
        boundary_edges: usize,
    },
    /// Some edges are traversed twice in the same direction.
    NotOriented {
        /// How many.
        misoriented_edges: usize,
    },
    /// Some edges bound more than two triangles.
    NonManifold {
        /// How many.
        edges: usize,
    },
}

/// What was done with a shell of a closed mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShellChange {
    /// Oriented inward inside another shell: kept as a cavity.
    KeptAsCavity,
    /// Oriented inward: reversed.
    Reversed,
    /// Inside a reversed shell: reversed into a cavity.
    ReversedIntoCavity,
}

impl fmt::Display for MeshDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshDefect::Open { boundary_edges } => {
                write!(f, "mesh is open ({boundary_edges} boundary edges)")
            }
            MeshDefect::NotOriented { misoriented_edges } => {
                write!(f, "mesh is not consistently oriented ({misoriented_edges} edges)")
            }
            MeshDefect::NonManifold { edges } => write!(f, "mesh is not manifold ({edges} edges)"),
        }
    }
}

impl fmt::Display for ShellChange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ShellChange::KeptAsCavity => "is oriented inward inside another shell: kept as a cavity",
            ShellChange::Reversed => "is oriented inward: reversed",
            ShellChange::ReversedIntoCavity => "lies inside a reversed shell: reversed into a cavity",
        })
    }
}

impl fmt::Display for MeshNotice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshNotice::DegenerateTrianglesDropped { count } => {
                write!(f, "{count} degenerate triangles dropped after merging coincident vertices")
            }
            MeshNotice::ConvexHull { defect, volume } => write!(
                f,
                "{defect}: using the solid of its convex hull (mesh policy hull; volume {volume:.6e} m³)"
            ),
            MeshNotice::Surface { defect } => {
                write!(f, "{defect}: using its surface, weighting per m² (mesh policy surface)")
            }
            MeshNotice::Shell { shell, shells, change, volume } => {
                write!(f, "shell {shell} of {shells} {change} (volume {volume:.6e} m³ as written)")
            }
            MeshNotice::ShellsSummed { shells } => write!(f, "{shells} closed shells, summed"),
            MeshNotice::LikelyMillimetres { size, scale } => write!(
                f,
                "the mesh spans {size:.1} m (after scale {scale:?}): likely in millimetres; a scale of 0.001 may be missing"
            ),
        }
    }
}

impl fmt::Display for Notice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Notice::NoInertial { link } => write!(f, "link {link}: no inertial: zero moments"),
            Notice::NoGeometry { link } => {
                write!(f, "link {link}: no objects, collision or visual geometry: zero moments")
            }
            Notice::VisualFallback { link } => {
                write!(f, "link {link}: no collision geometry: using its visual geometry")
            }
            Notice::Mesh { link, path, kind } => {
                if let Some(link) = link {
                    write!(f, "link {link}: ")?;
                }
                write!(f, "{}: {kind}", path.display())
            }
        }
    }
}
