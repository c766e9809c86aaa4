//! `faultline optimize`: the best (or worst) configuration for a failure cost that the
//! self-motion reaches from START while the hand keeps its task.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use faultline::resolve::{self, OptimizeMethod, Optimized};
use faultline_redundancy::Direction;
use serde::Serialize;

use super::common::{CliResult, RobotArgs};
use super::cost::{CostArgs, TaskArgs};
use super::format;
use super::plot::{self, Curve, Mark, MarkKind, Panel, PALETTE};

/// How the self-motion is resolved, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum OptimizeMethodArg {
    /// Liégeois's gradient projection with Newton re-projection onto the task.
    #[default]
    GradientProjection,
    /// Gradient projection near the optimum, then Newton on Baillieul's [e; Nᵀ∇f] = 0.
    ExtendedJacobian,
}

impl OptimizeMethodArg {
    /// The library's method.
    pub fn method(self) -> OptimizeMethod {
        match self {
            OptimizeMethodArg::GradientProjection => OptimizeMethod::GradientProjection,
            OptimizeMethodArg::ExtendedJacobian => OptimizeMethod::ExtendedJacobian,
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
    #[arg(long, value_enum, default_value_t = OptimizeMethodArg::GradientProjection)]
    method: OptimizeMethodArg,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write the cost per iteration as an SVG.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    criterion: super::clearance::CriterionArgs,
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
    /// The start, the configuration reached, their costs, the task error, the projected
    /// gradient, iterations, stop, active limits and the extended Jacobian's outcome.
    #[serde(flatten)]
    pub result: Optimized,
    /// The cost in words (`Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`).
    pub cost_name: String,
    /// The failure spec as given.
    pub failure: String,
    /// `euclidean` or `path-length`.
    pub phi: &'static str,
    /// The target tool position (m, base frame).
    pub target_position: [f64; 3],
    /// Whether the target was given (`--xyz`), so that START was projected onto it (for the table).
    #[serde(skip)]
    pub explicit_target: bool,
}

/// Computes `faultline optimize`'s report.
pub fn compute(args: &OptimizeArgs) -> CliResult<OptimizeOut> {
    let model = args.robot.model()?;
    let chain = model.chain();
    let start = model.robot.parse_q(&args.q)?;
    let task = args.task.task(&model.robot, &start)?;
    let direction = if args.worst { Direction::Worst } else { Direction::Best };
    let (result, cost_name) =
        match args.criterion.clearance(&model.robot, &args.cost.failure, super::clearance::SOFTMIN)? {
            Some(c) => (
                faultline::clearances::optimize(chain, &task, &c, &start, direction)?,
                super::clearance::COST_NAME.to_string(),
            ),
            None => {
                let cost = args.cost.cost(&model)?;
                (
                    resolve::optimize(chain, &task, &cost, &start, direction, args.method.method())?,
                    args.cost.describe(),
                )
            }
        };
    let t = task.target.translation.vector;
    Ok(OptimizeOut {
        robot: chain.name.clone(),
        method: args.method.method().as_str(),
        direction: direction.as_str(),
        task: task.kind.as_str(),
        result,
        cost_name,
        failure: args.cost.failure.clone(),
        phi: if args.criterion.criterion == super::clearance::CriterionArg::Clearance {
            "clearance"
        } else {
            args.cost.phi.kind().as_str()
        },
        target_position: [t.x, t.y, t.z],
        explicit_target: args.task.target.xyz.is_some(),
    })
}

/// A row of joint values as `[a, b, ...]` with 6 decimals.
pub fn qrow(q: &[f64]) -> String {
    let cells: Vec<String> = q.iter().map(|v| format::fixed(*v, 0.0, 6, 0)).collect();
    format!("[{}]", cells.join(", "))
}

/// The table of a report.
pub fn table(out: &OptimizeOut) -> Result<String, std::fmt::Error> {
    let (r, o) = (out, &out.result);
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
    let scale = o.start_cost.abs().max(o.cost.abs());
    writeln!(s, "\n{:<8} {:>14}  q", "", "cost")?;
    writeln!(s, "{:<8} {}  {}", "start", format::sci(o.start_cost, scale, 6, 14), qrow(&o.start_q))?;
    writeln!(s, "{:<8} {}  {}", r.direction, format::sci(o.cost, scale, 6, 14), qrow(&o.q))?;
    let change = if o.start_cost != 0.0 { 100.0 * (o.cost - o.start_cost) / o.start_cost.abs() } else { 0.0 };
    writeln!(s, "\nchange {change:+.2} % — stop {} after {} iterations", o.stop, o.iterations)?;
    writeln!(
        s,
        "task error {} — projected gradient {}",
        format::sci(o.task_error, 0.0, 2, 0),
        format::sci(o.projected_gradient_norm, 0.0, 2, 0)
    )?;
    if !o.active_limits.is_empty() {
        let j: Vec<String> = o.active_limits.iter().map(|j| j.to_string()).collect();
        writeln!(s, "joints at a limit: {}", j.join(", "))?;
    }
    if r.explicit_target {
        writeln!(s, "start cost: at START projected onto the target (q above: START as given)")?;
    }
    if let Some(outcome) = o.extended_outcome {
        writeln!(s, "extended Jacobian: {outcome}")?;
    }
    Ok(s)
}

/// Writes `--plot`: the cost after each accepted iteration (0: START projected onto the task).
pub fn write_plot(path: &Path, out: &OptimizeOut) -> CliResult<()> {
    let o = &out.result;
    let points: Vec<(f64, f64)> = o.history.iter().enumerate().map(|(k, &f)| (k as f64, f)).collect();
    let last = points.last().copied().unwrap_or((0.0, o.cost));
    let end = if out.direction == "worst" { MarkKind::Worst } else { MarkKind::Best };
    let panel = Panel {
        title: format!("{} of {} on {} by {}", out.direction, out.cost_name, out.robot, out.method),
        x_desc: "iteration (0: START projected onto the task)".into(),
        y_desc: if out.phi == "clearance" {
            out.cost_name.clone()
        } else {
            format!("{} (ρ-units × m²)", out.cost_name)
        },
        log_y: false,
        curves: vec![Curve { label: None, points, color: PALETTE[0], width: 2 }],
        marks: vec![
            Mark { x: 0.0, y: o.start_cost, kind: MarkKind::Start },
            Mark { x: last.0, y: last.1, kind: end },
        ],
    };
    let change = if o.start_cost != 0.0 { 100.0 * (o.cost - o.start_cost) / o.start_cost.abs() } else { 0.0 };
    let caption = vec![format!(
        "{} under {} (phi {}), task {} at {} m: {:.6e} at START, {:.6e} after {} iterations ({change:+.2} %), stop {}.",
        out.cost_name,
        out.failure,
        out.phi,
        out.task,
        format::vector3(&out.target_position, 4, 0),
        o.start_cost,
        o.cost,
        o.iterations,
        o.stop
    )];
    plot::write_panels(path, &[panel], &caption)
}

/// Runs `faultline optimize` and returns what to print.
pub fn run(args: &OptimizeArgs) -> CliResult<String> {
    let report = compute(args)?;
    super::finite::check(&report)?;
    if let Some(path) = &args.plot {
        write_plot(path, &report)?;
        eprintln!("wrote {}", path.display());
    }
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    Ok(table(&report)?)
}
