//! Denavit–Hartenberg links (Paul's convention, as the paper) and the D-H robot file (TOML).
//!
//! The schema is documented in `docs/robot-file.md`.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;

use crate::chain::{Chain, Geometry, Inertial, Joint, JointKind, Limits, LinkBody, Shape};
use crate::error::{KinematicsError, Result};
use crate::robot::Robot;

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
/// assert!((f.tool_pose.translation.vector - nalgebra::Vector3::new(1.0, 1.0, 0.0)).norm() < 1e-12);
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

/// A pose written as `xyz` (m) and `rpy` (rad, URDF order: roll about x, pitch about y, yaw about z, fixed axes).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PoseSpec {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
}

impl PoseSpec {
    fn iso(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(self.xyz[0], self.xyz[1], self.xyz[2]),
            UnitQuaternion::from_euler_angles(self.rpy[0], self.rpy[1], self.rpy[2]),
        )
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotSpec {
    name: String,
    #[serde(default)]
    gravity: Option<[f64; 3]>,
    #[serde(default)]
    weighting: Option<String>,
    #[serde(default)]
    configurations: BTreeMap<String, Vec<f64>>,
    #[serde(default)]
    tool: Option<PoseSpec>,
    #[serde(default)]
    base: Option<PoseSpec>,
    #[serde(rename = "link")]
    links: Vec<LinkSpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkSpec {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    joint: Option<String>,
    #[serde(default = "revolute")]
    kind: JointKind,
    a: f64,
    d: f64,
    alpha: f64,
    #[serde(default)]
    theta: f64,
    #[serde(default)]
    lower: Option<f64>,
    #[serde(default)]
    upper: Option<f64>,
    #[serde(default)]
    inertial: Option<InertialSpec>,
    #[serde(default)]
    objects: Vec<ObjectSpec>,
}

fn revolute() -> JointKind {
    JointKind::Revolute
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct InertialSpec {
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    #[serde(default)]
    inertia: Option<[[f64; 3]; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
enum ObjectSpec {
    Box {
        size: [f64; 3],
        #[serde(flatten)]
        place: Place,
    },
    Cylinder {
        radius: f64,
        length: f64,
        #[serde(flatten)]
        place: Place,
    },
    Sphere {
        radius: f64,
        #[serde(flatten)]
        place: Place,
    },
    Capsule {
        radius: f64,
        length: f64,
        #[serde(flatten)]
        place: Place,
    },
    Mesh {
        file: String,
        #[serde(default)]
        scale: Option<[f64; 3]>,
        #[serde(flatten)]
        place: Place,
    },
    Segment {
        from: [f64; 3],
        to: [f64; 3],
        #[serde(flatten)]
        place: Place,
    },
    Polyline {
        points: Vec<[f64; 3]>,
        #[serde(flatten)]
        place: Place,
    },
    Triangles {
        vertices: Vec<[f64; 3]>,
        triangles: Vec<[usize; 3]>,
        #[serde(flatten)]
        place: Place,
    },
    Points {
        points: Vec<[f64; 3]>,
        #[serde(default)]
        weights: Option<Vec<f64>>,
        #[serde(flatten)]
        place: Place,
    },
}

#[derive(Debug, Default, Deserialize)]
struct Place {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
    #[serde(default)]
    density: Option<f64>,
}

fn p3(v: &[f64; 3]) -> Point3<f64> {
    Point3::new(v[0], v[1], v[2])
}

impl ObjectSpec {
    fn into_shape(self, dir: &Path) -> Shape {
        let (geometry, place) = match self {
            ObjectSpec::Box { size, place } => (Geometry::Box { size: size.into() }, place),
            ObjectSpec::Cylinder { radius, length, place } => (Geometry::Cylinder { radius, length }, place),
            ObjectSpec::Sphere { radius, place } => (Geometry::Sphere { radius }, place),
            ObjectSpec::Capsule { radius, length, place } => (Geometry::Capsule { radius, length }, place),
            ObjectSpec::Mesh { file, scale, place } => (
                Geometry::Mesh {
                    path: dir.join(&file),
                    uri: file,
                    scale: scale.map(Vector3::from).unwrap_or_else(|| Vector3::repeat(1.0)),
                },
                place,
            ),
            ObjectSpec::Segment { from, to, place } => {
                (Geometry::Polyline { points: vec![p3(&from), p3(&to)] }, place)
            }
            ObjectSpec::Polyline { points, place } => {
                (Geometry::Polyline { points: points.iter().map(p3).collect() }, place)
            }
            ObjectSpec::Triangles { vertices, triangles, place } => {
                (Geometry::Triangles { vertices: vertices.iter().map(p3).collect(), triangles }, place)
            }
            ObjectSpec::Points { points, weights, place } => {
                let weights = weights.unwrap_or_else(|| vec![1.0; points.len()]);
                (Geometry::Points { points: points.iter().map(p3).collect(), weights }, place)
            }
        };
        let pose = PoseSpec { xyz: place.xyz, rpy: place.rpy }.iso();
        Shape { pose, geometry, density: place.density }
    }
}

/// Reads a D-H robot file (TOML); mesh paths are resolved relative to its folder.
pub fn load_dh_file(path: &Path) -> Result<Robot> {
    let text = std::fs::read_to_string(path)
        .map_err(|source| KinematicsError::Io { path: path.to_path_buf(), source })?;
    parse_dh_robot(&text, path)
}

/// Parses the text of a D-H robot file; `path` names it in errors and anchors relative mesh paths.
pub fn parse_dh_robot(text: &str, path: &Path) -> Result<Robot> {
    let bad = |message: String| KinematicsError::RobotFile { path: path.to_path_buf(), message };
    let spec: RobotSpec =
        toml::from_str(text).map_err(|e| bad(e.to_string().trim_end().replace('\n', " ")))?;
    if spec.links.is_empty() {
        return Err(bad("the robot has no [[link]]".into()));
    }
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut joints = Vec::with_capacity(spec.links.len());
    let mut bodies = vec![LinkBody { name: "base".into(), ..Default::default() }];
    for (i, l) in spec.links.into_iter().enumerate() {
        let k = i + 1;
        let link_name = l.name.clone().unwrap_or_else(|| format!("link{k}"));
        let joint_name = l.joint.clone().unwrap_or_else(|| format!("joint{k}"));
        let invalid = |item: &'static str, name: &str, message: String| KinematicsError::InvalidParameter {
            path: path.to_path_buf(),
            item,
            name: name.to_string(),
            message,
        };
        for (what, v) in [("a", l.a), ("d", l.d), ("alpha", l.alpha), ("theta", l.theta)] {
            if !v.is_finite() {
                return Err(invalid("link", &link_name, format!("{what} = {v} is not finite")));
            }
        }
        let limits = match (l.lower, l.upper) {
            (None, None) => None,
            (Some(lower), Some(upper)) => Some(Limits { lower, upper }),
            _ => return Err(invalid("joint", &joint_name, "give both lower and upper, or neither".into())),
        };
        let dh = DhLink { a: l.a, d: l.d, alpha: l.alpha, theta: l.theta, kind: l.kind };
        joints.push(dh.joint(joint_name, limits));
        let mut body = LinkBody { name: link_name, ..Default::default() };
        if let Some(inertial) = l.inertial {
            let inertia =
                inertial.inertia.map(|m| Matrix3::from_fn(|r, c| m[r][c])).unwrap_or_else(Matrix3::zeros);
            if (inertia - inertia.transpose()).norm() > 1e-9 * (1.0 + inertia.norm()) {
                return Err(invalid("link", &body.name, "inertia is not symmetric".into()));
            }
            body.inertials.push((
                Isometry3::identity(),
                Inertial { mass: inertial.mass, com: inertial.com.into(), inertia_com: inertia },
            ));
        }
        body.objects = l.objects.into_iter().map(|o| o.into_shape(&dir)).collect();
        bodies.push(body);
    }
    let tool = spec.tool.map(|t| t.iso()).unwrap_or_else(Isometry3::identity);
    let mut chain = Chain::new(spec.name, joints, bodies, tool).map_err(|e| relocate(e, path))?;
    if let Some(b) = spec.base {
        chain.base = b.iso();
    }
    chain.validate(path)?;
    let gravity = spec.gravity.map(Vector3::from).unwrap_or_else(|| Vector3::new(0.0, 0.0, -9.81));
    if !gravity.iter().all(|v| v.is_finite()) {
        return Err(bad(format!("gravity {gravity:?} is not finite")));
    }
    let robot = Robot {
        chain,
        gravity,
        configurations: spec.configurations,
        source: path.to_path_buf(),
        weighting: spec.weighting,
    };
    for (name, q) in &robot.configurations {
        robot.chain.check_q(q).map_err(|e| bad(format!("configuration '{name}': {e}")))?;
    }
    Ok(robot)
}

/// Puts the file's path into an error raised by code that did not know it.
fn relocate(e: KinematicsError, path: &Path) -> KinematicsError {
    match e {
        KinematicsError::InvalidParameter { item, name, message, .. } => {
            KinematicsError::InvalidParameter { path: path.to_path_buf(), item, name, message }
        }
        other => other,
    }
}
