//! [`Surface`]: a set of triangles as a surface (area measure), weighting per m².

use nalgebra::Vector3;

use super::Source;
use crate::density::Density;
use crate::error::Result;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;
use crate::quadrature::{integrate_simplex, Quadrature};
use crate::simplex::{area, Accum};

/// A surface made of triangles in the object frame (m); any topology (open, closed,
/// disconnected); weighting per m².
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    mesh: TriangleMesh,
}

impl Surface {
    /// The surface of `mesh`'s triangles (orientation does not matter).
    ///
    /// ```
    /// use faultline_moments::{Source, Surface, TriangleMesh};
    /// use nalgebra::Point3;
    /// let tri = TriangleMesh::new(
    ///     vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
    ///     vec![[0, 1, 2]],
    /// ).unwrap();
    /// assert_eq!(Surface::new(tri).moments(2.0).m, 1.0);
    /// ```
    pub fn new(mesh: TriangleMesh) -> Self {
        Surface { mesh }
    }

    /// The triangles, in the object frame.
    pub fn mesh(&self) -> &TriangleMesh {
        &self.mesh
    }

    /// The total area, m².
    pub fn area(&self) -> f64 {
        self.triangles().map(|[a, b, c]| area(&a, &b, &c)).sum()
    }

    fn triangles(&self) -> impl Iterator<Item = [Vector3<f64>; 3]> + '_ {
        let v = self.mesh.vertices();
        self.mesh.triangles().iter().map(move |t| [v[t[0]].coords, v[t[1]].coords, v[t[2]].coords])
    }

    fn origin(&self) -> Vector3<f64> {
        self.mesh.bounds().map_or(Vector3::zeros(), |(lo, hi)| (lo + hi) * 0.5)
    }
}

impl Source for Surface {
    /// Exact: per triangle A = ½|(b−a)×(c−a)|, ∫r = A s/3, ∫r rᵀ = A/12 (Σ vᵢvᵢᵀ + s sᵀ).
    fn moments(&self, rho: f64) -> Moments {
        let o = self.origin();
        let mut acc = Accum::new();
        for [a, b, c] in self.triangles() {
            acc.add_simplex(&[a - o, b - o, c - o], area(&a, &b, &c), rho);
        }
        acc.into_moments(&o)
    }

    fn moments_with(&self, density: &dyn Density, quadrature: Quadrature) -> Result<Moments> {
        let o = self.origin();
        let rule = quadrature.rule(2);
        let mut acc = Accum::new();
        for [a, b, c] in self.triangles() {
            integrate_simplex(
                &mut acc,
                &[a - o, b - o, c - o],
                area(&a, &b, &c),
                &rule,
                quadrature.splits,
                density,
                &o,
            )?;
        }
        Ok(acc.into_moments(&o))
    }
}
