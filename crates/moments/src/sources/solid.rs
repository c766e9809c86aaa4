//! [`Solid`]: the region bounded by a closed, consistently oriented triangle mesh,
//! integrated exactly by signed-volume tetrahedra (one per triangle, apex at the
//! bounding-box centre); several shells are summed, inward shells inside others are cavities.

use std::path::Path;

use nalgebra::Vector3;

use super::Source;
use crate::density::Density;
use crate::error::{MomentsError, NoVolumeReason, Result};
use crate::mesh::TriangleMesh;
use crate::moments::Moments;
use crate::notice::{MeshNotice, Notice, ShellChange};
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
    /// manifold with non-zero volume. Errors name it [`TriangleMesh::UNNAMED`]; see
    /// [`Solid::from_mesh`] to name it.
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Solid, Source};
    /// let cube = Cuboid::new(nalgebra::Vector3::new(1.0, 2.0, 3.0)).unwrap();
    /// let solid = Solid::new(&cube.mesh()).unwrap();
    /// assert!((solid.volume() - 6.0).abs() < 1e-12);
    /// ```
    pub fn new(mesh: &TriangleMesh) -> Result<Self> {
        Self::from_mesh(mesh, TriangleMesh::UNNAMED.as_ref()).map(|(s, _)| s)
    }

    /// As [`Solid::new`], naming `path` in errors and notices. A shell inside no other is a
    /// solid, reversed when oriented inward (notice); a shell inside others keeps its
    /// orientation (inward: a cavity, notice) unless the shell containing it was reversed,
    /// then it is reversed too (notice). Containment is tested by winding number, not by
    /// bounding boxes.
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Solid};
    /// let inverted = Cuboid::new(nalgebra::Vector3::new(1.0, 1.0, 1.0)).unwrap().mesh().flipped();
    /// let (solid, notices) = Solid::from_mesh(&inverted, "cube.stl".as_ref()).unwrap();
    /// assert!(solid.volume() > 0.0 && notices[0].to_string().contains("cube.stl"));
    /// ```
    pub fn from_mesh(mesh: &TriangleMesh, path: &Path) -> Result<(Self, Vec<Notice>)> {
        let mesh = mesh.welded();
        let p = || path.to_path_buf();
        if mesh.is_empty() {
            return Err(MomentsError::NoVolume { path: p(), reason: NoVolumeReason::NoTriangles });
        }
        if mesh.is_flat() {
            return Err(MomentsError::NoVolume { path: p(), reason: NoVolumeReason::Flat });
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
        let flips = shell_orientations(&mesh, &shells, &vols);
        let mut notices = Vec::new();
        let mut triangles = Vec::with_capacity(mesh.triangles().len());
        for (i, shell) in shells.iter().enumerate() {
            let (flip, cavity) = flips[i];
            let change = match (flip, cavity) {
                (false, false) => None,
                (false, true) => Some(ShellChange::KeptAsCavity),
                (true, false) => Some(ShellChange::Reversed),
                (true, true) => Some(ShellChange::ReversedIntoCavity),
            };
            if let Some(change) = change {
                notices.push(Notice::Mesh {
                    link: None,
                    path: path.to_path_buf(),
                    kind: MeshNotice::Shell { shell: i + 1, shells: shells.len(), change, volume: vols[i] },
                });
            }
            for &t in shell {
                let tri = mesh.triangles()[t];
                triangles.push(if flip { [tri[0], tri[2], tri[1]] } else { tri });
            }
        }
        let mesh = TriangleMesh::named(mesh.vertices().to_vec(), triangles, path)?;
        let solid = Solid { mesh, apex };
        let v = solid.volume();
        if v.is_nan() || v <= 1e-12 * mesh_diag.powi(3) {
            return Err(MomentsError::NoVolume { path: p(), reason: NoVolumeReason::Enclosed { volume: v } });
        }
        if shells.len() > 1 {
            notices.push(Notice::Mesh {
                link: None,
                path: path.to_path_buf(),
                kind: MeshNotice::ShellsSummed { shells: shells.len() },
            });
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

/// Most vertices of a shell tested for lying inside another shell.
const CONTAINMENT_SAMPLES: usize = 8;

/// Per shell: (reverse it?, is it a cavity?). A shell lies inside another when its bounds
/// do and the first of its sampled vertices not on the other's surface has a winding
/// number of magnitude > 3/4 about it (surface points, |w| ≈ 1/2, are skipped). Shells inside no other are solids,
/// reversed when inward. A shell inside others is judged against the smallest of them
/// (its container): it inherits the container's reversal (a whole nest written inside
/// out), otherwise it is kept as written (inward: a cavity; outward: a solid in a cavity
/// or overlapping its container, as the file says).
fn shell_orientations(mesh: &TriangleMesh, shells: &[Vec<usize>], vols: &[f64]) -> Vec<(bool, bool)> {
    let bounds: Vec<Option<Bounds>> = shells.iter().map(|s| mesh.subset(s).bounds()).collect();
    let v = mesh.vertices();
    let samples: Vec<Vec<Vector3<f64>>> = shells
        .iter()
        .map(|s| {
            let step = (s.len() / CONTAINMENT_SAMPLES).max(1);
            s.iter()
                .step_by(step)
                .take(CONTAINMENT_SAMPLES)
                .map(|&t| v[mesh.triangles()[t][0]].coords)
                .collect()
        })
        .collect();
    let inside = |i: usize, j: usize| {
        matches!((&bounds[j], &bounds[i]), (Some(outer), Some(inner)) if contains(outer, inner))
            && samples[i]
                .iter()
                .map(|p| winding_number(mesh, &shells[j], p).abs())
                .find(|w| !(0.25..=0.75).contains(w))
                .is_some_and(|w| w > 0.75)
    };
    let containers: Vec<Vec<usize>> =
        (0..shells.len()).map(|i| (0..shells.len()).filter(|&j| j != i && inside(i, j)).collect()).collect();
    // outermost first: a container has fewer containers than what it contains
    let mut order: Vec<usize> = (0..shells.len()).collect();
    order.sort_by_key(|&i| containers[i].len());
    let mut out = vec![(false, false); shells.len()];
    for i in order {
        let container =
            containers[i].iter().copied().min_by(|&a, &b| vols[a].abs().total_cmp(&vols[b].abs()));
        let flip = match container {
            None => vols[i] < 0.0,
            Some(c) => out[c].0,
        };
        let signed = if flip { -vols[i] } else { vols[i] };
        out[i] = (flip, signed < 0.0);
    }
    out
}

/// The winding number of the closed shell `tris` about the point `p` (+1 inside an
/// outward shell, −1 inside an inward one, 0 outside), by signed solid angles.
fn winding_number(mesh: &TriangleMesh, tris: &[usize], p: &Vector3<f64>) -> f64 {
    let v = mesh.vertices();
    let total: f64 = tris
        .iter()
        .map(|&t| {
            let t = mesh.triangles()[t];
            let (a, b, c) = (v[t[0]].coords - p, v[t[1]].coords - p, v[t[2]].coords - p);
            let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
            let num = a.dot(&b.cross(&c));
            let den = la * lb * lc + a.dot(&b) * lc + a.dot(&c) * lb + b.dot(&c) * la;
            2.0 * num.atan2(den)
        })
        .sum();
    total / (4.0 * std::f64::consts::PI)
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
