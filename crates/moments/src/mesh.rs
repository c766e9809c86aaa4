//! [`TriangleMesh`]: an indexed triangle mesh in its own frame (m), with vertex welding,
//! per-axis scaling and the edge-topology check ([`Topology`]) that decides whether it
//! bounds a solid.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Isometry3, Point3, Vector3};

use crate::error::{MomentsError, NoVolumeReason, Result};

/// An indexed triangle mesh: vertices (m, in the mesh's frame) and triangles as vertex
/// indices, counter-clockwise seen from outside for a solid.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TriangleMesh {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[usize; 3]>,
}

/// Edge topology of a mesh (after welding): what makes it a closed, oriented surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Topology {
    /// Edges used by exactly one triangle (0 for a closed mesh).
    pub boundary_edges: usize,
    /// Edges used by two triangles in the same direction (0 for a consistently oriented mesh).
    pub misoriented_edges: usize,
    /// Edges used by more than two triangles (0 for a manifold mesh).
    pub nonmanifold_edges: usize,
    /// Triangles with a repeated vertex index (zero area by construction).
    pub degenerate_triangles: usize,
    /// Connected components (shells) joined through shared edges.
    pub shells: usize,
}

impl Topology {
    /// Whether the mesh is closed, consistently oriented and manifold: it bounds a solid.
    pub fn is_solid(&self) -> bool {
        self.boundary_edges == 0 && self.misoriented_edges == 0 && self.nonmanifold_edges == 0
    }
}

impl TriangleMesh {
    /// A mesh from vertices (m) and triangles, checking every index is in range and every
    /// coordinate finite (errors name it [`TriangleMesh::UNNAMED`]; see [`TriangleMesh::named`]
    /// to name it by its file or by what it is).
    ///
    /// ```
    /// use faultline_moments::TriangleMesh;
    /// use nalgebra::Point3;
    /// let tri = TriangleMesh::new(
    ///     vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
    ///     vec![[0, 1, 2]],
    /// ).unwrap();
    /// assert_eq!(tri.triangles().len(), 1);
    /// ```
    pub fn new(vertices: Vec<Point3<f64>>, triangles: Vec<[usize; 3]>) -> Result<Self> {
        Self::named(vertices, triangles, Path::new(Self::UNNAMED))
    }

    /// What errors and notices call a mesh given as vertices and triangles without a name.
    pub const UNNAMED: &'static str = "mesh given as vertices and triangles";

    /// As [`TriangleMesh::new`], with errors naming `path`: the mesh's file, or a description
    /// of an in-memory mesh (`` `triangles` object ``) that the error's context completes.
    ///
    /// ```
    /// use faultline_moments::TriangleMesh;
    /// let err = TriangleMesh::named(vec![], vec![[0, 1, 2]], "a.stl".as_ref()).unwrap_err();
    /// assert!(err.to_string().contains("a.stl"));
    /// ```
    pub fn named(vertices: Vec<Point3<f64>>, triangles: Vec<[usize; 3]>, path: &Path) -> Result<Self> {
        for (t, tri) in triangles.iter().enumerate() {
            for &index in tri {
                if index >= vertices.len() {
                    return Err(MomentsError::IndexOutOfRange {
                        path: path.to_path_buf(),
                        triangle: t,
                        index,
                        len: vertices.len(),
                    });
                }
            }
        }
        if let Some(v) = vertices.iter().find(|v| !v.iter().all(|c| c.is_finite())) {
            return Err(MomentsError::NoVolume {
                path: path.to_path_buf(),
                reason: NoVolumeReason::NonFiniteVertex { vertex: v.coords.into() },
            });
        }
        Ok(TriangleMesh { vertices, triangles })
    }

    /// The vertices, m, in the mesh's frame.
    pub fn vertices(&self) -> &[Point3<f64>] {
        &self.vertices
    }

    /// The triangles, as vertex indices.
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }

    /// Whether the mesh has no triangles.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// This mesh and `other` as one mesh (the union of their triangle sets).
    pub fn merged(mut self, other: &TriangleMesh) -> TriangleMesh {
        let off = self.vertices.len();
        self.vertices.extend_from_slice(&other.vertices);
        self.triangles.extend(other.triangles.iter().map(|t| [t[0] + off, t[1] + off, t[2] + off]));
        self
    }

    /// The mesh with each vertex scaled per axis (`scale`, dimensionless); a mirroring scale
    /// (negative product) reverses every triangle so that outward stays outward.
    pub fn scaled(&self, scale: &Vector3<f64>) -> TriangleMesh {
        let vertices = self.vertices.iter().map(|p| Point3::from(p.coords.component_mul(scale))).collect();
        let mirror = scale.x * scale.y * scale.z < 0.0;
        let triangles = self.triangles.iter().map(|t| if mirror { [t[0], t[2], t[1]] } else { *t }).collect();
        TriangleMesh { vertices, triangles }
    }

    /// The mesh moved rigidly: each vertex r ↦ pose·r (into the frame `pose` is given in).
    pub fn transformed(&self, pose: &Isometry3<f64>) -> TriangleMesh {
        TriangleMesh {
            vertices: self.vertices.iter().map(|p| pose * p).collect(),
            triangles: self.triangles.clone(),
        }
    }

    /// The mesh with every triangle's orientation reversed.
    pub fn flipped(&self) -> TriangleMesh {
        TriangleMesh {
            vertices: self.vertices.clone(),
            triangles: self.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect(),
        }
    }

    /// The mesh with coincident vertices merged (coordinates equal after rounding to
    /// 1e-9 of the bounding-box diagonal), unused vertices dropped and triangles with a
    /// repeated vertex removed.
    pub fn welded(&self) -> TriangleMesh {
        let tol = self.diagonal() * 1e-9;
        let key = |p: &Point3<f64>| -> [i64; 3] {
            let q = |x: f64| if tol > 0.0 { (x / tol).round() as i64 } else { 0 };
            [q(p.x), q(p.y), q(p.z)]
        };
        let mut map: HashMap<[i64; 3], usize> = HashMap::new();
        let mut vertices = Vec::new();
        let mut remap = vec![usize::MAX; self.vertices.len()];
        let mut triangles = Vec::with_capacity(self.triangles.len());
        for t in &self.triangles {
            let mut out = [0usize; 3];
            for (o, &i) in out.iter_mut().zip(t) {
                if remap[i] == usize::MAX {
                    let p = self.vertices[i];
                    remap[i] = *map.entry(key(&p)).or_insert_with(|| {
                        vertices.push(p);
                        vertices.len() - 1
                    });
                }
                *o = remap[i];
            }
            if out[0] != out[1] && out[1] != out[2] && out[0] != out[2] {
                triangles.push(out);
            }
        }
        TriangleMesh { vertices, triangles }
    }

    /// Axis-aligned bounds (min, max) of the vertices used by triangles, m; `None` if empty.
    pub fn bounds(&self) -> Option<(Vector3<f64>, Vector3<f64>)> {
        let mut it = self.triangles.iter().flatten().map(|&i| self.vertices[i].coords);
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), p| (lo.inf(&p), hi.sup(&p))))
    }

    /// Length of the bounding-box diagonal, m (0 if empty).
    pub fn diagonal(&self) -> f64 {
        let b = if self.triangles.is_empty() {
            let mut it = self.vertices.iter().map(|p| p.coords);
            it.next().map(|f| it.fold((f, f), |(lo, hi), p| (lo.inf(&p), hi.sup(&p))))
        } else {
            self.bounds()
        };
        b.map_or(0.0, |(lo, hi)| (hi - lo).norm())
    }

    /// The edge topology of the mesh as it is (weld first to join coincident vertices).
    pub fn topology(&self) -> Topology {
        let mut edges: HashMap<(usize, usize), (u32, u32)> = HashMap::new();
        let mut degenerate = 0;
        for t in &self.triangles {
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                degenerate += 1;
                continue;
            }
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                let e = edges.entry((a.min(b), a.max(b))).or_insert((0, 0));
                if a < b {
                    e.0 += 1;
                } else {
                    e.1 += 1;
                }
            }
        }
        let mut topo = Topology { degenerate_triangles: degenerate, ..Topology::default() };
        for &(f, b) in edges.values() {
            match f + b {
                1 => topo.boundary_edges += 1,
                2 if f != 1 => topo.misoriented_edges += 1,
                2 => {}
                _ => topo.nonmanifold_edges += 1,
            }
        }
        topo.shells = self.shells().len();
        topo
    }

    /// The triangles grouped into shells (connected through shared vertices), as indices
    /// into [`TriangleMesh::triangles`].
    pub fn shells(&self) -> Vec<Vec<usize>> {
        let mut parent: Vec<usize> = (0..self.vertices.len()).collect();
        fn find(p: &mut [usize], mut x: usize) -> usize {
            while p[x] != x {
                p[x] = p[p[x]];
                x = p[x];
            }
            x
        }
        for t in &self.triangles {
            let r0 = find(&mut parent, t[0]);
            for &v in &t[1..] {
                let r = find(&mut parent, v);
                parent[r] = r0;
            }
        }
        let mut groups: HashMap<usize, Vec<usize>> = HashMap::new();
        for (i, t) in self.triangles.iter().enumerate() {
            groups.entry(find(&mut parent, t[0])).or_default().push(i);
        }
        let mut out: Vec<Vec<usize>> = groups.into_values().collect();
        out.sort_by_key(|g| g.first().copied());
        out
    }

    /// The sub-mesh of the listed triangles (all vertices kept).
    pub fn subset(&self, triangles: &[usize]) -> TriangleMesh {
        TriangleMesh {
            vertices: self.vertices.clone(),
            triangles: triangles.iter().filter_map(|&i| self.triangles.get(i).copied()).collect(),
        }
    }

    /// Whether all vertices used by triangles lie (to 1e-9 relative) in one plane or line.
    pub fn is_flat(&self) -> bool {
        let used: Vec<Vector3<f64>> =
            self.triangles.iter().flatten().map(|&i| self.vertices[i].coords).collect();
        if used.len() < 4 {
            return true;
        }
        let mean: Vector3<f64> = used.iter().sum::<Vector3<f64>>() / used.len() as f64;
        // normalise so that the covariance cannot overflow
        let scale = used.iter().map(|p| (p - mean).amax()).fold(0.0, f64::max);
        if !(scale.is_finite() && scale > 0.0) {
            return true;
        }
        let mut cov = nalgebra::Matrix3::zeros();
        for p in &used {
            let d = (p - mean) / scale;
            cov += d * d.transpose();
        }
        match cov.try_symmetric_eigen(f64::EPSILON, 1000) {
            Some(e) => {
                let (max, min) = (e.eigenvalues.max(), e.eigenvalues.min());
                max.is_nan() || max <= 0.0 || min <= max * 1e-18
            }
            None => true,
        }
    }
}
