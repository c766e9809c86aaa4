//! The self-motion part of a view: each loop sampled along its arc length with the link
//! poses, the cost and the joint errors at every sample, and the cost's extrema marked.

use faultline_kinematics::Frames;
use faultline_redundancy::{LoopPoint, Task};
use serde::Serialize;

use crate::analysis;
use crate::cost::CostSpec;
use crate::error::Result;
use crate::model::Model;
use crate::resolve;

/// The most samples a loop keeps in the page (evenly spaced in trace order, ends kept).
pub const MAX_SAMPLES: usize = 400;

/// One self-motion loop, sampled.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoopView {
    /// Whether the trace came back to its first point.
    pub closed: bool,
    /// Arc length in joint space, rad (or m).
    pub length: f64,
    /// Fraction of the length inside the joint limits.
    pub feasible_fraction: f64,
    /// The arcs inside the limits as [start, end] arc-length positions.
    pub arcs: Vec<[f64; 2]>,
    /// Arc-length position of each sample, rad.
    pub arc: Vec<f64>,
    /// The cost at each sample, ρ-units × m².
    pub cost: Vec<f64>,
    /// The configuration of each sample, rad or m (n values per sample).
    pub q: Vec<Vec<f64>>,
    /// Per sample, links 0..=n: position (m) and rotation quaternion `[x, y, z, w]`, base
    /// frame, 7 numbers per link, rounded to 1e-6.
    pub poses: Vec<Vec<f64>>,
    /// Per sample, the failure model's q̃_i for joints 1..n, rad or m.
    pub q_error: Vec<Vec<f64>>,
    /// Per sample, the measure of each joint 1..n there (δ̂_i or o_i(Ω_K)), ρ-units × m².
    pub measure: Vec<Vec<f64>>,
    /// Per sample and joint i, each link's share of that measure as a fraction, links i..=n,
    /// rounded to 1e-4 (as the scene's `joints[].link_share` at the start).
    pub link_share: Vec<Vec<Vec<f64>>>,
}

/// A marked point of the cost over the loops.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MarkView {
    /// `worst`, `best`, `local-max` or `local-min`.
    pub kind: &'static str,
    /// The loop (0-based index into `loops`).
    pub r#loop: usize,
    /// Its arc-length position, rad.
    pub arc: f64,
    /// The cost there, ρ-units × m².
    pub cost: f64,
    /// Whether it is an arc end at a joint limit.
    pub at_limit: bool,
    /// The configuration, rad or m.
    pub q: Vec<f64>,
}

/// The self-motion of a view.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SelfMotionView {
    /// The cost in words (`Σ_i δ̂_i`, `δ̂_5`).
    pub cost_name: String,
    /// `pose`, `position` or `plane`.
    pub task: &'static str,
    /// The cost at the start projected onto the task.
    pub start_cost: f64,
    /// The loops (the one through the start first).
    pub loops: Vec<LoopView>,
    /// Worst, best and the interior local extrema.
    pub marks: Vec<MarkView>,
}

fn mark(kind: &'static str, p: &LoopPoint) -> MarkView {
    MarkView { kind, r#loop: p.loop_index, arc: p.arc, cost: p.value, at_limit: p.at_limit, q: p.q.clone() }
}

fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// Traces the self-motion of `task` through `start` (every loop with `all_loops`) and samples it.
pub(super) fn self_motion(
    model: &Model,
    start: &[f64],
    task: &Task,
    cost_spec: &CostSpec,
    all_loops: bool,
) -> Result<SelfMotionView> {
    let chain = model.chain();
    let cost = cost_spec.build(model)?;
    let sm = resolve::self_motion(chain, task, &cost, start, all_loops)?;
    let objects = model.link_objects(cost_spec.measure.weighting, cost_spec.measure.mesh_policy)?;
    let mut frames = Frames::new(chain);
    let mut loops = Vec::new();
    for a in &sm.extrema.loops {
        let points = &a.trace.points;
        let count = points.len().min(MAX_SAMPLES);
        let picks: Vec<usize> = match count {
            0 => Vec::new(),
            1 => vec![0],
            c => (0..c).map(|s| s * (points.len() - 1) / (c - 1)).collect(),
        };
        let mut view = LoopView {
            closed: a.trace.closed,
            length: a.trace.length,
            feasible_fraction: a.feasible_fraction,
            arcs: resolve::sorted_arcs(a),
            arc: Vec::new(),
            cost: Vec::new(),
            q: Vec::new(),
            poses: Vec::new(),
            q_error: Vec::new(),
            measure: Vec::new(),
            link_share: Vec::new(),
        };
        for &s in &picks {
            let q = &points[s];
            frames.update(chain, q)?;
            view.arc.push(a.trace.arc[s]);
            view.cost.push(cost.checked_value(&frames)?);
            view.poses.push(
                frames
                    .link_poses()
                    .iter()
                    .flat_map(|t| {
                        let p = super::Pose::from(t);
                        p.p.into_iter().chain(p.r).map(round6).collect::<Vec<_>>()
                    })
                    .collect(),
            );
            let errors = analysis::joint_errors(&model.robot, q, &cost_spec.measure.failure)?.errors;
            let shares = super::link_shares(&frames, &objects.moments, &cost_spec.measure, &errors)?;
            let (measure, fractions) = super::per_joint(&shares);
            view.measure.push(measure);
            view.link_share.push(fractions);
            view.q_error.push(errors.value);
            view.q.push(q.clone());
        }
        loops.push(view);
    }
    let e = &sm.extrema;
    let marks = e
        .worst
        .iter()
        .map(|p| mark("worst", p))
        .chain(e.best.iter().map(|p| mark("best", p)))
        .chain(e.loops.iter().flat_map(|a| a.local_maxima.iter().map(|p| mark("local-max", p))))
        .chain(e.loops.iter().flat_map(|a| a.local_minima.iter().map(|p| mark("local-min", p))))
        .collect();
    Ok(SelfMotionView {
        cost_name: cost_spec.describe(),
        task: task.kind.as_str(),
        start_cost: sm.start_cost,
        loops,
        marks,
    })
}
