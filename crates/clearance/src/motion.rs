//! A joint's failure motion and the rigid map it applies to the links outboard of it:
//! q_i(t) = q_i + t·q̃_i, t ∈ [0, 1], the healthy joints held. A revolute joint turns links
//! i..n about its fixed axis (z_{i−1} through o_{i−1}, base frame) by t·q̃_i; a prismatic
//! joint slides them along it by t·q̃_i. As parry's `NonlinearRigidMotion` of each link (a
//! rotation about a local centre on the axis, angular velocity q̃_i ẑ), in closed form.

use faultline_kinematics::{Axis, JointKind};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use parry3d_f64::query::NonlinearRigidMotion;

/// The failure motion of one joint: its kind, its axis (base frame) and the error q̃_i (rad or m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailureMotion {
    /// Revolute (a turn about the axis) or prismatic (a slide along it).
    pub kind: JointKind,
    /// The joint's axis at the start configuration, base frame.
    pub axis: Axis,
    /// q̃_i, rad or m: the motion's full extent (t = 1).
    pub q_error: f64,
}

impl FailureMotion {
    /// The rigid map of the base frame at fraction `t` of the motion (applied to a link's
    /// pose at t = 0 it gives the pose at t).
    pub fn at(&self, t: f64) -> Isometry3<f64> {
        let amount = t * self.q_error;
        let d = self.axis.direction;
        match self.kind {
            JointKind::Revolute => {
                let rot = UnitQuaternion::from_axis_angle(&d, amount);
                let p = self.axis.point.coords;
                Isometry3::from_parts(Translation3::from(p - rot * p), rot)
            }
            JointKind::Prismatic => {
                Isometry3::from_parts(Translation3::from(d.into_inner() * amount), UnitQuaternion::identity())
            }
        }
    }

    /// The largest speed (m per unit t) of a point at distance `reach` (m) from the axis
    /// (revolute) — a Lipschitz constant of any distance to that point along the motion.
    pub fn speed(&self, reach: f64) -> f64 {
        match self.kind {
            JointKind::Revolute => self.q_error.abs() * reach,
            JointKind::Prismatic => self.q_error.abs(),
        }
    }

    /// Distance (m) of `point` (base frame) from the axis line.
    pub fn distance_from_axis(&self, point: &Point3<f64>) -> f64 {
        let v = point - self.axis.point;
        (v - self.axis.direction.into_inner() * v.dot(&self.axis.direction)).norm()
    }

    /// The same motion of a body whose pose at t = 0 is `start`, as parry's nonlinear rigid
    /// motion (rotation about the axis point seen in the body's frame).
    pub fn nonlinear(&self, start: &Isometry3<f64>) -> NonlinearRigidMotion {
        let d = self.axis.direction.into_inner() * self.q_error;
        match self.kind {
            JointKind::Revolute => NonlinearRigidMotion::new(
                *start,
                start.inverse() * self.axis.point,
                nalgebra::Vector3::zeros(),
                d,
            ),
            JointKind::Prismatic => {
                NonlinearRigidMotion::new(*start, Point3::origin(), d, nalgebra::Vector3::zeros())
            }
        }
    }
}
