//! [`Solid`]: the region bounded by a closed, consistently oriented triangle mesh,
//! integrated exactly by signed-volume tetrahedra (one per triangle, apex at the
//! bounding-box centre); several shells are summed, inward shells inside others are cavities.

use std::path::Path;

use nalgebra::Vector3;

use super::Source;
use crate::density::Density;
use crate::error::{MomentsError, Result};
use crate::mesh::TriangleMesh;
use crate::moments::Moments;
use crate::quadrature::{integrate_simplex, Quadrature};
use crate::simplex::{signed_volume, Accum};

/// A solid bounded by a closed, oriented (outward) triangle mesh in the object frame (m);
/// weighting per m³.
#[derive(Debug, Clone, PartialEq)]
pub struct Solid {
    mesh: TriangleMesh,
    apex: Vector3<f64>,
}

impl Solid {
    /// The solid bounded by `mesh` (welded first); fails unless it is closed, oriented and
    /// manifold with non-zero volume. Errors name `<memory>`; see [`Solid::from_mesh`].
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Solid, Source};
    /// let cube = Cuboid::new(nalgebra::Vector3::new(1.0, 2.0, 3.0)).unwrap();
    /// let solid = Solid::new(&cube.mesh()).unwrap();
    /// assert!((solid.volume() - 6.0).abs() < 1e-12);
    /// ```
    pub fn new(mesh: &TriangleMesh) -> Result<Self> {
        Self::from_mesh(mesh, &TriangleMesh::memory_path()).map(|(s, _)| s)
    }

    /// As [`Solid::new`], naming `path` in errors and notices. Shells of negative volume are
    /// reversed (notice), unless their bounds lie inside a positive shell's bounds: those are
    /// kept as cavities (notice).
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Solid};
    /// let inverted = Cuboid::new(nalgebra::Vector3::new(1.0, 1.0, 1.0)).unwrap().mesh().flipped();
    /// let (solid, notices) = Solid::from_mesh(&inverted, "cube.stl".as_ref()).unwrap();
    /// assert!(solid.volume() > 0.0 && notices[0].contains("cube.stl"));
    /// ```
    pub fn from_mesh(mesh: &TriangleMesh, path: &Path) -> Result<(Self, Vec<String>)> {
        let mesh = mesh.welded();
        let p = || path.to_path_buf();
        if mesh.is_empty() {
            return Err(MomentsError::NoVolume { path: p(), reason: "no triangles".into() });
        }
        if mesh.is_flat() {
            return Err(MomentsError::NoVolume { path: p(), reason: "all vertices lie in one plane".into() });
        }
        let topo = mesh.topology();
        if topo.boundary_edges > 0 {
            return Err(MomentsError::OpenMesh { path: p(), boundary_edges: topo.boundary_edges });
        }
        if topo.nonmanifold_edges > 0 {
            return Err(MomentsError::NonManifold { path: p(), edges: topo.nonmanifold_edges });
        }
        if topo.misoriented_edges > 0 {
            return Err(MomentsError::NotOriented { path: p(), misoriented_edges: topo.misoriented_edges });
        }
        let mesh_diag = mesh.diagonal();
        let apex = mesh.bounds().map_or(Vector3::zeros(), |(lo, hi)| (lo + hi) * 0.5);
        let shells = mesh.shells();
        let vols: Vec<f64> = shells.iter().map(|s| volume_of(&mesh, s, &apex)).collect();
        let bounds: Vec<_> = shells.iter().map(|s| mesh.subset(s).bounds()).collect();
        let mut notices = Vec::new();
        let mut triangles = Vec::with_capacity(mesh.triangles().len());
        for (i, shell) in shells.iter().enumerate() {
            let inside_positive = |b: &Option<Bounds>| {
                vols.iter().zip(&bounds).enumerate().any(|(j, (&v, ob))| {
                    j != i
                        && v > 0.0
                        && matches!((b, ob), (Some(inner), Some(outer)) if contains(outer, inner))
                })
            };
            let flip = if vols[i] < 0.0 {
                if inside_positive(&bounds[i]) {
                    notices.push(format!(
                        "{}: shell {} of {} is oriented inward inside another shell: kept as a cavity (volume {:.6e} m³)",
                        path.display(), i + 1, shells.len(), vols[i]
                    ));
                    false
                } else {
                    notices.push(format!(
                        "{}: shell {} of {} is oriented inward (volume {:.6e} m³): reversed",
                        path.display(),
                        i + 1,
                        shells.len(),
                        vols[i]
                    ));
                    true
                }
            } else {
                false
            };
            for &t in shell {
                let tri = mesh.triangles()[t];
                triangles.push(if flip { [tri[0], tri[2], tri[1]] } else { tri });
            }
        }
        let mesh = TriangleMesh::named(mesh.vertices().to_vec(), triangles, path)?;
        let solid = Solid { mesh, apex };
        let v = solid.volume();
        if v.is_nan() || v <= 1e-12 * mesh_diag.powi(3) {
            return Err(MomentsError::NoVolume {
                path: p(), reason: format!("enclosed volume is {v:e} m³")
            });
        }
        if shells.len() > 1 {
            notices.push(format!("{}: {} closed shells, summed", path.display(), shells.len()));
        }
        Ok((solid, notices))
    }

    /// The bounding mesh (welded, outward), in the object frame.
    pub fn mesh(&self) -> &TriangleMesh {
        &self.mesh
    }

    /// The enclosed volume, m³.
    pub fn volume(&self) -> f64 {
        volume_of(&self.mesh, &(0..self.mesh.triangles().len()).collect::<Vec<_>>(), &self.apex)
    }

    fn tetrahedra(&self) -> impl Iterator<Item = [Vector3<f64>; 3]> + '_ {
        let v = self.mesh.vertices();
        self.mesh.triangles().iter().map(move |t| {
            [v[t[0]].coords - self.apex, v[t[1]].coords - self.apex, v[t[2]].coords - self.apex]
        })
    }
}

type Bounds = (Vector3<f64>, Vector3<f64>);

fn contains(outer: &Bounds, inner: &Bounds) -> bool {
    (0..3).all(|k| inner.0[k] >= outer.0[k] && inner.1[k] <= outer.1[k])
}

fn volume_of(mesh: &TriangleMesh, tris: &[usize], apex: &Vector3<f64>) -> f64 {
    let v = mesh.vertices();
    tris.iter()
        .map(|&i| {
            let t = mesh.triangles()[i];
            signed_volume(&(v[t[0]].coords - apex), &(v[t[1]].coords - apex), &(v[t[2]].coords - apex))
        })
        .sum()
}

impl Source for Solid {
    /// Exact: Σ over triangles of the signed tetrahedron (apex, a, b, c), V = a·(b×c)/6,
    /// ∫r = V s/4, ∫r rᵀ = V/20 (Σ vᵢvᵢᵀ + s sᵀ) with the apex at 0.
    fn moments(&self, rho: f64) -> Moments {
        let mut acc = Accum::new();
        let zero = Vector3::zeros();
        for [a, b, c] in self.tetrahedra() {
            acc.add_simplex(&[zero, a, b, c], signed_volume(&a, &b, &c), rho);
        }
        acc.into_moments(&self.apex)
    }

    /// Quadrature on each signed tetrahedron (apex, triangle); ρ′ is evaluated inside the
    /// convex hull of the mesh and the apex, so it must be defined there.
    fn moments_with(&self, density: &dyn Density, quadrature: Quadrature) -> Result<Moments> {
        let rule = quadrature.rule(3);
        let mut acc = Accum::new();
        let zero = Vector3::zeros();
        for [a, b, c] in self.tetrahedra() {
            let v = signed_volume(&a, &b, &c);
            integrate_simplex(&mut acc, &[zero, a, b, c], v, &rule, quadrature.splits, density, &self.apex)?;
        }
        Ok(acc.into_moments(&self.apex))
    }
}
