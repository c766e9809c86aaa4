//! The URDF text read with urdf-rs into a checked tree: links and joints indexed by name
//! and by parent/child, every structural rule (one root, no cycles, no duplicate names,
//! mimic joints that name a joint and do not loop) and every number (finite origins,
//! axes that can be normalized, ordered limits, finite inertials and shapes) checked once,
//! so that building the chain can rely on them.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{UnitVector3, Vector3};

use super::scan::{geometry_problem, xml_shape};
use crate::chain::{JointKind, Limits};
use crate::error::{Element, Item, KinematicsError, LinkRole, ParameterProblem, Result, UrdfProblem};

/// Nesting depth beyond which the XML is rejected before parsing (the parser recurses).
const MAX_DEPTH: usize = 256;

/// How a URDF joint moves, as far as the chain is concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Motion {
    Fixed,
    Movable(JointKind),
    /// floating, planar, spherical: no chain joint.
    Unsupported(&'static str),
}

/// A checked URDF tree, indexed.
pub(super) struct Urdf<'p> {
    pub(super) path: &'p Path,
    pub(super) robot: urdf_rs::Robot,
    /// Link name → index into `robot.links`.
    pub(super) link_index: HashMap<String, usize>,
    /// Per link: the joint (index into `robot.joints`) whose child it is.
    pub(super) parent_joint: Vec<Option<usize>>,
    /// Per link: joints (indices) whose parent it is, in file order.
    pub(super) child_joints: Vec<Vec<usize>>,
    /// Per joint: parent and child link indices.
    pub(super) ends: Vec<(usize, usize)>,
}

impl<'p> Urdf<'p> {
    pub(super) fn parse(text: &str, path: &'p Path) -> Result<Self> {
        let bad = |problem: UrdfProblem| KinematicsError::Urdf { path: path.to_path_buf(), problem };
        let body = text.trim_start_matches('\u{feff}').trim_start();
        match body.chars().next() {
            None => return Err(bad(UrdfProblem::Empty)),
            Some(c) if c != '<' => return Err(bad(UrdfProblem::NotXml { first: c })),
            _ => {}
        }
        let shape = xml_shape(text);
        if shape.max_depth > MAX_DEPTH {
            return Err(bad(UrdfProblem::TooDeep { max: MAX_DEPTH }));
        }
        if let Some(root) = shape.root.filter(|r| r != "robot") {
            return Err(bad(UrdfProblem::RootNotRobot { root: crate::error::one_line(&root) }));
        }
        if shape.open_at_end > 0 {
            return Err(bad(UrdfProblem::Truncated { open: shape.open_at_end }));
        }
        // urdf-rs's XML reader panics on some inputs (a namespace prefix bound to nothing,
        // `xmlns:xmlns`): caught quietly, a typed error.
        let owned = text.to_string();
        let robot = crate::guard::quietly(move || urdf_rs::read_from_string(&owned))
            .map_err(|_| KinematicsError::UrdfReaderPanicked { path: path.to_path_buf() })?
            .map_err(|source| match geometry_problem(text) {
                // urdf-rs's message for these names no link ("Expected token …", "missing field")
                Some(problem) => bad(problem),
                None => KinematicsError::UrdfXml { path: path.to_path_buf(), source },
            })?;
        if robot.links.is_empty() {
            return Err(bad(UrdfProblem::NoLinks));
        }
        let mut link_index = HashMap::with_capacity(robot.links.len());
        for (i, l) in robot.links.iter().enumerate() {
            if link_index.insert(l.name.clone(), i).is_some() {
                return Err(bad(UrdfProblem::DuplicateLink { link: l.name.clone() }));
            }
        }
        let mut joint_names = HashMap::with_capacity(robot.joints.len());
        for j in &robot.joints {
            if joint_names.insert(j.name.as_str(), ()).is_some() {
                return Err(bad(UrdfProblem::DuplicateJoint { joint: j.name.clone() }));
            }
        }
        // Mimic joints: each names another existing joint, and following them never loops
        // (each joint visited once: 0 unseen, 1 on the current path, 2 known to end).
        let index: HashMap<&str, usize> =
            robot.joints.iter().enumerate().map(|(i, j)| (j.name.as_str(), i)).collect();
        let mut target = vec![None; robot.joints.len()];
        for (ji, j) in robot.joints.iter().enumerate() {
            let Some(m) = &j.mimic else { continue };
            if m.joint == j.name {
                return Err(bad(UrdfProblem::MimicSelf { joint: j.name.clone() }));
            }
            match index.get(m.joint.as_str()) {
                Some(&t) => target[ji] = Some(t),
                None => {
                    return Err(bad(UrdfProblem::MimicMissing {
                        joint: j.name.clone(),
                        mimicked: m.joint.clone(),
                    }))
                }
            }
        }
        let mut state = vec![0u8; robot.joints.len()];
        for start in 0..robot.joints.len() {
            let mut path = Vec::new();
            let mut cur = Some(start);
            while let Some(k) = cur {
                match state[k] {
                    2 => break,
                    1 => return Err(bad(UrdfProblem::MimicCycle { joint: robot.joints[k].name.clone() })),
                    _ => {
                        state[k] = 1;
                        path.push(k);
                        cur = target[k];
                    }
                }
            }
            for k in path {
                state[k] = 2;
            }
        }
        let n_links = robot.links.len();
        let mut parent_joint: Vec<Option<usize>> = vec![None; n_links];
        let mut child_joints = vec![Vec::new(); n_links];
        let mut ends = Vec::with_capacity(robot.joints.len());
        for (ji, j) in robot.joints.iter().enumerate() {
            let find = |role: LinkRole, name: &str| {
                link_index.get(name).copied().ok_or_else(|| {
                    bad(UrdfProblem::MissingLink { joint: j.name.clone(), role, link: name.to_string() })
                })
            };
            let p = find(LinkRole::Parent, &j.parent.link)?;
            let c = find(LinkRole::Child, &j.child.link)?;
            if p == c {
                return Err(bad(UrdfProblem::SelfLoop {
                    joint: j.name.clone(),
                    link: j.parent.link.clone(),
                }));
            }
            if let Some(other) = parent_joint[c] {
                return Err(bad(UrdfProblem::TwoParents {
                    link: j.child.link.clone(),
                    first: robot.joints[other].name.clone(),
                    second: j.name.clone(),
                }));
            }
            parent_joint[c] = Some(ji);
            child_joints[p].push(ji);
            ends.push((p, c));
        }
        let urdf = Urdf { path, robot, link_index, parent_joint, child_joints, ends };
        let roots = urdf.roots();
        if roots.is_empty() {
            return Err(bad(UrdfProblem::NoRoot));
        }
        // Every link must be reachable from a root; otherwise it lies on a cycle.
        let mut reached = vec![false; n_links];
        for &r in &roots {
            for l in urdf.subtree(r) {
                reached[l] = true;
            }
        }
        let cyclic: Vec<String> =
            (0..n_links).filter(|&l| !reached[l]).map(|l| urdf.name(l).to_string()).collect();
        if !cyclic.is_empty() {
            return Err(bad(UrdfProblem::Cycle { links: cyclic }));
        }
        urdf.check_numbers()?;
        Ok(urdf)
    }

    pub(super) fn name(&self, link: usize) -> &str {
        &self.robot.links[link].name
    }

    pub(super) fn roots(&self) -> Vec<usize> {
        (0..self.robot.links.len()).filter(|&l| self.parent_joint[l].is_none()).collect()
    }

    /// The links of the subtree at `root`, depth first (root first, children in file order).
    pub(super) fn subtree(&self, root: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            out.push(l);
            stack.extend(self.child_joints[l].iter().rev().map(|&j| self.ends[j].1));
        }
        out
    }

    pub(super) fn all_link_names(&self) -> String {
        self.robot.links.iter().map(|l| l.name.as_str()).collect::<Vec<_>>().join(", ")
    }

    pub(super) fn motion(&self, joint: usize) -> Motion {
        use urdf_rs::JointType as T;
        match self.robot.joints[joint].joint_type {
            T::Fixed => Motion::Fixed,
            T::Revolute | T::Continuous => Motion::Movable(JointKind::Revolute),
            T::Prismatic => Motion::Movable(JointKind::Prismatic),
            T::Floating => Motion::Unsupported("floating"),
            T::Planar => Motion::Unsupported("planar"),
            T::Spherical => Motion::Unsupported("spherical"),
        }
    }

    pub(super) fn invalid(&self, item: Item, name: &str, problem: ParameterProblem) -> KinematicsError {
        KinematicsError::InvalidParameter {
            path: self.path.to_path_buf(),
            item,
            name: name.to_string(),
            problem,
        }
    }

    /// Finite origins, unit-able axes, ordered limits, finite inertials and shapes, everywhere.
    pub(super) fn check_numbers(&self) -> Result<()> {
        for (ji, j) in self.robot.joints.iter().enumerate() {
            check_pose(&j.origin, Element::Joint).map_err(|p| self.invalid(Item::Joint, &j.name, p))?;
            if let Motion::Movable(_) = self.motion(ji) {
                self.axis(ji)?;
                self.limits(ji)?;
            }
            if let Some(m) = &j.mimic {
                for (attribute, v) in [("multiplier", m.multiplier), ("offset", m.offset)] {
                    if v.is_some_and(|v| !v.is_finite()) {
                        return Err(self.invalid(
                            Item::Joint,
                            &j.name,
                            ParameterProblem::MimicNotFinite { attribute },
                        ));
                    }
                }
            }
        }
        for l in &self.robot.links {
            let bad = |p: ParameterProblem| self.invalid(Item::Link, &l.name, p);
            let i = &l.inertial;
            check_pose(&i.origin, Element::Inertial).map_err(bad)?;
            let t = &i.inertia;
            if ![i.mass.value, t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz].iter().all(|v| v.is_finite()) {
                return Err(bad(ParameterProblem::InertialNotFinite));
            }
            if i.mass.value < 0.0 {
                return Err(bad(ParameterProblem::NegativeMass { mass: i.mass.value }));
            }
            for (what, origin, g) in l
                .collision
                .iter()
                .map(|c| (Element::Collision, &c.origin, &c.geometry))
                .chain(l.visual.iter().map(|v| (Element::Visual, &v.origin, &v.geometry)))
            {
                check_pose(origin, what).map_err(bad)?;
                check_geometry(g, what).map_err(bad)?;
            }
        }
        Ok(())
    }

    /// The unit axis of a movable joint.
    pub(super) fn axis(&self, joint: usize) -> Result<UnitVector3<f64>> {
        let j = &self.robot.joints[joint];
        let a = Vector3::from(j.axis.xyz.0);
        // Scaled by the largest entry first, so that huge axes do not overflow.
        let largest = a.amax();
        if !largest.is_finite() || largest < 1e-12 {
            return Err(self.invalid(
                Item::Joint,
                &j.name,
                ParameterProblem::AxisZero { axis: j.axis.xyz.0 },
            ));
        }
        Ok(UnitVector3::new_normalize(a / largest))
    }

    /// The limits of a movable joint (`None` for continuous or unbounded).
    pub(super) fn limits(&self, joint: usize) -> Result<Option<Limits>> {
        let j = &self.robot.joints[joint];
        if j.joint_type == urdf_rs::JointType::Continuous {
            return Ok(None);
        }
        let (lower, upper) = (j.limit.lower, j.limit.upper);
        let bad = |p: ParameterProblem| self.invalid(Item::Joint, &j.name, p);
        if lower.is_nan() || upper.is_nan() {
            return Err(bad(ParameterProblem::LimitNotANumber { lower, upper }));
        }
        if lower > upper {
            return Err(bad(ParameterProblem::LimitReversed { lower, upper }));
        }
        match (lower.is_finite(), upper.is_finite()) {
            (true, true) => Ok(Some(Limits { lower, upper })),
            (false, false) => Ok(None),
            _ => Err(bad(ParameterProblem::LimitOneSided { lower, upper })),
        }
    }
}

/// Checks an `<origin>` of `element`.
fn check_pose(p: &urdf_rs::Pose, element: Element) -> std::result::Result<(), ParameterProblem> {
    if p.xyz.iter().chain(p.rpy.iter()).all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(ParameterProblem::OriginNotFinite { element, xyz: p.xyz.0, rpy: p.rpy.0 })
    }
}

/// Checks the sizes of a geometry of `element` (`<collision>` or `<visual>`).
fn check_geometry(g: &urdf_rs::Geometry, element: Element) -> std::result::Result<(), ParameterProblem> {
    use urdf_rs::Geometry as G;
    let (what, values): (&str, Vec<f64>) = match g {
        G::Box { size } => ("<box> size", size.to_vec()),
        G::Cylinder { radius, length } => ("<cylinder> radius/length", vec![*radius, *length]),
        G::Capsule { radius, length } => ("<capsule> radius/length", vec![*radius, *length]),
        G::Sphere { radius } => ("<sphere> radius", vec![*radius]),
        G::Mesh { scale, .. } => {
            return match scale {
                Some(s) if !s.iter().all(|v| v.is_finite()) => {
                    Err(ParameterProblem::MeshScaleNotFinite { element, scale: s.0 })
                }
                _ => Ok(()),
            }
        }
    };
    if values.iter().all(|v| v.is_finite() && *v >= 0.0) {
        Ok(())
    } else {
        Err(ParameterProblem::GeometryInvalid { element, geometry: what, values })
    }
}
