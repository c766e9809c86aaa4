//! `faultline self-motion`: the self-motion loop through START (or every loop of its task
//! value), how much of it lies inside the joint limits, and the global worst and best of a
//! failure cost over it with every interior local extremum.

use std::fmt::Write;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Duration;

use faultline::resolve::{self, ProfilePoint, SelfMotion};
use faultline_redundancy::LoopPoint;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use super::common::{CliResult, RobotArgs};
use super::cost::{CostArgs, TaskArgs};
use super::format;
use super::optimize::qrow;
use super::plot::{self, Mark, MarkKind, Panel, PALETTE};

/// Arguments of `faultline self-motion`.
#[derive(Debug, Clone, clap::Args)]
pub struct SelfMotionArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Start configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    #[command(flatten)]
    task: TaskArgs,
    #[command(flatten)]
    cost: CostArgs,
    /// Search every loop of START's task value (multi-start IK), not only the one through START.
    #[arg(long)]
    all_loops: bool,
    #[command(flatten)]
    criterion: super::clearance::CriterionArgs,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also write the cost against arc length along each loop as an SVG, the global and
    /// local extrema marked (the paper's Fig. 5, right, for any robot).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// One traced loop in `faultline self-motion --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct LoopOut {
    /// Whether the trace came back to its first point.
    pub closed: bool,
    /// Arc length of the loop in joint space (rad, or m for prismatic joints).
    pub length: f64,
    /// Fraction of the length inside the joint limits (0..1).
    pub feasible_fraction: f64,
    /// Number of traced points.
    pub points: usize,
    /// The arcs inside the limits as [start, end] arc-length positions along the loop (rad).
    pub arcs: Vec<[f64; 2]>,
    /// Per joint, how many turns of 2π a revolute joint makes around the loop.
    pub winding: Vec<i64>,
}

/// A configuration on a loop with its cost (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct PointOut {
    /// The configuration (rad or m), inside the limits.
    pub q: Vec<f64>,
    /// The cost there (ρ-units × m²).
    pub cost: f64,
    /// The loop it lies on: an index into `loops` (0-based).
    pub r#loop: usize,
    /// Whether it is the end of an arc at a joint limit rather than an interior extremum.
    pub at_limit: bool,
    /// Its arc-length position along the loop (rad).
    pub arc: f64,
}

impl From<&LoopPoint> for PointOut {
    fn from(p: &LoopPoint) -> Self {
        PointOut { q: p.q.clone(), cost: p.value, r#loop: p.loop_index, at_limit: p.at_limit, arc: p.arc }
    }
}

/// The JSON of `faultline self-motion --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct SelfMotionOut {
    /// The chain's name.
    pub robot: String,
    /// `pose`, `position` or `plane`.
    pub task: &'static str,
    /// The loops traced (the one through START first).
    pub loops: Vec<LoopOut>,
    /// The largest cost over every configuration of the loops inside the limits (null if none is).
    pub worst: Option<PointOut>,
    /// The smallest cost over every configuration of the loops inside the limits.
    pub best: Option<PointOut>,
    /// Every interior local minimum inside the limits.
    pub local_minima: Vec<PointOut>,
    /// Every interior local maximum inside the limits.
    pub local_maxima: Vec<PointOut>,
    /// The cost at START projected onto the task (ρ-units × m²).
    pub start_cost: f64,
    /// The cost in words (`Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`).
    pub cost_name: String,
    /// The failure spec as given.
    pub failure: String,
    /// `euclidean` or `path-length`.
    pub phi: &'static str,
    /// The target tool position (m, base frame).
    pub target_position: [f64; 3],
    /// The cost at every traced point of each loop (filled for `--plot` only).
    #[serde(skip)]
    pub profiles: Vec<Vec<ProfilePoint>>,
}

/// A spinner on stderr that appears only after a second, and only when `enabled`.
fn spinner(enabled: bool) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    if let Ok(style) = ProgressStyle::with_template("{spinner} {elapsed} {msg}") {
        bar.set_style(style);
    }
    if enabled {
        let b = bar.clone();
        std::thread::spawn(move || {
            std::thread::sleep(Duration::from_secs(1));
            if !b.is_finished() {
                b.set_draw_target(ProgressDrawTarget::stderr());
                b.enable_steady_tick(Duration::from_millis(100));
            }
        });
    }
    bar
}

/// Computes `faultline self-motion`'s report; `progress` shows a spinner on stderr after a second.
pub fn compute(args: &SelfMotionArgs, progress: bool) -> CliResult<SelfMotionOut> {
    let model = args.robot.model()?;
    let chain = model.chain();
    let start = model.robot.parse_q(&args.q)?;
    let task = args.task.task(&model.robot, &start)?;
    if let Some(out) =
        super::clearance::self_motion(&args.criterion, &model, &task, &start, &args.cost, args.all_loops)?
    {
        return Ok(out);
    }
    let cost = args.cost.cost(&model)?;
    let bar = spinner(progress);
    bar.set_message(if args.all_loops {
        "searching every loop (multi-start IK) and analysing them"
    } else {
        "tracing and analysing the loop through START"
    });
    let SelfMotion { extrema, start_cost, .. } =
        resolve::self_motion(chain, &task, &cost, &start, args.all_loops)?;
    let analyses = &extrema.loops;
    let profiles = match args.plot {
        Some(_) => {
            analyses.iter().map(|a| resolve::loop_profile(chain, &cost, a)).collect::<Result<_, _>>()?
        }
        None => Vec::new(),
    };
    bar.finish_and_clear();
    let worst = extrema.worst.as_ref().map(PointOut::from);
    let best = extrema.best.as_ref().map(PointOut::from);
    let t = task.target.translation.vector;
    Ok(SelfMotionOut {
        robot: chain.name.clone(),
        task: task.kind.as_str(),
        loops: analyses
            .iter()
            .map(|a| LoopOut {
                closed: a.trace.closed,
                length: a.trace.length,
                feasible_fraction: a.feasible_fraction,
                points: a.trace.points.len(),
                arcs: resolve::sorted_arcs(a),
                winding: a.trace.winding.clone(),
            })
            .collect(),
        worst,
        best,
        local_minima: analyses.iter().flat_map(|a| a.local_minima.iter().map(PointOut::from)).collect(),
        local_maxima: analyses.iter().flat_map(|a| a.local_maxima.iter().map(PointOut::from)).collect(),
        start_cost,
        cost_name: args.cost.describe(),
        failure: args.cost.failure.clone(),
        phi: args.cost.phi.kind().as_str(),
        target_position: [t.x, t.y, t.z],
        profiles,
    })
}

/// Writes `--plot`: each loop's cost against arc length (inside the limits in colour,
/// outside thin and grey), the global worst and best, the local extrema and the start marked.
pub fn write_plot(path: &Path, r: &SelfMotionOut) -> CliResult<()> {
    let mut curves = Vec::new();
    for (i, profile) in r.profiles.iter().enumerate() {
        let pts: Vec<(f64, f64, bool)> = profile.iter().map(|p| (p.arc, p.cost, p.feasible)).collect();
        curves.extend(plot::split_by_feasibility(
            &pts,
            PALETTE[i % PALETTE.len()],
            Some(format!("loop {i}")),
        ));
    }
    // the extrema are on loop `r#loop` at arc position `arc` (modulo the loop's length)
    let at = |p: &PointOut, kind| {
        let length = r.loops.get(p.r#loop).map_or(f64::INFINITY, |l| l.length);
        Mark { x: if p.arc > length { p.arc - length } else { p.arc }, y: p.cost, kind }
    };
    let mut marks: Vec<Mark> = Vec::new();
    marks.extend(r.local_minima.iter().map(|p| at(p, MarkKind::LocalMin)));
    marks.extend(r.local_maxima.iter().map(|p| at(p, MarkKind::LocalMax)));
    marks.extend(r.worst.iter().map(|p| at(p, MarkKind::Worst)));
    marks.extend(r.best.iter().map(|p| at(p, MarkKind::Best)));
    marks.push(Mark { x: 0.0, y: r.start_cost, kind: MarkKind::Start });
    let panel = Panel {
        title: format!("{} over the self-motion of {}", r.cost_name, r.robot),
        x_desc: "arc length along the loop (rad, joint space)".into(),
        y_desc: if r.phi == "clearance" {
            r.cost_name.clone()
        } else {
            format!("{} (ρ-units × m²)", r.cost_name)
        },
        log_y: false,
        curves,
        marks,
    };
    let mut caption = vec![format!(
        "{} under {} (phi {}), task {} at {} m; {} loop(s). Thick: inside the joint limits; thin grey: outside. ▲ worst, ▼ best (with values), small ▲/▼ local maxima/minima, ● START projected onto the task (arc 0 of loop 0).",
        r.cost_name,
        r.failure,
        r.phi,
        r.task,
        format::vector3(&r.target_position, 4, 0),
        r.loops.len()
    )];
    if r.phi == "clearance" {
        caption.push(
            "The cost is minus the worst joint's clearance (m) along its failure motion; where a motion touches, it is 1 − t of the first contact instead (in (0, 1]: any contact ranks above any clearance).".into(),
        );
    }
    if let (Some(w), Some(b)) = (&r.worst, &r.best) {
        caption.push(format!(
            "worst {:.6e} on loop {}, best {:.6e} on loop {}{}; start {:.6e}.",
            w.cost,
            w.r#loop,
            b.cost,
            b.r#loop,
            if r.phi == "clearance" { String::new() } else { format!(", ratio {:.3}", w.cost / b.cost) },
            r.start_cost
        ));
    } else {
        caption.push("no configuration of the loops lies inside the joint limits".into());
    }
    plot::write_panels(path, &[panel], &caption)
}

/// The table of a report.
pub fn table(r: &SelfMotionOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    writeln!(
        s,
        "robot {} — {} ({}, phi {}) over the self-motion — task {} at {}",
        r.robot,
        r.cost_name,
        r.failure,
        r.phi,
        r.task,
        format::vector3(&r.target_position, 4, 0)
    )?;
    writeln!(
        s,
        "\n{:>4} {:>7} {:>10} {:>9} {:>7}  arcs inside the limits",
        "loop", "closed", "length", "feasible", "points"
    )?;
    for (i, l) in r.loops.iter().enumerate() {
        let arcs: Vec<String> = l.arcs.iter().map(|a| format!("[{:.4}, {:.4}]", a[0], a[1])).collect();
        writeln!(
            s,
            "{:>4} {:>7} {:>10.4} {:>8.1}% {:>7}  {}",
            i,
            if l.closed { "yes" } else { "no" },
            l.length,
            100.0 * l.feasible_fraction,
            l.points,
            if arcs.is_empty() { "none".to_string() } else { arcs.join(" ") }
        )?;
    }
    let scale = format::scale_of(
        r.worst.iter().chain(&r.best).map(|p| &p.cost).chain(std::iter::once(&r.start_cost)),
    );
    writeln!(s, "\n{:<10} {:>14} {:>4} {:>8}  q", "", "cost", "loop", "at limit")?;
    let mut row = |name: &str, p: &PointOut| {
        writeln!(
            s,
            "{:<10} {} {:>4} {:>8}  {}",
            name,
            format::sci(p.cost, scale, 6, 14),
            p.r#loop,
            if p.at_limit { "yes" } else { "no" },
            qrow(&p.q)
        )
    };
    if let Some(p) = &r.worst {
        row("worst", p)?;
    }
    if let Some(p) = &r.best {
        row("best", p)?;
    }
    for p in &r.local_maxima {
        row("local max", p)?;
    }
    for p in &r.local_minima {
        row("local min", p)?;
    }
    writeln!(s, "\nstart cost {}", format::sci(r.start_cost, scale, 6, 0))?;
    if r.worst.is_none() {
        writeln!(s, "no configuration of the loop lies inside the joint limits")?;
    }
    Ok(s)
}

/// Runs `faultline self-motion` and returns what to print.
pub fn run(args: &SelfMotionArgs) -> CliResult<String> {
    let report = compute(args, !args.json && std::io::stderr().is_terminal())?;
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
