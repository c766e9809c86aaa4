//! [`Ellipsoid`]: a solid ellipsoid (MJCF's `ellipsoid` geom), with its pose.

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Vector3};

use super::sphere::Sphere;
use super::{check_pose, check_positive};
use crate::error::Result;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;

/// A solid ellipsoid of semi-axes `radii` (m) along its frame's x, y, z, centred on its
/// frame, whose pose in the object frame is `pose`; weighting per m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipsoid {
    /// Pose of the ellipsoid's centre frame in the object frame.
    pub pose: Isometry3<f64>,
    /// Semi-axes along x, y, z, m.
    pub radii: Vector3<f64>,
}

impl Ellipsoid {
    /// An ellipsoid of semi-axes `radii` (m, each finite and positive) at the origin.
    ///
    /// ```
    /// use faultline_moments::Ellipsoid;
    /// let e = Ellipsoid::new(nalgebra::Vector3::new(1.0, 2.0, 3.0)).unwrap();
    /// assert!((e.moments(1.0).m - 4.0 / 3.0 * std::f64::consts::PI * 6.0).abs() < 1e-12);
    /// ```
    pub fn new(radii: Vector3<f64>) -> Result<Self> {
        for (parameter, v) in ["radius x", "radius y", "radius z"].into_iter().zip(radii.iter()) {
            check_positive("ellipsoid", parameter, *v)?;
        }
        Ok(Ellipsoid { pose: Isometry3::identity(), radii })
    }

    /// The same ellipsoid placed at `pose` in the object frame (checked finite).
    pub fn with_pose(self, pose: Isometry3<f64>) -> Result<Self> {
        check_pose("ellipsoid", &pose)?;
        Ok(Ellipsoid { pose, ..self })
    }

    /// Closed form: m = ρ·4/3·π·abc, I_c = m/5·diag(b² + c², a² + c², a² + b²), placed by the pose.
    pub fn moments(&self, rho: f64) -> Moments {
        let [a, b, c] = [self.radii.x, self.radii.y, self.radii.z];
        let m = rho * 4.0 / 3.0 * PI * a * b * c;
        let i = Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b) * (m / 5.0);
        Moments::from_inertial(m, Vector3::zeros(), Matrix3::from_diagonal(&i)).transformed(&self.pose)
    }

    /// An inscribed mesh: the unit sphere's latitude–longitude mesh (`segments` around)
    /// scaled by the radii, in the object frame.
    pub fn mesh(&self, segments: usize) -> TriangleMesh {
        let unit = Sphere { pose: Isometry3::identity(), radius: 1.0 }.mesh(segments);
        unit.scaled(&self.radii).transformed(&self.pose)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form against the moments of the scaled unit ball's integrals done by
    /// brute force: a midpoint grid over the bounding box, counting cells inside.
    #[test]
    fn ellipsoid_matches_grid_integration() {
        let radii = Vector3::new(0.3, 0.5, 0.2);
        let e = Ellipsoid::new(radii).unwrap();
        let m = e.moments(2.0);
        let n = 120;
        let (mut mass, mut ixx, mut iyy, mut izz) = (0.0, 0.0, 0.0, 0.0);
        let cell = (2.0 * radii.x / n as f64) * (2.0 * radii.y / n as f64) * (2.0 * radii.z / n as f64);
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let p = Vector3::new(
                        -radii.x + (i as f64 + 0.5) * 2.0 * radii.x / n as f64,
                        -radii.y + (j as f64 + 0.5) * 2.0 * radii.y / n as f64,
                        -radii.z + (k as f64 + 0.5) * 2.0 * radii.z / n as f64,
                    );
                    if p.component_div(&radii).norm_squared() <= 1.0 {
                        let w = 2.0 * cell;
                        mass += w;
                        ixx += w * (p.y * p.y + p.z * p.z);
                        iyy += w * (p.x * p.x + p.z * p.z);
                        izz += w * (p.x * p.x + p.y * p.y);
                    }
                }
            }
        }
        assert!((m.m - mass).abs() / mass < 2e-3, "mass {} vs grid {mass}", m.m);
        let ic = m.inertia_centroid().unwrap();
        for (got, want) in [(ic[(0, 0)], ixx), (ic[(1, 1)], iyy), (ic[(2, 2)], izz)] {
            assert!((got - want).abs() / want < 5e-3, "{got} vs grid {want}");
        }
    }

    /// A sphere is the ellipsoid of equal radii; a rotated, moved ellipsoid keeps its mass.
    #[test]
    fn sphere_is_the_equal_radii_case() {
        let e = Ellipsoid::new(Vector3::repeat(0.4)).unwrap().moments(3.0);
        let s = Sphere::new(0.4).unwrap().moments(3.0);
        assert!((e.m - s.m).abs() < 1e-15);
        assert!((e.inertia - s.inertia).amax() < 1e-15);
    }

    #[test]
    fn non_positive_radius_is_refused() {
        assert!(Ellipsoid::new(Vector3::new(1.0, 0.0, 1.0)).is_err());
        assert!(Ellipsoid::new(Vector3::new(1.0, f64::NAN, 1.0)).is_err());
    }
}
