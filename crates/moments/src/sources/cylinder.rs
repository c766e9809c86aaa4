//! [`Cylinder`]: a solid circular cylinder along its own z axis, with its pose.

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::{check_pose, check_positive};
use crate::error::Result;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;

/// A solid cylinder of `radius` and `length` (m) along its frame's z axis, centred on its
/// origin, whose pose in the object frame is `pose`; weighting per m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Pose of the cylinder's centre frame in the object frame.
    pub pose: Isometry3<f64>,
    /// Radius, m.
    pub radius: f64,
    /// Length along z, m.
    pub length: f64,
}

impl Cylinder {
    /// A cylinder (radius, length in m, finite and positive) centred at the origin along z.
    ///
    /// ```
    /// use faultline_moments::Cylinder;
    /// let c = Cylinder::new(1.0, 2.0).unwrap();
    /// assert!((c.moments(1.0).m - 2.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    pub fn new(radius: f64, length: f64) -> Result<Self> {
        check_positive("cylinder", "radius", radius)?;
        check_positive("cylinder", "length", length)?;
        Ok(Cylinder { pose: Isometry3::identity(), radius, length })
    }

    /// The same cylinder placed at `pose` in the object frame (checked finite).
    ///
    /// ```
    /// use faultline_moments::Cylinder;
    /// let c = Cylinder::new(1.0, 1.0).unwrap().with_pose(nalgebra::Isometry3::translation(0.0, 0.0, 1.0)).unwrap();
    /// assert!((c.moments(1.0).centroid().unwrap().z - 1.0).abs() < 1e-15);
    /// ```
    pub fn with_pose(self, pose: Isometry3<f64>) -> Result<Self> {
        check_pose("cylinder", &pose)?;
        Ok(Cylinder { pose, ..self })
    }

    /// Closed form: m = ρπr²L, I_c = diag(m(3r²+L²)/12, same, m r²/2), placed by the pose.
    pub fn moments(&self, rho: f64) -> Moments {
        let (r, l) = (self.radius, self.length);
        let m = rho * PI * r * r * l;
        let ixx = m * (3.0 * r * r + l * l) / 12.0;
        let ic = Matrix3::from_diagonal(&Vector3::new(ixx, ixx, m * r * r / 2.0));
        Moments::from_inertial(m, Vector3::zeros(), ic).transformed(&self.pose)
    }

    /// The inscribed regular `segments`-gon prism (3..=[`MAX_SEGMENTS`]) as a closed mesh
    /// in the object frame.
    pub fn mesh(&self, segments: usize) -> TriangleMesh {
        let (r, h) = (self.radius, self.length / 2.0);
        revolve(&[(0.0, -h), (r, -h), (r, h), (0.0, h)], segments, &self.pose)
    }
}

/// Most segments around a tessellated round primitive (larger requests are clamped).
pub const MAX_SEGMENTS: usize = 4096;

/// A closed mesh of revolution about z: the profile (radius, z) from the bottom pole to the
/// top pole, swept through `segments` (≥ 3) equal steps, placed by `pose`.
pub(crate) fn revolve(profile: &[(f64, f64)], segments: usize, pose: &Isometry3<f64>) -> TriangleMesh {
    let n = segments.clamp(3, MAX_SEGMENTS);
    let mut vertices = Vec::with_capacity(profile.len() * n);
    for &(r, z) in profile {
        for j in 0..n {
            let t = 2.0 * PI * j as f64 / n as f64;
            vertices.push(pose * Point3::new(r * t.cos(), r * t.sin(), z));
        }
    }
    let mut triangles = Vec::new();
    for i in 0..profile.len().saturating_sub(1) {
        for j in 0..n {
            let a = i * n + j;
            let b = i * n + (j + 1) % n;
            let (c, d) = (b + n, a + n);
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    TriangleMesh::new(vertices, triangles).map(|m| m.welded()).unwrap_or_default()
}
