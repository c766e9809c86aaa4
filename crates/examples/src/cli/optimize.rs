//! `faultline optimize`: the best (or worst) configuration for a failure cost that the
//! self-motion reaches from START while the hand keeps its task.

use std::fmt::Write;

use faultline_kinematics::Frames;
use faultline_redundancy::{optimize, polish_extended, Direction, GpOptions, NewtonOptions};
use serde::Serialize;

use super::common::{CliResult, RobotArgs};
use super::cost::{CostArgs, TaskArgs};
use super::format;

/// How the self-motion is resolved, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum OptimizeMethod {
    /// Liégeois's gradient projection with Newton re-projection onto the task.
    #[default]
    GradientProjection,
    /// Gradient projection near the optimum, then Newton on Baillieul's [e; Nᵀ∇f] = 0.
    ExtendedJacobian,
}

impl OptimizeMethod {
    /// The name used in output.
    pub fn as_str(self) -> &'static str {
        match self {
            OptimizeMethod::GradientProjection => "gradient-projection",
            OptimizeMethod::ExtendedJacobian => "extended-jacobian",
        }
    }
}

/// Arguments of `faultline optimize`.
#[derive(Debug, Clone, clap::Args)]
#[command(group(clap::ArgGroup::new("direction").required(true).args(["best", "worst"])))]
pub struct OptimizeArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Start configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    #[command(flatten)]
    task: TaskArgs,
    #[command(flatten)]
    cost: CostArgs,
    /// Minimise the cost.
    #[arg(long)]
    best: bool,
    /// Maximise the cost.
    #[arg(long)]
    worst: bool,
    /// `gradient-projection` or `extended-jacobian`.
    #[arg(long, value_enum, default_value_t = OptimizeMethod::GradientProjection)]
    method: OptimizeMethod,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The JSON of `faultline optimize --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct OptimizeOut {
    /// The chain's name.
    pub robot: String,
    /// `gradient-projection` or `extended-jacobian`.
    pub method: &'static str,
    /// `best` (minimised) or `worst` (maximised).
    pub direction: &'static str,
    /// `pose`, `position` or `plane`.
    pub task: &'static str,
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
    /// Iterations taken (gradient-projection steps, plus Newton steps for extended-jacobian).
    pub iterations: usize,
    /// Why it stopped: `converged`, `joint-limit`, `singular`, `max-iterations` or `stalled`.
    pub stop: &'static str,
    /// The cost in words (`Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`).
    pub cost_name: String,
    /// The failure spec as given.
    pub failure: String,
    /// `euclidean` or `path-length`.
    pub phi: &'static str,
    /// The target tool position (m, base frame).
    pub target_position: [f64; 3],
    /// Joints (1..n) held at a limit at the end.
    pub active_limits: Vec<usize>,
    /// extended-jacobian only: the Newton outcome (`solved`, `algorithmic-singularity`,
    /// `kinematic-singularity`, `joint-limit`, `not-converged`, or `skipped` when gradient
    /// projection ended at a joint limit or a singularity); null for gradient-projection.
    pub extended_outcome: Option<&'static str>,
    /// Whether the target was given (`--xyz`), so that START was projected onto it (for the table).
    #[serde(skip)]
    pub explicit_target: bool,
}

/// Computes `faultline optimize`'s report.
pub fn compute(args: &OptimizeArgs) -> CliResult<OptimizeOut> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let start = robot.parse_q(&args.q)?;
    let task = args.task.task(&robot, &start)?;
    let cost = args.cost.cost(&robot)?;
    let direction = if args.worst { Direction::Worst } else { Direction::Best };
    let options = GpOptions { direction, ..GpOptions::default() };
    let opt = optimize(chain, &task, &cost, &start, &options)?;
    let (q, value, iterations, stop, pnorm, extended_outcome) =
        if args.method == OptimizeMethod::ExtendedJacobian {
            let p = polish_extended(chain, &task, &cost, &opt, &NewtonOptions::default())?;
            (p.q, p.value, p.iterations, p.stop, p.projected_gradient_norm, Some(p.outcome))
        } else {
            (opt.q.clone(), opt.value, opt.iterations, opt.stop, opt.projected_gradient_norm, None)
        };
    let frames = Frames::at(chain, &q)?;
    let t = task.target.translation.vector;
    Ok(OptimizeOut {
        robot: chain.name.clone(),
        method: args.method.as_str(),
        direction: direction.as_str(),
        task: task.kind.as_str(),
        start_q: start,
        q,
        start_cost: opt.start_value,
        cost: value,
        task_error: task.error_norm(&frames),
        projected_gradient_norm: pnorm,
        iterations,
        stop: stop.as_str(),
        cost_name: args.cost.describe(),
        failure: args.cost.failure.clone(),
        phi: args.cost.phi.kind().as_str(),
        target_position: [t.x, t.y, t.z],
        active_limits: opt.active_limits,
        extended_outcome,
        explicit_target: args.task.target.xyz.is_some(),
    })
}

/// A row of joint values as `[a, b, ...]` with 6 decimals.
pub fn qrow(q: &[f64]) -> String {
    let cells: Vec<String> = q.iter().map(|v| format::fixed(*v, 0.0, 6, 0)).collect();
    format!("[{}]", cells.join(", "))
}

/// The table of a report.
pub fn table(r: &OptimizeOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    writeln!(
        s,
        "robot {} — {} of {} ({}, phi {}) — task {} at {} — {}",
        r.robot,
        r.direction,
        r.cost_name,
        r.failure,
        r.phi,
        r.task,
        format::vector3(&r.target_position, 4, 0),
        r.method
    )?;
    let scale = r.start_cost.abs().max(r.cost.abs());
    writeln!(s, "\n{:<8} {:>14}  q", "", "cost")?;
    writeln!(s, "{:<8} {}  {}", "start", format::sci(r.start_cost, scale, 6, 14), qrow(&r.start_q))?;
    writeln!(s, "{:<8} {}  {}", r.direction, format::sci(r.cost, scale, 6, 14), qrow(&r.q))?;
    let change = if r.start_cost != 0.0 { 100.0 * (r.cost - r.start_cost) / r.start_cost.abs() } else { 0.0 };
    writeln!(s, "\nchange {change:+.2} % — stop {} after {} iterations", r.stop, r.iterations)?;
    writeln!(
        s,
        "task error {} — projected gradient {}",
        format::sci(r.task_error, 0.0, 2, 0),
        format::sci(r.projected_gradient_norm, 0.0, 2, 0)
    )?;
    if !r.active_limits.is_empty() {
        let j: Vec<String> = r.active_limits.iter().map(|j| j.to_string()).collect();
        writeln!(s, "joints at a limit: {}", j.join(", "))?;
    }
    if r.explicit_target {
        writeln!(s, "start cost: at START projected onto the target (q above: START as given)")?;
    }
    if let Some(o) = r.extended_outcome {
        writeln!(s, "extended Jacobian: {o}")?;
    }
    Ok(s)
}

/// Runs `faultline optimize` and returns what to print.
pub fn run(args: &OptimizeArgs) -> CliResult<String> {
    let report = compute(args)?;
    super::finite::check(&report)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    Ok(table(&report)?)
}
