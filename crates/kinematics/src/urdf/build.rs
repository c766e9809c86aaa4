//! Building the [`Chain`] from a checked URDF tree: choosing the base and tip, numbering
//! the movable joints on the path between them, and merging every other link (fixed
//! descendants, side branches held rigid, the tool) into the chain link it hangs from.

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

use super::tree::{Motion, Urdf};
use crate::chain::{joint_motion, Chain, Geometry, Inertial, Joint, JointKind, LinkBody, Shape};
use crate::description::LoadOptions;
use crate::error::{Item, KinematicsError, ParameterProblem, Result};
use crate::notice::Notice;
use crate::package::PackageResolver;

impl Urdf<'_> {
    pub(super) fn link_by_name(&self, name: &str) -> Result<usize> {
        self.link_index.get(name).copied().ok_or_else(|| KinematicsError::UnknownLink {
            path: self.path.to_path_buf(),
            link: name.to_string(),
            candidates: self.all_link_names(),
        })
    }

    pub(super) fn base(&self, options: &LoadOptions) -> Result<usize> {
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
    pub(super) fn chainable(&self, joint: usize) -> bool {
        !matches!(self.motion(joint), Motion::Unsupported(_)) && self.robot.joints[joint].mimic.is_none()
    }

    /// The default tip: the end of the longest chain of movable non-mimic joints below the
    /// base (paths through floating/planar/spherical or mimic joints do not count).
    pub(super) fn default_tip(&self, base: usize) -> Result<usize> {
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
    pub(super) fn path_joints(&self, base: usize, tip: usize) -> Result<Vec<usize>> {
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

    pub(super) fn build_chain(&self, options: &LoadOptions, resolver: &PackageResolver) -> Result<Chain> {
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
/// The [`Shape`] a `<collision>` or `<visual>` geometry describes, placed at `pose`; mesh
/// file names resolved by `resolver`.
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
