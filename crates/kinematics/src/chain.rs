//! The constant model of a serial chain: joints, link placements and the bodies rigidly
//! attached to each link. Flat arrays indexed by joint; nothing here changes with q.

use std::path::PathBuf;

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, UnitVector3, Vector3};

use crate::error::{Item, KinematicsError, ParameterProblem, Result};
pub use crate::joint_kind::{JointKind, Limits};
use crate::notice::Notice;

/// One joint of the chain.
///
/// The pose of link frame k in the base frame is
/// `T_k = T_{k-1} · before_k · motion(axis_k, q_k) · after_k`, with `T_0` the base pose.
/// For a D-H link (Paul): `before = I`, `axis = z`, `after = Rz(θ) Tz(d) Tx(a) Rx(α)`
/// (θ, d the offsets); for a URDF joint: `before = origin`, `after = I`.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's name (URDF joint name, or the D-H file's name for it).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Travel limits, if any (`None` for a continuous joint).
    pub limits: Option<Limits>,
    /// Fixed transform from link frame k-1 to the joint frame.
    pub before: Isometry3<f64>,
    /// The joint axis, a unit vector in the joint frame.
    pub axis: UnitVector3<f64>,
    /// Fixed transform from the moved joint frame to link frame k.
    pub after: Isometry3<f64>,
}

/// A body's physical inertial: mass (kg), centre of mass (m) and inertia about the centre
/// of mass (kg·m²), both in the frame of the body that holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass, m, in the holding frame.
    pub com: Vector3<f64>,
    /// Inertia tensor about the centre of mass, kg·m², in the holding frame's axes.
    pub inertia_com: Matrix3<f64>,
}

/// A geometric shape, in the frame given by its [`Shape`]'s pose.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// A mesh file (STL, OBJ, DAE), already resolved to a path, with a per-axis scale.
    Mesh {
        /// The resolved file.
        path: PathBuf,
        /// The URI as written in the robot file.
        uri: String,
        /// Scale applied to the vertices.
        scale: Vector3<f64>,
    },
    /// A box with edge lengths `size` (m), centred on the shape frame.
    Box {
        /// Edge lengths along x, y, z, m.
        size: Vector3<f64>,
    },
    /// A cylinder along the shape frame's z axis, centred on its origin.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length along z, m.
        length: f64,
    },
    /// A sphere centred on the shape frame's origin.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// A capsule along z: a cylinder of `length` with hemispherical caps of `radius`.
    Capsule {
        /// Radius, m.
        radius: f64,
        /// Length of the cylindrical part along z, m.
        length: f64,
    },
    /// A solid ellipsoid centred on the shape frame's origin, its semi-axes along x, y, z.
    Ellipsoid {
        /// Semi-axes (radii) along x, y, z, m.
        radii: Vector3<f64>,
    },
    /// A polyline (curve) through the points, m; weighting per metre.
    Polyline {
        /// Vertices, m.
        points: Vec<Point3<f64>>,
    },
    /// A surface made of triangles (vertex indices into `vertices`); weighting per m².
    Triangles {
        /// Vertices, m.
        vertices: Vec<Point3<f64>>,
        /// Triangles as vertex indices.
        triangles: Vec<[usize; 3]>,
    },
    /// Weighted points (each weight is a plain number, the point's share of m).
    Points {
        /// Positions, m.
        points: Vec<Point3<f64>>,
        /// One weight per point.
        weights: Vec<f64>,
    },
}

/// A shape placed in a link frame, with an optional constant weighting ρ.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// Pose of the shape's own frame in the holding link frame.
    pub pose: Isometry3<f64>,
    /// The geometry.
    pub geometry: Geometry,
    /// Constant weighting ρ (per m, m², m³ as the geometry is a curve, surface or solid);
    /// `None` means the robot's default (1).
    pub density: Option<f64>,
}

/// Everything rigidly attached to one link of the chain: its physical inertials and its
/// shapes, each already placed in the chain link frame (fixed children merged in).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LinkBody {
    /// The link's name (the chain link; merged links are listed in `merged`).
    pub name: String,
    /// Names of the links merged into this one (fixed joints, held side branches).
    pub merged: Vec<String>,
    /// Physical inertials, each with its frame's pose in the chain link frame.
    pub inertials: Vec<(Isometry3<f64>, Inertial)>,
    /// Collision geometry, in the chain link frame.
    pub collision: Vec<Shape>,
    /// Visual geometry, in the chain link frame.
    pub visual: Vec<Shape>,
    /// Interest objects named explicitly by the robot file (D-H `[[link.objects]]`).
    pub objects: Vec<Shape>,
}

/// A serial chain of n joints: the constant model (Pinocchio's `Model`).
///
/// Joints and links are numbered 1..n in docs and output; the arrays here are indexed
/// from 0, so `joints[i-1]` is joint i and `bodies[k]` is link k (`bodies[0]` the base).
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    /// The robot's name.
    pub name: String,
    /// Pose of frame 0 in the world frame (identity unless the base is moved).
    pub base: Isometry3<f64>,
    /// The joints, base to tip.
    pub joints: Vec<Joint>,
    /// Bodies rigidly attached to links 0..=n (index 0 is the base link).
    pub bodies: Vec<LinkBody>,
    /// Fixed transform from link frame n to the tool (end) frame.
    pub tool: Isometry3<f64>,
    /// Notices produced while building (merged side branches, ...), for the user.
    pub notices: Vec<Notice>,
}

impl Chain {
    /// Builds a chain from its joints and bodies (`bodies.len() == joints.len() + 1`),
    /// checking every parameter is finite and every axis is a unit vector.
    pub fn new(
        name: impl Into<String>,
        joints: Vec<Joint>,
        bodies: Vec<LinkBody>,
        tool: Isometry3<f64>,
    ) -> Result<Self> {
        let chain = Chain {
            name: name.into(),
            base: Isometry3::identity(),
            joints,
            bodies,
            tool,
            notices: Vec::new(),
        };
        chain.validate(&PathBuf::new())?;
        Ok(chain)
    }

    /// Checks the model: finite parameters, unit axes, ordered limits, one body per link.
    pub fn validate(&self, path: &std::path::Path) -> Result<()> {
        let bad = |item: Item, name: &str, problem: ParameterProblem| KinematicsError::InvalidParameter {
            path: path.to_path_buf(),
            item,
            name: name.to_string(),
            problem,
        };
        if self.bodies.len() != self.joints.len() + 1 {
            return Err(bad(
                Item::Link,
                &self.name,
                ParameterProblem::BodyCount { bodies: self.bodies.len(), joints: self.joints.len() },
            ));
        }
        if self.joints.len() > MAX_JOINTS {
            return Err(bad(
                Item::Link,
                &self.name,
                ParameterProblem::TooManyJoints { joints: self.joints.len(), limit: MAX_JOINTS },
            ));
        }
        let mut seen = std::collections::HashSet::new();
        for j in &self.joints {
            if !seen.insert(j.name.as_str()) {
                return Err(bad(Item::Joint, &j.name, ParameterProblem::DuplicateName));
            }
        }
        let mut seen = std::collections::HashSet::new();
        for b in &self.bodies {
            if !seen.insert(b.name.as_str()) {
                return Err(bad(Item::Link, &b.name, ParameterProblem::DuplicateName));
            }
        }
        for j in &self.joints {
            if !iso_finite(&j.before) || !iso_finite(&j.after) {
                return Err(bad(Item::Joint, &j.name, ParameterProblem::PlacementNotFinite));
            }
            for t in [&j.before, &j.after] {
                if let Some(&v) = t.translation.vector.iter().find(|v| v.abs() > MAX_LENGTH) {
                    return Err(bad(
                        Item::Joint,
                        &j.name,
                        ParameterProblem::TooLarge { value: v, limit: MAX_LENGTH },
                    ));
                }
            }
            let a = j.axis.into_inner();
            if !a.iter().all(|v| v.is_finite()) || (a.norm() - 1.0).abs() > 1e-9 {
                return Err(bad(Item::Joint, &j.name, ParameterProblem::AxisNotUnit));
            }
            if let Some(l) = j.limits {
                if !l.lower.is_finite() || !l.upper.is_finite() || l.lower > l.upper {
                    return Err(bad(
                        Item::Joint,
                        &j.name,
                        ParameterProblem::LimitsInvalid { lower: l.lower, upper: l.upper },
                    ));
                }
            }
        }
        if !iso_finite(&self.tool) || !iso_finite(&self.base) {
            return Err(bad(Item::Link, &self.name, ParameterProblem::ToolOrBaseNotFinite));
        }
        for b in &self.bodies {
            for (pose, i) in &b.inertials {
                let ok = iso_finite(pose)
                    && i.mass.is_finite()
                    && i.mass >= 0.0
                    && i.com.iter().all(|v| v.is_finite())
                    && i.inertia_com.iter().all(|v| v.is_finite());
                if !ok {
                    return Err(bad(Item::Link, &b.name, ParameterProblem::InertialInvalid));
                }
                if i.mass > MAX_MASS || i.com.amax() > MAX_LENGTH {
                    let value = if i.mass > MAX_MASS { i.mass } else { i.com.amax() };
                    let limit = if i.mass > MAX_MASS { MAX_MASS } else { MAX_LENGTH };
                    return Err(bad(Item::Link, &b.name, ParameterProblem::TooLarge { value, limit }));
                }
                if let Some(principal) = unphysical_inertia(&i.inertia_com) {
                    return Err(bad(Item::Link, &b.name, ParameterProblem::InertiaNotPhysical { principal }));
                }
            }
            for (k, s) in b.objects.iter().enumerate() {
                if let Some(field) = non_finite_field(&s.geometry) {
                    return Err(bad(
                        Item::Link,
                        &b.name,
                        ParameterProblem::ObjectNotFinite { object: k + 1, field },
                    ));
                }
            }
            for s in b.objects.iter().chain(&b.collision).chain(&b.visual) {
                if let Some(d) = s.density {
                    if !d.is_finite() || d < 0.0 {
                        return Err(bad(
                            Item::Link,
                            &b.name,
                            ParameterProblem::DensityInvalid { density: d },
                        ));
                    }
                }
                if let Some(&v) = s.pose.translation.vector.iter().find(|v| v.abs() > MAX_LENGTH) {
                    return Err(bad(
                        Item::Link,
                        &b.name,
                        ParameterProblem::TooLarge { value: v, limit: MAX_LENGTH },
                    ));
                }
            }
        }
        Ok(())
    }

    /// Number of joints n (the degrees of freedom).
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// A length bounding every frame's distance from the world origin, m: the base's, every
    /// joint's and the tool's fixed translations summed, plus each prismatic joint's largest
    /// |limit| (nothing for a prismatic joint without limits). Positions of this chain are
    /// resolved by f64 no finer than ε times it ([`Chain::position_resolution`]).
    ///
    /// ```
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("planar", &[DhLink::revolute(1000.0, 0.0, 0.0); 3]).unwrap();
    /// assert_eq!(chain.length_scale(), 3000.0);
    /// ```
    pub fn length_scale(&self) -> f64 {
        self.base.translation.vector.norm()
            + self.tool.translation.vector.norm()
            + self
                .joints
                .iter()
                .map(|j| {
                    let travel = match (j.kind, j.limits) {
                        (JointKind::Revolute, _) => 0.0,
                        (JointKind::Prismatic, Some(l)) => l.lower.abs().max(l.upper.abs()),
                        (JointKind::Prismatic, None) => 0.0,
                    };
                    j.before.translation.vector.norm() + j.after.translation.vector.norm() + travel
                })
                .sum::<f64>()
    }

    /// The smallest position error this chain's forward kinematics can resolve, m:
    /// 64 ε × [`Chain::length_scale`] (1.4·10⁻¹⁴ m for a 1 m arm, 1.4·10⁻¹¹ m for 1 km).
    /// Iterative solvers never ask for a task error below it (an absolute tolerance of
    /// 10⁻¹² m cannot be met by a 100 km arm, whose coordinates are spaced 10⁻¹¹ m apart).
    pub fn position_resolution(&self) -> f64 {
        64.0 * f64::EPSILON * self.length_scale()
    }

    /// Names of links 1..=n (index 0 of the result is link 1).
    pub fn link_names(&self) -> impl Iterator<Item = &str> {
        self.bodies.iter().skip(1).map(|b| b.name.as_str())
    }

    /// The same chain with frame 0 placed at `base` in the world frame.
    pub fn with_base(mut self, base: Isometry3<f64>) -> Self {
        self.base = base;
        self
    }

    /// Checks that q has n finite entries; the error names the first bad joint.
    pub fn check_q(&self, q: &[f64]) -> Result<()> {
        if q.len() != self.dof() {
            return Err(KinematicsError::WrongLength { expected: self.dof(), got: q.len() });
        }
        for (i, (&v, j)) in q.iter().zip(&self.joints).enumerate() {
            if !v.is_finite() {
                return Err(KinematicsError::NonFinite { joint: i + 1, name: j.name.clone(), value: v });
            }
            if v.abs() > MAX_LENGTH {
                return Err(KinematicsError::ValueTooLarge {
                    joint: i + 1,
                    name: j.name.clone(),
                    value: v,
                    limit: MAX_LENGTH,
                });
            }
        }
        Ok(())
    }

    /// Whether every joint of q lies within its limits.
    pub fn within_limits(&self, q: &[f64]) -> bool {
        q.iter().zip(&self.joints).all(|(&v, j)| j.limits.is_none_or(|l| l.contains(v)))
    }

    /// q with each joint clamped into its limits.
    pub fn clamp_to_limits(&self, q: &mut [f64]) {
        for (v, j) in q.iter_mut().zip(&self.joints) {
            if let Some(l) = j.limits {
                *v = l.clamp(*v);
            }
        }
    }
}

/// The rigid motion of a joint of `kind` about/along unit `axis` by `q`.
pub fn joint_motion(kind: JointKind, axis: &UnitVector3<f64>, q: f64) -> Isometry3<f64> {
    match kind {
        JointKind::Revolute => {
            Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(axis, q))
        }
        JointKind::Prismatic => {
            Isometry3::from_parts(Translation3::from(axis.into_inner() * q), UnitQuaternion::identity())
        }
    }
}

/// The field of a geometry that holds a NaN or infinite number, if any.
fn non_finite_field(g: &Geometry) -> Option<&'static str> {
    let pts = |p: &[Point3<f64>]| p.iter().all(|p| p.iter().all(|v| v.is_finite()));
    let bad = match g {
        Geometry::Mesh { scale, .. } => (!scale.iter().all(|v| v.is_finite())).then_some("scale"),
        Geometry::Box { size } => (!size.iter().all(|v| v.is_finite())).then_some("size"),
        Geometry::Cylinder { radius, length } | Geometry::Capsule { radius, length } => {
            if !radius.is_finite() {
                Some("radius")
            } else {
                (!length.is_finite()).then_some("length")
            }
        }
        Geometry::Sphere { radius } => (!radius.is_finite()).then_some("radius"),
        Geometry::Ellipsoid { radii } => (!radii.iter().all(|v| v.is_finite())).then_some("radii"),
        Geometry::Polyline { points } => (!pts(points)).then_some("points (from/to)"),
        Geometry::Triangles { vertices, .. } => (!pts(vertices)).then_some("vertices"),
        Geometry::Points { points, weights } => {
            if !pts(points) {
                Some("points")
            } else {
                (!weights.iter().all(|v| v.is_finite())).then_some("weights")
            }
        }
    };
    bad
}

/// The largest length a chain accepts (m): joint placements, centres of mass and shape
/// poses beyond it are a typed error, so that squares and sums of them stay finite.
pub const MAX_LENGTH: f64 = 1e6;

/// The most joints a chain accepts.
pub const MAX_JOINTS: usize = 100_000;

/// The largest link mass a chain accepts (kg).
pub const MAX_MASS: f64 = 1e9;

/// The principal moments of an inertia tensor about the centre of mass if it is not a
/// physical one: not symmetric (to 1e-9 of its size), a principal moment below zero, or one
/// larger than the sum of the other two (the triangle inequality every rigid body meets),
/// each beyond 1e-9 of the largest.
fn unphysical_inertia(i: &nalgebra::Matrix3<f64>) -> Option<[f64; 3]> {
    let scale = i.amax();
    if scale == 0.0 {
        return None;
    }
    let tol = 1e-9 * scale;
    let sym = (i - i.transpose()).amax() <= tol;
    let e = nalgebra::SymmetricEigen::new((i + i.transpose()) / 2.0).eigenvalues;
    let p = [e[0], e[1], e[2]];
    let triangle = (0..3).all(|k| p[k] <= p[(k + 1) % 3] + p[(k + 2) % 3] + tol);
    let non_negative = p.iter().all(|&v| v >= -tol);
    (!(sym && triangle && non_negative) || scale > MAX_MASS * MAX_LENGTH * MAX_LENGTH).then_some(p)
}

fn iso_finite(t: &Isometry3<f64>) -> bool {
    t.translation.vector.iter().all(|v| v.is_finite()) && t.rotation.coords.iter().all(|v| v.is_finite())
}
