//! Denavit–Hartenberg links (Paul's convention, as the paper) and chains built from a
//! D-H table. The D-H robot file (TOML) is read by `dh_file` (feature `dh-file`).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::chain::{Chain, Joint, JointKind, Limits, LinkBody};
use crate::error::Result;

/// One row of a D-H table (Paul): `A = Rot_z(θ) · Trans_z(d) · Trans_x(a) · Rot_x(α)`,
/// with the joint variable added to θ (revolute) or d (prismatic).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhLink {
    /// Common-normal length a, m.
    pub a: f64,
    /// Offset d along the previous z, m (the offset added to q for a prismatic joint).
    pub d: f64,
    /// Twist α about the new x, rad.
    pub alpha: f64,
    /// Angle θ about the previous z, rad (the offset added to q for a revolute joint).
    pub theta: f64,
    /// The joint kind.
    pub kind: JointKind,
}

impl DhLink {
    /// A revolute link with θ offset 0.
    pub fn revolute(a: f64, d: f64, alpha: f64) -> Self {
        DhLink { a, d, alpha, theta: 0.0, kind: JointKind::Revolute }
    }

    /// A prismatic link with d offset `d`.
    pub fn prismatic(a: f64, d: f64, alpha: f64, theta: f64) -> Self {
        DhLink { a, d, alpha, theta, kind: JointKind::Prismatic }
    }

    /// The link transform A_i(q) from frame i-1 to frame i (Paul's convention).
    pub fn transform(&self, q: f64) -> Isometry3<f64> {
        let (theta, d) = match self.kind {
            JointKind::Revolute => (self.theta + q, self.d),
            JointKind::Prismatic => (self.theta, self.d + q),
        };
        rot_z(theta) * trans(0.0, 0.0, d) * trans(self.a, 0.0, 0.0) * rot_x(self.alpha)
    }

    /// The joint of this link: axis z of frame i-1, motion then the fixed A_i(0).
    pub fn joint(&self, name: impl Into<String>, limits: Option<Limits>) -> Joint {
        Joint {
            name: name.into(),
            kind: self.kind,
            limits,
            before: Isometry3::identity(),
            axis: Vector3::z_axis(),
            after: self.transform(0.0),
        }
    }
}

/// A chain from a D-H table: joint i named `joint{i}`, link i named `link{i}`, no limits,
/// no bodies, no tool offset.
///
/// ```
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// let chain = dh_chain("two-link", &[DhLink::revolute(1.0, 0.0, 0.0), DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
/// let f = Frames::at(&chain, &[0.0, std::f64::consts::FRAC_PI_2]).unwrap();
/// assert!((f.tool_pose().translation.vector - nalgebra::Vector3::new(1.0, 1.0, 0.0)).norm() < 1e-12);
/// ```
pub fn dh_chain(name: &str, links: &[DhLink]) -> Result<Chain> {
    let joints = links.iter().enumerate().map(|(i, l)| l.joint(format!("joint{}", i + 1), None)).collect();
    let mut bodies = vec![LinkBody { name: "base".into(), ..Default::default() }];
    bodies.extend((1..=links.len()).map(|i| LinkBody { name: format!("link{i}"), ..Default::default() }));
    Chain::new(name, joints, bodies, Isometry3::identity())
}

fn rot_z(t: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), t))
}
fn rot_x(t: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), t))
}
fn trans(x: f64, y: f64, z: f64) -> Isometry3<f64> {
    Isometry3::translation(x, y, z)
}
