//! URDF serial chains: the chain from a base link to a tip link of a URDF tree, with
//! everything else rigidly merged into the chain's links.
//!
//! * Joint k of the chain is the k-th movable (`revolute`, `continuous`, `prismatic`)
//!   joint on the path from the base link to the tip link. Its `before` placement is its
//!   `<origin>` composed with every fixed joint between the previous chain link and it;
//!   its axis is the normalized `<axis>` (default x = `1 0 0`, as the URDF spec says);
//!   `after` is the identity. So chain link frame k *is* the URDF frame of the child
//!   link of movable joint k, and frame 0 is the base link's frame.
//! * `continuous` joints are revolute without limits. `floating`, `planar` and
//!   `spherical` joints, and mimic joints, cannot lie on the chain.
//! * Fixed joints between the last movable joint and the tip go into `Chain::tool`.
//! * Bodies: `bodies[0]` is the base link, `bodies[k]` the child link of joint k. Each
//!   collects the `<inertial>`, `<collision>` and `<visual>` elements of its own link and
//!   of every link merged into it, placed in the chain link frame:
//!   - links between chain links on fixed joints (also those between joint n and the
//!     tip) are merged into the previous chain link;
//!   - side branches are merged into the chain link they hang from: on fixed joints as
//!     they are, on movable joints held rigid at q = 0 clamped into the joint's limits
//!     (a notice names each such joint and its value; mimic joints are held the same way,
//!     their `<mimic>` ignored); `floating`/`planar`/`spherical` side joints are held at
//!     the identity;
//!   - links above the base (when the base is not the root) are ignored, with a notice.
//! * Inertials: each `<inertial>` becomes the pair `(pose, Inertial)` where `pose` is its
//!   `<origin>` frame (xyz and rpy) in the chain link frame, and the [`Inertial`] is
//!   expressed in that frame: `com` is zero and `inertia_com` is the URDF tensor as
//!   written (in the inertial frame's axes; the pose carries the rotation). A link
//!   without `<inertial>` (or with mass 0 and a zero tensor) contributes none.
//! * Mesh file names are resolved with a [`PackageResolver`]; the mesh file need not
//!   exist yet, only its package.
//!
//! urdf-rs types stay private to this module.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, UnitVector3, Vector3};

use crate::chain::{joint_motion, Chain, Geometry, Inertial, Joint, JointKind, Limits, LinkBody, Shape};
use crate::description::{LoadOptions, RobotDescription, Settings};
use crate::error::{Element, Item, KinematicsError, LinkRole, ParameterProblem, Result, UrdfProblem};
use crate::notice::Notice;
use crate::package::PackageResolver;

/// Reads a URDF and extracts the serial chain from the base link to the tip link (see the
/// module docs for the rules).
pub fn load_urdf(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let text = crate::read::read_text_limited(path)
        .map_err(|source| KinematicsError::Io { path: path.to_path_buf(), source })?;
    parse_urdf(&text, path, options)
}

/// Parses URDF text; `path` names the file in errors and anchors relative mesh paths and
/// the package search (see [`PackageResolver::new`]).
/// URDF states neither gravity nor configurations: the settings are the defaults.
pub fn parse_urdf(text: &str, path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let urdf = Urdf::parse(text, path)?;
    let resolver = PackageResolver::new(path, &options.package_paths);
    let chain = urdf.build_chain(options, &resolver)?;
    Ok(RobotDescription { chain, settings: Settings::default() })
}

/// Nesting depth beyond which the XML is rejected before parsing (the parser recurses).
const MAX_DEPTH: usize = 256;

/// How a URDF joint moves, as far as the chain is concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Motion {
    Fixed,
    Movable(JointKind),
    /// floating, planar, spherical: no chain joint.
    Unsupported(&'static str),
}

/// A checked URDF tree, indexed.
struct Urdf<'p> {
    path: &'p Path,
    robot: urdf_rs::Robot,
    /// Link name → index into `robot.links`.
    link_index: HashMap<String, usize>,
    /// Per link: the joint (index into `robot.joints`) whose child it is.
    parent_joint: Vec<Option<usize>>,
    /// Per link: joints (indices) whose parent it is, in file order.
    child_joints: Vec<Vec<usize>>,
    /// Per joint: parent and child link indices.
    ends: Vec<(usize, usize)>,
}

impl<'p> Urdf<'p> {
    fn parse(text: &str, path: &'p Path) -> Result<Self> {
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

    fn name(&self, link: usize) -> &str {
        &self.robot.links[link].name
    }

    fn roots(&self) -> Vec<usize> {
        (0..self.robot.links.len()).filter(|&l| self.parent_joint[l].is_none()).collect()
    }

    /// The links of the subtree at `root`, depth first (root first, children in file order).
    fn subtree(&self, root: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            out.push(l);
            stack.extend(self.child_joints[l].iter().rev().map(|&j| self.ends[j].1));
        }
        out
    }

    fn all_link_names(&self) -> String {
        self.robot.links.iter().map(|l| l.name.as_str()).collect::<Vec<_>>().join(", ")
    }

    fn motion(&self, joint: usize) -> Motion {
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

    fn invalid(&self, item: Item, name: &str, problem: ParameterProblem) -> KinematicsError {
        KinematicsError::InvalidParameter {
            path: self.path.to_path_buf(),
            item,
            name: name.to_string(),
            problem,
        }
    }

    /// Finite origins, unit-able axes, ordered limits, finite inertials and shapes, everywhere.
    fn check_numbers(&self) -> Result<()> {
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
    fn axis(&self, joint: usize) -> Result<UnitVector3<f64>> {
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
    fn limits(&self, joint: usize) -> Result<Option<Limits>> {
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

    fn link_by_name(&self, name: &str) -> Result<usize> {
        self.link_index.get(name).copied().ok_or_else(|| KinematicsError::UnknownLink {
            path: self.path.to_path_buf(),
            link: name.to_string(),
            candidates: self.all_link_names(),
        })
    }

    fn base(&self, options: &LoadOptions) -> Result<usize> {
        if let Some(b) = &options.base {
            return self.link_by_name(b);
        }
        match self.roots().as_slice() {
            [root] => Ok(*root),
            roots => Err(KinematicsError::Ambiguous {
                path: self.path.to_path_buf(),
                which: "base",
                candidates: roots.iter().map(|&r| self.name(r)).collect::<Vec<_>>().join(", "),
            }),
        }
    }

    /// Whether a joint may lie on a chain: movable or fixed, not a mimic.
    fn chainable(&self, joint: usize) -> bool {
        !matches!(self.motion(joint), Motion::Unsupported(_)) && self.robot.joints[joint].mimic.is_none()
    }

    /// The default tip: the end of the longest chain of movable non-mimic joints below the
    /// base (paths through floating/planar/spherical or mimic joints do not count).
    fn default_tip(&self, base: usize) -> Result<usize> {
        // (link, movable joints from the base)
        let mut best: Vec<usize> = Vec::new();
        let mut best_count = 0usize;
        let mut stack = vec![(base, 0usize)];
        while let Some((l, count)) = stack.pop() {
            let next: Vec<(usize, usize)> = self.child_joints[l]
                .iter()
                .filter(|&&j| self.chainable(j))
                .map(|&j| (self.ends[j].1, count + usize::from(self.motion(j) != Motion::Fixed)))
                .collect();
            if next.is_empty() {
                if best.is_empty() || count > best_count {
                    best = vec![l];
                    best_count = count;
                } else if count == best_count {
                    best.push(l);
                }
            }
            stack.extend(next.into_iter().rev());
        }
        match best.as_slice() {
            [tip] => Ok(*tip),
            tips => Err(KinematicsError::Ambiguous {
                path: self.path.to_path_buf(),
                which: "tip",
                candidates: tips.iter().map(|&t| self.name(t)).collect::<Vec<_>>().join(", "),
            }),
        }
    }

    /// The joints from `base` down to `tip`, base first.
    fn path_joints(&self, base: usize, tip: usize) -> Result<Vec<usize>> {
        let mut joints = Vec::new();
        let mut l = tip;
        while l != base {
            match self.parent_joint[l] {
                Some(j) => {
                    joints.push(j);
                    l = self.ends[j].0;
                }
                None => {
                    return Err(KinematicsError::NotAChain {
                        path: self.path.to_path_buf(),
                        base: self.name(base).to_string(),
                        tip: self.name(tip).to_string(),
                    })
                }
            }
        }
        joints.reverse();
        Ok(joints)
    }

    fn build_chain(&self, options: &LoadOptions, resolver: &PackageResolver) -> Result<Chain> {
        let base = self.base(options)?;
        let tip = match &options.tip {
            Some(t) => self.link_by_name(t)?,
            None => self.default_tip(base)?,
        };
        let path_joints = self.path_joints(base, tip)?;
        let n_joints = self.robot.joints.len();
        // chain_index[j] = Some(k) (0-based) when URDF joint j is chain joint k+1.
        let mut chain_index: Vec<Option<usize>> = vec![None; n_joints];
        let mut n = 0usize;
        for &j in &path_joints {
            let joint = &self.robot.joints[j];
            match self.motion(j) {
                Motion::Unsupported(kind) => {
                    return Err(KinematicsError::UnsupportedJoint {
                        path: self.path.to_path_buf(),
                        joint: joint.name.clone(),
                        kind: kind.to_string(),
                    })
                }
                Motion::Movable(_) => {
                    if let Some(m) = &joint.mimic {
                        return Err(KinematicsError::MimicOnChain {
                            path: self.path.to_path_buf(),
                            joint: joint.name.clone(),
                            mimicked: m.joint.clone(),
                        });
                    }
                    chain_index[j] = Some(n);
                    n += 1;
                }
                Motion::Fixed => {}
            }
        }

        let mut notices = Vec::new();
        let mut bodies: Vec<LinkBody> = std::iter::once(base)
            .chain(path_joints.iter().filter(|&&j| chain_index[j].is_some()).map(|&j| self.ends[j].1))
            .map(|l| LinkBody { name: self.name(l).to_string(), ..Default::default() })
            .collect();
        let mut joints: Vec<Option<Joint>> = vec![None; n];
        // Per link of the base's subtree: (body index, pose in that body's frame).
        let mut place: Vec<Option<(usize, Isometry3<f64>)>> = vec![None; self.robot.links.len()];
        place[base] = Some((0, Isometry3::identity()));
        // Depth-first, so that a link is placed before its children.
        for l in self.subtree(base) {
            let Some((body, pose)) = place[l] else { continue };
            for &j in &self.child_joints[l] {
                let joint = &self.robot.joints[j];
                let child = self.ends[j].1;
                let origin = pose * iso(&joint.origin);
                if let Some(k) = chain_index[j] {
                    let kind = match self.motion(j) {
                        Motion::Movable(kind) => kind,
                        _ => JointKind::Revolute, // unreachable: chain joints are movable
                    };
                    let limits = self.limits(j)?;
                    if let Some(lim) = limits {
                        if lim.lower == lim.upper {
                            notices.push(Notice::ImmovableJoint {
                                joint: joint.name.clone(),
                                lower: lim.lower,
                                upper: lim.upper,
                            });
                        }
                    }
                    joints[k] = Some(Joint {
                        name: joint.name.clone(),
                        kind,
                        limits,
                        before: origin,
                        axis: self.axis(j)?,
                        after: Isometry3::identity(),
                    });
                    place[child] = Some((k + 1, Isometry3::identity()));
                    continue;
                }
                let held = match self.motion(j) {
                    Motion::Fixed => Isometry3::identity(),
                    Motion::Movable(kind) => {
                        let q = self.limits(j)?.map_or(0.0, |lim| lim.clamp(0.0));
                        notices.push(Notice::HeldJoint {
                            joint: joint.name.clone(),
                            kind,
                            q,
                            mimics: joint.mimic.as_ref().map(|m| m.joint.clone()),
                            link: self.name(child).to_string(),
                            into: bodies.get(body).map_or_else(String::new, |b| b.name.clone()),
                        });
                        joint_motion(kind, &self.axis(j)?, q)
                    }
                    Motion::Unsupported(kind) => {
                        notices.push(Notice::HeldAtOrigin {
                            joint: joint.name.clone(),
                            kind,
                            link: self.name(child).to_string(),
                            into: bodies.get(body).map_or_else(String::new, |b| b.name.clone()),
                        });
                        Isometry3::identity()
                    }
                };
                place[child] = Some((body, origin * held));
            }
        }
        // Every link is placed: add its elements to its body.
        for l in self.subtree(base) {
            let Some((body, pose)) = place[l] else { continue };
            let link = &self.robot.links[l];
            let Some(b) = bodies.get_mut(body) else { continue };
            if b.name != link.name {
                b.merged.push(link.name.clone());
            }
            let i = &link.inertial;
            let t = &i.inertia;
            let inertia = Matrix3::new(t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz);
            if i.mass.value != 0.0 || inertia.iter().any(|&v| v != 0.0) {
                b.inertials.push((
                    pose * iso(&i.origin),
                    Inertial { mass: i.mass.value, com: Vector3::zeros(), inertia_com: inertia },
                ));
            }
            for c in &link.collision {
                b.collision.push(shape(pose * iso(&c.origin), &c.geometry, resolver)?);
            }
            for v in &link.visual {
                b.visual.push(shape(pose * iso(&v.origin), &v.geometry, resolver)?);
            }
        }
        let tool = place[tip].map_or_else(Isometry3::identity, |(_, p)| p);
        let joints: Vec<Joint> = joints.into_iter().flatten().collect();

        let in_subtree: Vec<usize> = self.subtree(base);
        if in_subtree.len() < self.robot.links.len() {
            let mut inside = vec![false; self.robot.links.len()];
            for &l in &in_subtree {
                inside[l] = true;
            }
            let links: Vec<String> = (0..self.robot.links.len())
                .filter(|&l| !inside[l])
                .map(|l| self.name(l).to_string())
                .collect();
            notices.push(Notice::IgnoredLinks { base: self.name(base).to_string(), links });
        }

        if joints.is_empty() {
            return Err(KinematicsError::NoMovableJoints {
                path: self.path.to_path_buf(),
                base: self.name(base).to_string(),
                tip: self.name(tip).to_string(),
            });
        }
        let chain = Chain {
            name: self.robot.name.clone(),
            base: Isometry3::identity(),
            joints,
            bodies,
            tool,
            notices,
        };
        chain.validate(self.path)?;
        // Composed placements can overflow even when every number in the file is finite.
        for b in &chain.bodies {
            let poses = b
                .inertials
                .iter()
                .map(|(p, _)| p)
                .chain(b.collision.iter().chain(&b.visual).map(|s| &s.pose));
            if !poses.clone().all(iso_finite) {
                return Err(self.invalid(Item::Link, &b.name, ParameterProblem::MergedPlacementNotFinite));
            }
        }
        Ok(chain)
    }
}

fn iso_finite(p: &Isometry3<f64>) -> bool {
    p.translation.vector.iter().chain(p.rotation.coords.iter()).all(|v| v.is_finite())
}

/// The placement an `<origin>` describes (URDF rpy: fixed-axis roll x, pitch y, yaw z).
fn iso(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
        UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]),
    )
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

fn shape(pose: Isometry3<f64>, g: &urdf_rs::Geometry, resolver: &PackageResolver) -> Result<Shape> {
    use urdf_rs::Geometry as G;
    let geometry = match g {
        G::Box { size } => Geometry::Box { size: Vector3::from(size.0) },
        G::Cylinder { radius, length } => Geometry::Cylinder { radius: *radius, length: *length },
        G::Capsule { radius, length } => Geometry::Capsule { radius: *radius, length: *length },
        G::Sphere { radius } => Geometry::Sphere { radius: *radius },
        G::Mesh { filename, scale } => Geometry::Mesh {
            path: resolver.resolve(filename)?,
            uri: filename.clone(),
            scale: scale.map_or_else(|| Vector3::repeat(1.0), |s| Vector3::from(s.0)),
        },
    };
    Ok(Shape { pose, geometry, density: None })
}

/// An upper bound on the element nesting depth of XML text (counts `<x` opens, `</x` and
/// `/>` closes; skips comments, `<?..?>` and `<!..>`), cheap and never failing.
/// What a quick scan of the XML's tags sees: the deepest nesting, the elements left open
/// at the end, and the root element's name.
struct XmlShape {
    max_depth: usize,
    open_at_end: usize,
    root: Option<String>,
}

fn xml_shape(text: &str) -> XmlShape {
    let b = text.as_bytes();
    let (mut depth, mut max, mut i) = (0usize, 0usize, 0usize);
    let mut root = None;
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i += find(&rest[4..], b"-->").map_or(b.len(), |e| e + 7);
        } else if rest.starts_with(b"<?") || rest.starts_with(b"<!") {
            i += find(rest, b">").map_or(b.len(), |e| e + 1);
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i += 2;
        } else {
            let end = find(rest, b">").unwrap_or(rest.len());
            if root.is_none() && depth == 0 {
                let name: String = String::from_utf8_lossy(&rest[1..end.min(rest.len())])
                    .chars()
                    .take_while(|c| !c.is_whitespace() && *c != '/' && *c != '>')
                    .take(64)
                    .collect();
                root = Some(name);
            }
            if end == 0 || end == rest.len() || rest[end - 1] != b'/' {
                depth += 1;
                max = max.max(depth);
            }
            i += end.max(1);
        }
    }
    XmlShape { max_depth: max, open_at_end: depth, root }
}

/// The first `<geometry>` that urdf-rs cannot read, as a problem naming its link: empty, or
/// its shape not one of box, cylinder, capsule, sphere, mesh, or missing an attribute that
/// shape needs. A cheap text scan, run only after urdf-rs has failed.
fn geometry_problem(text: &str) -> Option<UrdfProblem> {
    const SHAPES: [(&str, &[&str]); 5] = [
        ("box", &["size"]),
        ("cylinder", &["radius", "length"]),
        ("capsule", &["radius", "length"]),
        ("sphere", &["radius"]),
        ("mesh", &["filename"]),
    ];
    let mut at = 0;
    while let Some(k) = text[at..].find("<geometry") {
        let start = at + k;
        at = start + "<geometry".len();
        let after = &text[at..];
        if !after.starts_with(['>', '/', ' ', '\t', '\n', '\r']) {
            continue; // <geometryfoo>
        }
        let before = &text[..start];
        let link = before.rfind("<link").and_then(|l| attribute(&before[l..], "name")).unwrap_or_default();
        let element = match (before.rfind("<collision"), before.rfind("<visual")) {
            (Some(c), Some(v)) if v > c => "visual",
            (Some(_), _) => "collision",
            (None, Some(_)) => "visual",
            (None, None) => "geometry",
        };
        let open_end = after.find('>')?;
        if after[..open_end].trim_end().ends_with('/') {
            return Some(UrdfProblem::EmptyGeometry { link, element });
        }
        let inner = &after[open_end + 1..];
        let inner = &inner[..inner.find("</geometry").unwrap_or(inner.len())];
        let Some(tag) = inner.find('<').map(|t| &inner[t + 1..]) else {
            return Some(UrdfProblem::EmptyGeometry { link, element });
        };
        if tag.starts_with('/') {
            return Some(UrdfProblem::EmptyGeometry { link, element });
        }
        let shape: String =
            tag.chars().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':').collect();
        let Some((_, needs)) = SHAPES.iter().find(|(name, _)| *name == shape) else {
            return Some(UrdfProblem::UnknownShape { link, element, shape: crate::error::one_line(&shape) });
        };
        let open = &tag[..tag.find('>').unwrap_or(tag.len())];
        if let Some(missing) = needs.iter().find(|a| attribute(open, a).is_none()) {
            return Some(UrdfProblem::ShapeAttributeMissing { link, element, shape, attribute: missing });
        }
    }
    None
}

/// The value of attribute `name` in the start tag at the beginning of `tag` (text up to
/// its `>`), if written `name="…"` or `name='…'`.
fn attribute(tag: &str, name: &str) -> Option<String> {
    let open = &tag[..tag.find('>').unwrap_or(tag.len())];
    let mut from = 0;
    while let Some(k) = open[from..].find(name) {
        let i = from + k;
        from = i + name.len();
        let boundary = i == 0 || open[..i].ends_with(char::is_whitespace);
        let rest = open[from..].trim_start();
        if !boundary || !rest.starts_with('=') {
            continue;
        }
        let rest = rest[1..].trim_start();
        let quote = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
        let value = &rest[1..];
        return value.find(quote).map(|e| crate::error::one_line(&value[..e]));
    }
    None
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xml_shape_counts_nesting_open_elements_and_the_root() {
        let s = xml_shape("<robot><link name='a'/><link><visual></visual></link></robot>");
        assert_eq!((s.max_depth, s.open_at_end, s.root.as_deref()), (3, 0, Some("robot")));
        let s = xml_shape("<?xml version='1.0'?><!-- <a><b><c> --><robot/>");
        assert_eq!((s.max_depth, s.open_at_end, s.root.as_deref()), (0, 0, Some("robot")));
        let s = xml_shape("<a><b>");
        assert_eq!((s.max_depth, s.open_at_end, s.root.as_deref()), (2, 2, Some("a")));
        let s = xml_shape("");
        assert_eq!((s.max_depth, s.open_at_end, s.root), (0, 0, None));
        assert_eq!(xml_shape("<").open_at_end, 1);
        assert_eq!(xml_shape("<robot name='x'><link name='a'").open_at_end, 2);
    }
}
