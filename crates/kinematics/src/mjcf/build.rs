//! The [`Chain`] of an MJCF body tree: the base body (default the world), the tip body
//! (default the one leaf whose path from the base carries a hinge or slide), the hinges
//! and slides on the path between them as the chain's joints, and every other body merged
//! into the chain link it hangs from (bodies without joints welded; side bodies with
//! joints held at their reference, where MuJoCo's qpos0 puts them).

use std::collections::BTreeMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, UnitVector3};

use super::model::{Kind, Model};
use super::problem::MjcfProblem;
use crate::chain::{Chain, Joint, Limits, LinkBody, Shape};
use crate::description::{LoadOptions, Settings, Surrounding};
use crate::error::{KinematicsError, Result};
use crate::notice::Notice;

impl Model {
    fn body_by_name(&self, name: &str, path: &std::path::Path) -> Result<usize> {
        self.bodies.iter().position(|b| b.name == name).ok_or_else(|| KinematicsError::UnknownLink {
            path: path.to_path_buf(),
            link: name.to_string(),
            candidates: self.bodies.iter().map(|b| b.name.as_str()).collect::<Vec<_>>().join(", "),
        })
    }

    fn moves(&self, body: usize) -> bool {
        self.bodies[body].joints.iter().any(|j| matches!(j.kind, Kind::Moving(_)))
    }

    /// The leaves below `base` whose path from it carries a hinge or slide.
    fn tips(&self, base: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack = vec![(base, false)];
        while let Some((b, moved)) = stack.pop() {
            let children = &self.bodies[b].children;
            if children.is_empty() && moved {
                out.push(b);
            }
            for &c in children.iter().rev() {
                stack.push((c, moved || self.moves(c)));
            }
        }
        out
    }

    /// Body `b`'s collision geoms as surroundings, its frame at `pose` in the base frame.
    fn surroundings_of(&self, b: usize, pose: &Isometry3<f64>) -> Vec<Surrounding> {
        let body = &self.bodies[b];
        body.collision
            .iter()
            .zip(&body.collision_names)
            .map(|(s, name)| Surrounding {
                name: name.clone(),
                body: body.name.clone(),
                shape: Shape { pose: pose * s.pose, ..s.clone() },
            })
            .collect()
    }

    /// The chain and settings from `options.base` to `options.tip`.
    pub(super) fn build(&self, options: &LoadOptions, path: &std::path::Path) -> Result<(Chain, Settings)> {
        let mjcf = |problem| KinematicsError::Mjcf { path: path.to_path_buf(), problem: Box::new(problem) };
        let base = match &options.base {
            Some(b) => self.body_by_name(b, path)?,
            None => 0,
        };
        let tip = match &options.tip {
            Some(t) => self.body_by_name(t, path)?,
            None => match self.tips(base).as_slice() {
                [t] => *t,
                [] => {
                    return Err(KinematicsError::NoMovableJoints {
                        path: path.to_path_buf(),
                        base: self.bodies[base].name.clone(),
                        tip: self.bodies[base].name.clone(),
                    })
                }
                tips => {
                    return Err(KinematicsError::Ambiguous {
                        path: path.to_path_buf(),
                        which: "tip",
                        candidates: tips
                            .iter()
                            .map(|&t| self.bodies[t].name.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                    })
                }
            },
        };
        // the bodies from the base (excluded) down to the tip
        let mut on_path = Vec::new();
        let mut b = tip;
        while b != base {
            on_path.push(b);
            b = match self.bodies[b].parent {
                Some(p) => p,
                None => {
                    return Err(KinematicsError::NotAChain {
                        path: path.to_path_buf(),
                        base: self.bodies[base].name.clone(),
                        tip: self.bodies[tip].name.clone(),
                    })
                }
            };
        }
        on_path.reverse();
        let mut notices = Vec::new();
        let mut joints = Vec::new();
        let mut bodies = vec![LinkBody { name: self.bodies[base].name.clone(), ..Default::default() }];
        // per MJCF body: (chain body index, pose in that chain link's frame)
        let mut place: Vec<Option<(usize, Isometry3<f64>)>> = vec![None; self.bodies.len()];
        place[base] = Some((0, Isometry3::identity()));
        let mut chain_joints: Vec<(usize, usize)> = Vec::new();
        let mut order = vec![base];
        // whether a body is the robot's: on the path to the tip or hanging from a body that
        // is (below a base other than the world, every body is)
        let mut robot = vec![false; self.bodies.len()];
        let mut surroundings = Vec::new();
        let mut k = 0;
        while k < order.len() {
            let b = order[k];
            k += 1;
            order.extend(self.bodies[b].children.iter().copied());
            if b == base {
                continue;
            }
            let body = &self.bodies[b];
            let Some(parent) = body.parent else { continue };
            let Some((link, parent_pose)) = place[parent] else { continue };
            robot[b] = base != 0 || robot[parent] || on_path.contains(&b);
            let mut pose = parent_pose * body.frame;
            let mut link = link;
            let chain_body = on_path.contains(&b);
            for (ji, j) in body.joints.iter().enumerate() {
                match (j.kind, chain_body) {
                    (Kind::Free, _) if parent == 0 && body.joints.len() == 1 => {
                        notices
                            .push(Notice::FreeBaseFixed { joint: j.name.clone(), body: body.name.clone() });
                    }
                    (Kind::Free, _) => {
                        return Err(mjcf(MjcfProblem::FreeJointInside {
                            joint: j.name.clone(),
                            body: body.name.clone(),
                        }))
                    }
                    (Kind::Ball, true) => {
                        return Err(KinematicsError::UnsupportedJoint {
                            path: path.to_path_buf(),
                            joint: j.name.clone(),
                            kind: "ball".into(),
                        })
                    }
                    (Kind::Ball, false) => notices.push(Notice::HeldAtOrigin {
                        joint: j.name.clone(),
                        kind: "ball",
                        link: body.name.clone(),
                        into: bodies[link].name.clone(),
                    }),
                    (Kind::Moving(kind), false) => notices.push(Notice::HeldJoint {
                        joint: j.name.clone(),
                        kind,
                        q: j.reference,
                        mimics: None,
                        link: body.name.clone(),
                        into: bodies[link].name.clone(),
                    }),
                    (Kind::Moving(kind), true) => {
                        // T_body = pose · Π_j Trans(p) · motion(a, q − ref) · Trans(−p)
                        let p = Translation3::from(j.pos);
                        let axis = UnitVector3::new_unchecked(j.axis);
                        let back = crate::chain::joint_motion(kind, &axis, -j.reference);
                        let limits = j.range.map(|(lower, upper)| Limits { lower, upper });
                        if let Some(l) = limits {
                            if l.lower == l.upper {
                                notices.push(Notice::ImmovableJoint {
                                    joint: j.name.clone(),
                                    lower: l.lower,
                                    upper: l.upper,
                                });
                            }
                        }
                        joints.push(Joint {
                            name: j.name.clone(),
                            kind,
                            limits,
                            before: pose * p * back,
                            axis,
                            after: Isometry3::from_parts(p.inverse(), UnitQuaternion::identity()),
                        });
                        chain_joints.push((b, ji));
                        let last = !body.joints[ji + 1..].iter().any(|o| matches!(o.kind, Kind::Moving(_)));
                        let name = if last { body.name.clone() } else { format!("{}:{}", body.name, j.name) };
                        bodies.push(LinkBody { name, ..Default::default() });
                        link = bodies.len() - 1;
                        pose = Isometry3::identity();
                    }
                }
            }
            place[b] = Some((link, pose));
            if !robot[b] {
                // a side body of the base (a table, an object): the surroundings, not the robot
                surroundings.extend(self.surroundings_of(b, &pose));
                continue;
            }
            let target = &mut bodies[link];
            if target.name != body.name {
                target.merged.push(body.name.clone());
            }
            target.inertials.extend(body.inertials.iter().map(|(f, i)| (pose * f, *i)));
            target.collision.extend(body.collision.iter().cloned().map(|mut s| {
                s.pose = pose * s.pose;
                s
            }));
            target.visual.extend(body.visual.iter().cloned().map(|mut s| {
                s.pose = pose * s.pose;
                s
            }));
        }
        // the base body's own elements (the world's geoms, or a chosen base's)
        let own = &self.bodies[base];
        if base == 0 {
            // the world's own geoms are the surroundings
            surroundings.splice(0..0, self.surroundings_of(0, &Isometry3::identity()));
        } else {
            bodies[0].inertials.extend(own.inertials.iter().copied());
            bodies[0].collision.extend(own.collision.iter().cloned());
            bodies[0].visual.extend(own.visual.iter().cloned());
        }
        let outside: Vec<String> = (0..self.bodies.len())
            .filter(|&b| place[b].is_none())
            .map(|b| self.bodies[b].name.clone())
            .collect();
        if !outside.is_empty() {
            notices.push(Notice::IgnoredLinks { base: own.name.clone(), links: outside });
        }
        for (body, geom) in &self.skipped {
            notices.push(Notice::SkippedGeom { body: body.clone(), geom: geom.clone(), kind: "plane" });
        }
        if joints.is_empty() {
            return Err(KinematicsError::NoMovableJoints {
                path: path.to_path_buf(),
                base: own.name.clone(),
                tip: self.bodies[tip].name.clone(),
            });
        }
        let tool = place[tip].map_or_else(Isometry3::identity, |(_, p)| p);
        let chain =
            Chain { name: self.name.clone(), base: Isometry3::identity(), joints, bodies, tool, notices };
        chain.validate(path)?;
        // keyframes: the chain joints' entries of each key's qpos
        let (addresses, nq) = self.qpos_addresses();
        let mut configurations = BTreeMap::new();
        for (name, qpos) in &self.keys {
            if qpos.len() != nq {
                return Err(mjcf(MjcfProblem::KeyLength {
                    key: name.clone(),
                    got: qpos.len(),
                    expected: nq,
                }));
            }
            let q = chain_joints.iter().map(|bj| qpos[addresses[bj]]).collect::<Vec<_>>();
            configurations.insert(name.clone(), q);
        }
        let settings = Settings { gravity: self.gravity, configurations, surroundings };
        Ok((chain, settings))
    }
}
