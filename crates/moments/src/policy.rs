//! [`MeshPolicy`]: what a mesh that does not bound a solid becomes, and [`MeshObject`]:
//! the solid or surface a mesh was read as.

use std::path::Path;

use crate::density::Density;
use crate::error::{MomentsError, NoVolumeReason, Result};
use crate::hull::convex_hull;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;
use crate::notice::{MeshDefect, MeshNotice, Notice};
use crate::quadrature::Quadrature;
use crate::sources::solid::Solid;
use crate::sources::surface::Surface;
use crate::sources::Source;

/// What to do with a mesh that is open, inconsistently oriented or not manifold. (A mesh
/// with no volume at all — empty, flat, not finite — is always an error.)
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MeshPolicy {
    /// Fail with [`MomentsError::OpenMesh`], [`MomentsError::NotOriented`] or
    /// [`MomentsError::NonManifold`].
    Error,
    /// Use the solid of its convex hull (weighting per m³), with a notice. The default.
    #[default]
    Hull,
    /// Use its triangles as a surface (weighting per m²), with a notice.
    Surface,
}

impl MeshPolicy {
    /// The lower-case name (`error`, `hull`, `surface`).
    pub fn as_str(self) -> &'static str {
        match self {
            MeshPolicy::Error => "error",
            MeshPolicy::Hull => "hull",
            MeshPolicy::Surface => "surface",
        }
    }
}

impl std::str::FromStr for MeshPolicy {
    type Err = MomentsError;
    /// Parses `error`, `hull` or `surface` (any case); else [`MomentsError::UnknownMeshPolicy`].
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "error" => Ok(MeshPolicy::Error),
            "hull" => Ok(MeshPolicy::Hull),
            "surface" => Ok(MeshPolicy::Surface),
            _ => Err(MomentsError::UnknownMeshPolicy { text: s.to_string() }),
        }
    }
}

/// What a mesh was read as: a solid (its own, or its hull's) or a surface.
#[derive(Debug, Clone, PartialEq)]
pub enum MeshObject {
    /// A solid; weighting per m³.
    Solid(Solid),
    /// A surface; weighting per m².
    Surface(Surface),
}

impl MeshObject {
    /// Reads `mesh` (named `path` in errors and notices) as a solid if it bounds one, else
    /// as `policy` says; notices (naming the mesh and the choice) are appended to
    /// `notices`. A mesh without volume (empty, flat, not finite) is always an error.
    ///
    /// ```
    /// use faultline_moments::{Cuboid, MeshObject, MeshPolicy, TriangleMesh};
    /// let cube = Cuboid::new(nalgebra::Vector3::new(1.0, 1.0, 1.0)).unwrap().mesh();
    /// // drop one triangle: the mesh is open, and the hull policy closes it
    /// let open = TriangleMesh::new(cube.vertices().to_vec(), cube.triangles()[1..].to_vec()).unwrap();
    /// let mut notices = Vec::new();
    /// let obj = MeshObject::from_mesh(&open, MeshPolicy::Hull, "open.stl".as_ref(), &mut notices).unwrap();
    /// assert!(matches!(obj, MeshObject::Solid(_)) && notices[0].to_string().contains("open.stl"));
    /// ```
    pub fn from_mesh(
        mesh: &TriangleMesh,
        policy: MeshPolicy,
        path: &Path,
        notices: &mut Vec<Notice>,
    ) -> Result<Self> {
        let welded = mesh.welded();
        if welded.is_empty() {
            return Err(MomentsError::NoVolume {
                path: path.to_path_buf(),
                reason: NoVolumeReason::NoNonDegenerateTriangles,
            });
        }
        if welded.is_flat() {
            return Err(MomentsError::NoVolume { path: path.to_path_buf(), reason: NoVolumeReason::Flat });
        }
        let dropped = mesh.triangles().len() - welded.triangles().len();
        if dropped > 0 {
            notices.push(mesh_notice(path, MeshNotice::DegenerateTrianglesDropped { count: dropped }));
        }
        let (problem, defect) = match Solid::from_mesh(&welded, path) {
            Ok((solid, mut n)) => {
                notices.append(&mut n);
                return Ok(MeshObject::Solid(solid));
            }
            Err(e @ MomentsError::OpenMesh { boundary_edges, .. }) => {
                (e, MeshDefect::Open { boundary_edges })
            }
            Err(e @ MomentsError::NotOriented { misoriented_edges, .. }) => {
                (e, MeshDefect::NotOriented { misoriented_edges })
            }
            Err(e @ MomentsError::NonManifold { edges, .. }) => (e, MeshDefect::NonManifold { edges }),
            Err(e) => return Err(e),
        };
        match policy {
            MeshPolicy::Error => Err(problem),
            MeshPolicy::Hull => {
                let hull = convex_hull(&used_vertices(&welded), path)?;
                let (solid, _) = Solid::from_mesh(&hull, path)?;
                notices.push(mesh_notice(path, MeshNotice::ConvexHull { defect, volume: solid.volume() }));
                Ok(MeshObject::Solid(solid))
            }
            MeshPolicy::Surface => {
                notices.push(mesh_notice(path, MeshNotice::Surface { defect }));
                Ok(MeshObject::Surface(Surface::new(welded)))
            }
        }
    }
}

fn mesh_notice(path: &Path, kind: MeshNotice) -> Notice {
    Notice::Mesh { link: None, path: path.to_path_buf(), kind }
}

fn used_vertices(mesh: &TriangleMesh) -> Vec<nalgebra::Point3<f64>> {
    let mut used = vec![false; mesh.vertices().len()];
    for &i in mesh.triangles().iter().flatten() {
        used[i] = true;
    }
    mesh.vertices().iter().zip(used).filter(|(_, u)| *u).map(|(p, _)| *p).collect()
}

impl Source for MeshObject {
    fn moments(&self, rho: f64) -> Moments {
        match self {
            MeshObject::Solid(s) => s.moments(rho),
            MeshObject::Surface(s) => s.moments(rho),
        }
    }
    fn moments_with(&self, density: &dyn Density, quadrature: Quadrature) -> Result<Moments> {
        match self {
            MeshObject::Solid(s) => s.moments_with(density, quadrature),
            MeshObject::Surface(s) => s.moments_with(density, quadrature),
        }
    }
}
