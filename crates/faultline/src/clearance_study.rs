//! Issue 31's question: on a robot in a work cell, over the self-motion loops of many hand
//! poses, how often is the configuration minimising Σ_i δ̂_i (free-swinging, path-length φ)
//! collision-free along every joint's failure motion, and how much clearance does it give
//! up against the clearance-maximising configuration of the same loop?
//!
//! Hand poses are the tool poses of seeded random configurations inside the limits (the
//! middle 70 % of each range) that touch no obstacle themselves; each pose's loop through that configuration is traced, and
//! Σδ̂ and the worst joint's clearance are evaluated at every traced point inside the limits.

use faultline_kinematics::rng::SeededRng;
use faultline_kinematics::Frames;
use faultline_measures::PhiKind;
use faultline_redundancy::{Criterion, Task, TaskKind};

use crate::clearance::{ClearanceScratch, Scene};
use crate::clearances::{criterion, self_motion_search};
use crate::cost::CostSpec;
use crate::error::Result;
use crate::model::Model;

/// One hand pose's loop.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyPose {
    /// The configuration whose tool pose is the task (rad).
    pub q: Vec<f64>,
    /// Traced points inside the limits.
    pub points: usize,
    /// Σδ̂ at its minimiser on the loop.
    pub min_cost: f64,
    /// The worst joint's clearance (m; negative: contact, see `ClearanceCost`) at that minimiser.
    pub clearance_at_min_cost: f64,
    /// The largest worst-joint clearance over the loop (m).
    pub max_clearance: f64,
}

/// The study's poses (those whose loop traced, with a point inside the limits) and how many were skipped.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// One entry per pose analysed.
    pub poses: Vec<StudyPose>,
    /// Poses whose loop did not trace or lies outside the limits.
    pub skipped: usize,
    /// Sampled configurations dropped because they touch an obstacle themselves.
    pub rejected: usize,
}

/// Runs the study on `model` in `scene`: `poses` hand poses from `seed`, failure `failure`
/// (the same model for both Σδ̂ and the clearance), meshes as hulls if `hull`.
pub fn study(
    model: &Model,
    scene: &Scene,
    failure: &str,
    poses: usize,
    seed: u64,
    hull: bool,
) -> Result<Study> {
    let robot = &model.robot;
    let chain = &robot.chain;
    let mut spec = CostSpec::new(failure);
    spec.measure.phi = PhiKind::PathLength;
    let cost = spec.build(model)?;
    let clearance = criterion(robot, scene, failure, hull, 0.0)?;
    let mut rng = SeededRng::splitmix(seed);
    let mut out = Vec::with_capacity(poses);
    let mut skipped = 0;
    let mut rejected = 0;
    let mut scratch = ClearanceScratch::new(clearance.model());
    while out.len() + skipped < poses {
        let q: Vec<f64> = chain
            .joints
            .iter()
            .map(|j| match j.limits {
                Some(l) => l.lower + (l.upper - l.lower) * (0.15 + 0.7 * rng.uniform()),
                None => std::f64::consts::PI * rng.signed(),
            })
            .collect();
        let frames = Frames::at(chain, &q)?;
        // a hand pose of the cell: the sampled configuration itself touches nothing
        let here = clearance.model().joint_clearance(&frames, 0, 0.0, &mut scratch)?;
        if here.contact() {
            rejected += 1;
            if rejected > 100 * poses.max(1) {
                break;
            }
            continue;
        }
        let task = Task::new(TaskKind::Pose, *frames.tool_pose());
        // the Σδ̂ search over the same traced points
        let Ok(found) = self_motion_search(chain, &task, &cost, &q, false) else {
            skipped += 1;
            continue;
        };
        let Some(best) = found.best else {
            skipped += 1;
            continue;
        };
        let mut f = Frames::at(chain, &best.q)?;
        let at_min = -clearance.value(&f, &best.q);
        let mut max_clearance = f64::NEG_INFINITY;
        for lp in &found.loops {
            for p in &lp.points {
                let Some(w) = faultline_redundancy::wrap_into_limits(chain, p) else { continue };
                f.update(chain, &w)?;
                max_clearance = max_clearance.max(-clearance.value(&f, &w));
            }
        }
        out.push(StudyPose {
            q,
            points: found.evaluated,
            min_cost: best.value,
            clearance_at_min_cost: at_min,
            max_clearance,
        });
    }
    Ok(Study { poses: out, skipped, rejected })
}
