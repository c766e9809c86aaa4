//! [`Sphere`]: a solid ball, with its pose.

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Vector3};

use super::cylinder::{revolve, MAX_SEGMENTS};
use super::{check_pose, check_positive};
use crate::error::Result;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;

/// A solid ball of `radius` (m) centred on its frame, whose pose in the object frame is
/// `pose`; weighting per m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    /// Pose of the ball's centre frame in the object frame.
    pub pose: Isometry3<f64>,
    /// Radius, m.
    pub radius: f64,
}

impl Sphere {
    /// A ball of `radius` (m, finite and positive) at the origin.
    ///
    /// ```
    /// use faultline_moments::Sphere;
    /// let b = Sphere::new(1.0).unwrap();
    /// assert!((b.moments(1.0).m - 4.0 / 3.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    pub fn new(radius: f64) -> Result<Self> {
        check_positive("sphere", "radius", radius)?;
        Ok(Sphere { pose: Isometry3::identity(), radius })
    }

    /// The same ball placed at `pose` in the object frame (checked finite).
    ///
    /// ```
    /// use faultline_moments::Sphere;
    /// let b = Sphere::new(1.0).unwrap().with_pose(nalgebra::Isometry3::translation(2.0, 0.0, 0.0)).unwrap();
    /// assert!((b.moments(1.0).centroid().unwrap().x - 2.0).abs() < 1e-15);
    /// ```
    pub fn with_pose(self, pose: Isometry3<f64>) -> Result<Self> {
        check_pose("sphere", &pose)?;
        Ok(Sphere { pose, ..self })
    }

    /// Closed form: m = ρ·4/3·πr³, I_c = 2/5·m r²·E, placed by the pose.
    pub fn moments(&self, rho: f64) -> Moments {
        let r = self.radius;
        let m = rho * 4.0 / 3.0 * PI * r.powi(3);
        Moments::from_inertial(m, Vector3::zeros(), Matrix3::identity() * (0.4 * m * r * r))
            .transformed(&self.pose)
    }

    /// An inscribed latitude–longitude mesh (`segments` ≥ 3 around, `segments/2` rings) in
    /// the object frame.
    pub fn mesh(&self, segments: usize) -> TriangleMesh {
        let rings = (segments.min(MAX_SEGMENTS) / 2).max(2);
        let profile: Vec<(f64, f64)> = (0..=rings)
            .map(|i| {
                let phi = PI * i as f64 / rings as f64;
                (self.radius * phi.sin(), -self.radius * phi.cos())
            })
            .collect();
        revolve(&profile, segments, &self.pose)
    }
}
