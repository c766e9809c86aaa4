//! Redundancy resolution of a failure cost while the hand keeps its task: the best (or
//! worst) configuration gradient projection reaches, polished by the extended Jacobian on
//! request, and the self-motion loops with the cost's global and local extrema on them.

use std::str::FromStr;

use faultline_kinematics::{Chain, Frames};
use faultline_redundancy::{
    loops_from, optimize as gradient_projection, polish_extended, self_motion_extrema, wrap_into_limits,
    Direction, ExtremaOptions, FailureCost, GpOptions, LoopAnalysis, LoopPoint, LoopSearchOptions,
    NewtonOptions, SelfMotionExtrema, Task, TraceOptions,
};
use serde::Serialize;

use crate::error::{Error, Result};

/// The direction of its name: `best` (minimise) or `worst` (maximise).
pub fn direction(name: &str) -> Result<Direction> {
    match name {
        "best" => Ok(Direction::Best),
        "worst" => Ok(Direction::Worst),
        other => {
            Err(Error::UnknownName { what: "direction", name: other.to_string(), expected: "best or worst" })
        }
    }
}

/// How [`optimize`] resolves the self-motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OptimizeMethod {
    /// Liégeois's gradient projection with Newton re-projection onto the task.
    #[default]
    GradientProjection,
    /// Gradient projection near the optimum, then Newton on Baillieul's [e; Nᵀ∇f] = 0.
    ExtendedJacobian,
}

impl OptimizeMethod {
    /// The name used in output and arguments (`gradient-projection`, `extended-jacobian`).
    pub fn as_str(self) -> &'static str {
        match self {
            OptimizeMethod::GradientProjection => "gradient-projection",
            OptimizeMethod::ExtendedJacobian => "extended-jacobian",
        }
    }
}

impl FromStr for OptimizeMethod {
    type Err = Error;
    /// `gradient-projection` or `extended-jacobian`.
    fn from_str(name: &str) -> Result<OptimizeMethod> {
        match name {
            "gradient-projection" => Ok(OptimizeMethod::GradientProjection),
            "extended-jacobian" => Ok(OptimizeMethod::ExtendedJacobian),
            other => Err(Error::UnknownName {
                what: "method",
                name: other.to_string(),
                expected: "gradient-projection or extended-jacobian",
            }),
        }
    }
}

/// What [`optimize`] found; the field names are those of `faultline optimize --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Optimized {
    /// The start configuration as given (rad or m).
    pub start_q: Vec<f64>,
    /// The configuration reached (rad or m), inside the limits, on the task.
    pub q: Vec<f64>,
    /// The cost at the start after projecting it onto the task (ρ-units × m²).
    pub start_cost: f64,
    /// The cost at `q` (ρ-units × m²).
    pub cost: f64,
    /// ‖task error‖ at `q` (m and rad over the task rows).
    pub task_error: f64,
    /// ‖(I − J⁺J)∇f‖ at `q` over the joints not held at a limit (cost per rad or m).
    pub projected_gradient_norm: f64,
    /// Iterations taken (gradient-projection steps, plus Newton steps for the extended Jacobian).
    pub iterations: usize,
    /// Why it stopped: `converged`, `joint-limit`, `singular`, `max-iterations` or `stalled`.
    pub stop: &'static str,
    /// Joints (1..n) held at a limit at the end of gradient projection.
    pub active_limits: Vec<usize>,
    /// The extended Jacobian's outcome (`solved`, `algorithmic-singularity`,
    /// `kinematic-singularity`, `joint-limit`, `not-converged`, `skipped`); none for
    /// gradient projection alone.
    pub extended_outcome: Option<&'static str>,
    /// The cost at the start (projected) and after each accepted iteration, in order; with
    /// the extended Jacobian, its solution's cost last (ρ-units × m²).
    pub history: Vec<f64>,
}

/// The best (or worst) configuration of `cost` that the self-motion reaches from `start`
/// while the hand keeps `task`.
pub fn optimize(
    chain: &Chain,
    task: &Task,
    cost: &FailureCost,
    start: &[f64],
    direction: Direction,
    method: OptimizeMethod,
) -> Result<Optimized> {
    let opt =
        gradient_projection(chain, task, cost, start, &GpOptions { direction, ..GpOptions::default() })?;
    let (q, cost_value, iterations, stop, pnorm, extended_outcome) = match method {
        OptimizeMethod::ExtendedJacobian => {
            let p = polish_extended(chain, task, cost, &opt, &NewtonOptions::default())?;
            (p.q, p.value, p.iterations, p.stop, p.projected_gradient_norm, Some(p.outcome))
        }
        OptimizeMethod::GradientProjection => {
            (opt.q.clone(), opt.value, opt.iterations, opt.stop, opt.projected_gradient_norm, None)
        }
    };
    let frames = Frames::at(chain, &q)?;
    let mut history = opt.history;
    if extended_outcome.is_some() {
        history.push(cost_value);
    }
    Ok(Optimized {
        start_q: start.to_vec(),
        task_error: task.error_norm(&frames),
        q,
        start_cost: opt.start_value,
        cost: cost_value,
        projected_gradient_norm: pnorm,
        iterations,
        stop: stop.as_str(),
        active_limits: opt.active_limits,
        extended_outcome,
        history,
    })
}

/// The self-motion through a start and a cost's extrema over it.
#[derive(Debug, Clone, PartialEq)]
pub struct SelfMotion {
    /// The loops analysed (the one through the start first) and the extrema over them; the
    /// start, on its loop and inside the limits, is a candidate too.
    pub extrema: SelfMotionExtrema,
    /// The start projected onto the task.
    pub projected: Vec<f64>,
    /// The cost there.
    pub start_cost: f64,
}

/// The self-motion loop through `start` (or every loop of its task value with
/// `all_loops`: multi-start IK), the arcs inside the limits, and the global worst and best of
/// `cost` over them with every interior local extremum.
pub fn self_motion(
    chain: &Chain,
    task: &Task,
    cost: &FailureCost,
    start: &[f64],
    all_loops: bool,
) -> Result<SelfMotion> {
    let trace = TraceOptions::default();
    let (projected, loops) =
        loops_from(chain, task, start, all_loops, &trace, &LoopSearchOptions::default())?;
    let start_cost = cost.checked_value(&Frames::at(chain, &projected)?)?;
    let options = ExtremaOptions { trace, ..ExtremaOptions::default() };
    let mut extrema = self_motion_extrema(chain, loops, cost, &options)?;
    extrema.include(&LoopPoint::start(projected.clone(), start_cost));
    Ok(SelfMotion { extrema, projected, start_cost })
}

/// A loop's arcs inside the limits as [start, end] arc-length positions, in order along it.
pub fn sorted_arcs(analysis: &LoopAnalysis) -> Vec<[f64; 2]> {
    let mut arcs: Vec<[f64; 2]> = analysis.arcs.iter().map(|r| [r.start, r.end]).collect();
    arcs.sort_by(|x, y| x[0].total_cmp(&y[0]));
    arcs
}

/// One traced point of a self-motion loop with the cost there, for plots and views.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProfilePoint {
    /// Arc-length position along the loop (rad, or m for prismatic joints).
    pub arc: f64,
    /// The cost at the traced configuration (ρ-units × m²).
    pub cost: f64,
    /// Whether the configuration lies on an arc inside the joint limits.
    pub feasible: bool,
}

/// The cost at every traced point of a loop, in order along it, each point evaluated at
/// its 2π-equivalent inside the limits where it has one (as the extrema are: a
/// free-swinging joint's stops depend on it); a closed loop ends with its first point again
/// at arc position `length`, so that the curve closes.
pub fn loop_profile(chain: &Chain, cost: &FailureCost, analysis: &LoopAnalysis) -> Result<Vec<ProfilePoint>> {
    let trace = &analysis.trace;
    let mut frames = Frames::new(chain);
    let mut out = Vec::with_capacity(trace.points.len() + 1);
    for (q, &arc) in trace.points.iter().zip(&trace.arc) {
        let wrapped = wrap_into_limits(chain, q);
        frames.update(chain, wrapped.as_deref().unwrap_or(q))?;
        out.push(ProfilePoint { arc, cost: cost.checked_value(&frames)?, feasible: wrapped.is_some() });
    }
    if let (true, Some(first)) = (trace.closed, out.first().copied()) {
        out.push(ProfilePoint { arc: trace.length, ..first });
    }
    Ok(out)
}
