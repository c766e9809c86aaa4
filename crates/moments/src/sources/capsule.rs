//! [`Capsule`]: a cylinder with hemispherical caps along its own z axis, with its pose.

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Vector3};

use super::cylinder::{revolve, MAX_SEGMENTS};
use super::{check_pose, check_positive};
use crate::error::{MomentsError, Result};
use crate::mesh::TriangleMesh;
use crate::moments::Moments;

/// A solid capsule: a cylinder of `radius` and `length` (m, the straight part) along its
/// frame's z axis, centred on its origin, closed by two hemispheres of `radius`; whose pose
/// in the object frame is `pose`; weighting per m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capsule {
    /// Pose of the capsule's centre frame in the object frame.
    pub pose: Isometry3<f64>,
    /// Radius of the cylinder and caps, m.
    pub radius: f64,
    /// Length of the cylindrical part along z, m (0 gives a ball).
    pub length: f64,
}

impl Capsule {
    /// A capsule (radius > 0, length ≥ 0, m) centred at the origin along z.
    ///
    /// ```
    /// use faultline_moments::Capsule;
    /// let c = Capsule::new(1.0, 0.0).unwrap(); // a unit ball
    /// assert!((c.moments(1.0).m - 4.0 / 3.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    pub fn new(radius: f64, length: f64) -> Result<Self> {
        check_positive("capsule", "radius", radius)?;
        if !(length.is_finite() && length >= 0.0) {
            return Err(MomentsError::InvalidShape {
                shape: "capsule",
                problem: crate::error::ShapeProblem::Negative { parameter: "length", value: length },
            });
        }
        Ok(Capsule { pose: Isometry3::identity(), radius, length })
    }

    /// The same capsule placed at `pose` in the object frame (checked finite).
    ///
    /// ```
    /// use faultline_moments::Capsule;
    /// let c = Capsule::new(0.1, 1.0).unwrap().with_pose(nalgebra::Isometry3::translation(0.0, 1.0, 0.0)).unwrap();
    /// assert!((c.moments(1.0).centroid().unwrap().y - 1.0).abs() < 1e-15);
    /// ```
    pub fn with_pose(self, pose: Isometry3<f64>) -> Result<Self> {
        check_pose("capsule", &pose)?;
        Ok(Capsule { pose, ..self })
    }

    /// Closed form: the cylinder plus two hemispheres of mass m_h = ρ·2/3·πr³, each with
    /// I_zz = 2/5·m_h r² and, about the capsule centre, I_xx = 2/5·m_h r² + m_h(L²/4 + 3rL/8).
    pub fn moments(&self, rho: f64) -> Moments {
        let (r, l) = (self.radius, self.length);
        let mc = rho * PI * r * r * l;
        let mh = rho * 2.0 / 3.0 * PI * r.powi(3);
        let cyl_xx = mc * (3.0 * r * r + l * l) / 12.0;
        let cap_xx = 0.4 * mh * r * r + mh * (l * l / 4.0 + 3.0 * r * l / 8.0);
        let ixx = cyl_xx + 2.0 * cap_xx;
        let izz = mc * r * r / 2.0 + 2.0 * 0.4 * mh * r * r;
        let ic = Matrix3::from_diagonal(&Vector3::new(ixx, ixx, izz));
        Moments::from_inertial(mc + 2.0 * mh, Vector3::zeros(), ic).transformed(&self.pose)
    }

    /// An inscribed mesh (`segments` ≥ 3 around, `segments/4` rings per cap) in the object
    /// frame.
    pub fn mesh(&self, segments: usize) -> TriangleMesh {
        let rings = (segments.min(MAX_SEGMENTS) / 4).max(1);
        let (r, h) = (self.radius, self.length / 2.0);
        let mut profile: Vec<(f64, f64)> = (0..=rings)
            .map(|i| {
                let phi = PI / 2.0 * i as f64 / rings as f64;
                (r * phi.sin(), -h - r * phi.cos())
            })
            .collect();
        profile.extend((0..=rings).map(|i| {
            let phi = PI / 2.0 * i as f64 / rings as f64;
            (r * phi.cos(), h + r * phi.sin())
        }));
        revolve(&profile, segments, &self.pose)
    }
}
