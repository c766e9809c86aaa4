//! `faultline track`: follow a hand path (poses over time, from a CSV file) while the
//! self-motion minimises (or maximises, or holds) a failure cost; the joint trajectory,
//! the cost and the task error at every pose.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use super::plot::{self, Curve, Mark, MarkKind, Panel, PALETTE};

use faultline_kinematics::Frames;
use faultline_redundancy::{
    project_onto_task, track, Direction, GpOptions, ProjectionOptions, ProjectionScratch, Task, TaskKind,
    TrackMethod, TrackOptions, TrackStop,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use serde::Serialize;

use super::common::{CliError, CliResult, RobotArgs};
use super::cost::{CostArgs, TaskArg};

/// How the redundancy is resolved along the path, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum TrackMethodArg {
    /// Gradient projection: Newton onto each pose, then up to 10 optimisation steps.
    #[default]
    GradientProjection,
    /// Extended Jacobian: the critical point Nᵀ∇f = 0 followed pose to pose by Newton.
    ExtendedJacobian,
    /// Augmented Jacobian: the cost held at its START value as an extra task row.
    AugmentedJacobian,
}

impl TrackMethodArg {
    /// The name used in output.
    pub fn as_str(self) -> &'static str {
        match self {
            TrackMethodArg::GradientProjection => "gradient-projection",
            TrackMethodArg::ExtendedJacobian => "extended-jacobian",
            TrackMethodArg::AugmentedJacobian => "augmented-jacobian",
        }
    }

    fn method(self) -> TrackMethod {
        match self {
            TrackMethodArg::GradientProjection => TrackMethod::GradientProjection { steps_per_pose: 10 },
            TrackMethodArg::ExtendedJacobian => TrackMethod::Extended,
            TrackMethodArg::AugmentedJacobian => TrackMethod::Augmented,
        }
    }
}

/// Arguments of `faultline track`.
#[derive(Debug, Clone, clap::Args)]
pub struct TrackArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Start configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// The hand path: a CSV with header `t,x,y,z` (position and plane tasks) or
    /// `t,x,y,z,roll,pitch,yaw` (pose task), one pose per row (s, m, rad; base frame).
    #[arg(long)]
    path: PathBuf,
    /// What the hand keeps: `pose` (6 rows), `position` (3) or `plane` (x, y: 2).
    #[arg(long, value_enum, default_value_t = TaskArg::Pose)]
    task: TaskArg,
    #[command(flatten)]
    cost: CostArgs,
    /// Minimise the cost along the path (the default).
    #[arg(long, conflicts_with = "worst")]
    best: bool,
    /// Maximise the cost along the path.
    #[arg(long)]
    worst: bool,
    /// `gradient-projection`, `extended-jacobian` or `augmented-jacobian`.
    #[arg(long, value_enum, default_value_t = TrackMethodArg::GradientProjection)]
    method: TrackMethodArg,
    /// Print JSON instead of CSV.
    #[arg(long)]
    json: bool,
    /// Also write the cost and the task error against time as an SVG.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// One pose of the trajectory (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct SampleOut {
    /// The path's time stamp, as given (s).
    pub t: f64,
    /// The configuration (rad or m), inside the limits.
    pub q: Vec<f64>,
    /// The cost there (ρ-units × m²).
    pub cost: f64,
    /// ‖task error‖ (m and rad over the task rows).
    pub task_error: f64,
}

/// The JSON of `faultline track --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct TrackOut {
    /// The chain's name.
    pub robot: String,
    /// `gradient-projection`, `extended-jacobian` or `augmented-jacobian`.
    pub method: &'static str,
    /// `pose`, `position` or `plane`.
    pub task: &'static str,
    /// `completed` (every pose reached), `failed` (the Newton solve of the extended or
    /// augmented method failed at a pose) or `singular` (a kinematic singularity).
    pub stop: &'static str,
    /// One entry per pose reached, in path order.
    pub samples: Vec<SampleOut>,
    /// The path row (1-based, header excluded) where tracking stopped; null if completed.
    pub stopped_at: Option<usize>,
    /// Why the Newton solve failed there (`algorithmic-singularity`, `artificial-singularity`,
    /// `kinematic-singularity`, `joint-limit`, `not-converged`); null otherwise.
    pub outcome: Option<&'static str>,
    /// `best` or `worst` (gradient projection and the extended method's first optimisation).
    pub direction: &'static str,
    /// The cost in words (`Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`).
    pub cost_name: String,
    /// The chain's degrees of freedom (for the CSV header).
    #[serde(skip)]
    pub dof: usize,
}

/// Reads a path CSV: the time stamps and the poses, or [`CliError::BadPath`] naming the line.
pub fn read_path(path: &Path, kind: TaskKind) -> CliResult<(Vec<f64>, Vec<Isometry3<f64>>)> {
    let shown = path.display().to_string();
    let bad = |line: usize, problem: String| CliError::BadPath { path: shown.clone(), line, problem };
    let text = faultline_kinematics::read::read_text_limited(path)
        .map_err(|source| CliError::PathUnreadable { path: shown.clone(), source })?;
    let header: &[&str] = match kind {
        TaskKind::Pose => &["t", "x", "y", "z", "roll", "pitch", "yaw"],
        TaskKind::Position | TaskKind::Plane => &["t", "x", "y", "z"],
    };
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let Some((hl, h)) = lines.next() else {
        return Err(bad(1, format!("empty file; expected the header {}", header.join(","))).into());
    };
    let cells: Vec<&str> = h.split(',').map(str::trim).collect();
    if cells != header {
        return Err(bad(
            hl + 1,
            format!("header '{}' should be '{}' for a {} task", h.trim(), header.join(","), kind.as_str()),
        )
        .into());
    }
    let (mut times, mut poses) = (Vec::new(), Vec::new());
    for (i, l) in lines {
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != header.len() {
            return Err(
                bad(i + 1, format!("{} columns, the header has {}", cells.len(), header.len())).into()
            );
        }
        let mut v = Vec::with_capacity(cells.len());
        for (c, name) in cells.iter().zip(header) {
            match c.parse::<f64>() {
                Ok(x) if x.is_finite() => v.push(x),
                _ => return Err(bad(i + 1, format!("{name} '{c}' is not a finite number")).into()),
            }
        }
        let rotation = if kind == TaskKind::Pose {
            UnitQuaternion::from_euler_angles(v[4], v[5], v[6])
        } else {
            UnitQuaternion::identity()
        };
        times.push(v[0]);
        poses.push(Isometry3::from_parts(Translation3::new(v[1], v[2], v[3]), rotation));
    }
    if poses.is_empty() {
        return Err(bad(hl + 1, "no pose after the header".into()).into());
    }
    Ok((times, poses))
}

/// Computes `faultline track`'s report.
pub fn compute(args: &TrackArgs) -> CliResult<TrackOut> {
    let model = args.robot.model()?;
    let chain = model.chain();
    let start = model.robot.parse_q(&args.q)?;
    let kind = args.task.kind();
    let (times, poses) = read_path(&args.path, kind)?;
    let cost = args.cost.cost(&model)?;
    let direction = if args.worst { Direction::Worst } else { Direction::Best };
    let options = TrackOptions {
        method: args.method.method(),
        gp: GpOptions { direction, ..GpOptions::default() },
        ..TrackOptions::default()
    };
    // START onto the first pose first, so that the augmented method holds the cost of a
    // configuration on the path (the other methods project it themselves).
    let mut first = start.clone();
    let mut frames = Frames::new(chain);
    let mut scratch = ProjectionScratch::new(chain.dof());
    let task = Task::new(kind, poses[0]);
    project_onto_task(chain, &task, &mut first, &mut frames, &mut scratch, &ProjectionOptions::default())?;
    let traj = track(chain, kind, &poses, &cost, &first, &options)?;
    let (stop, stopped_at, outcome) = match &traj.stop {
        TrackStop::Completed => ("completed", None, None),
        TrackStop::Failed { index, outcome } => ("failed", Some(index + 1), Some(outcome.as_str())),
        TrackStop::Singular { index } => ("singular", Some(index + 1), None),
    };
    Ok(TrackOut {
        robot: chain.name.clone(),
        method: args.method.as_str(),
        task: kind.as_str(),
        stop,
        samples: (0..traj.q.len())
            .map(|k| SampleOut {
                t: times[k],
                q: traj.q[k].clone(),
                cost: traj.value[k],
                task_error: traj.task_error[k],
            })
            .collect(),
        stopped_at,
        outcome,
        direction: direction.as_str(),
        cost_name: args.cost.describe(),
        dof: chain.dof(),
    })
}

/// The trajectory as CSV: header `t,q1..qn,cost,task_error`, one row per pose reached.
pub fn csv(r: &TrackOut, n: usize) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    let qs: Vec<String> = (1..=n).map(|i| format!("q{i}")).collect();
    writeln!(s, "t,{},cost,task_error", qs.join(","))?;
    for p in &r.samples {
        let q: Vec<String> = p.q.iter().map(|v| format!("{v:?}")).collect();
        writeln!(s, "{:?},{},{:?},{:?}", p.t, q.join(","), p.cost, p.task_error)?;
    }
    Ok(s)
}

/// Writes `--plot`: the cost (top) and the task error (bottom, logarithmic) at each pose
/// reached, against the path's time stamps.
pub fn write_plot(path: &Path, r: &TrackOut) -> CliResult<()> {
    let cost: Vec<(f64, f64)> = r.samples.iter().map(|p| (p.t, p.cost)).collect();
    let error: Vec<(f64, f64)> = r.samples.iter().map(|p| (p.t, p.task_error)).collect();
    let mut marks = Vec::new();
    if let Some(first) = cost.first() {
        marks.push(Mark { x: first.0, y: first.1, kind: MarkKind::Start });
    }
    let pick = |better: fn(f64, f64) -> bool| {
        cost.iter().copied().reduce(|a, b| if better(b.1, a.1) { b } else { a })
    };
    if let Some(w) = pick(|b, a| b > a) {
        marks.push(Mark { x: w.0, y: w.1, kind: MarkKind::Worst });
    }
    if let Some(b) = pick(|b, a| b < a) {
        marks.push(Mark { x: b.0, y: b.1, kind: MarkKind::Best });
    }
    let max_error = r.samples.iter().map(|p| p.task_error).fold(0.0, f64::max);
    let panels = [
        Panel {
            title: format!("{} along the path ({}, {})", r.cost_name, r.method, r.direction),
            x_desc: "t (s)".into(),
            y_desc: format!("{} (ρ-units × m²)", r.cost_name),
            log_y: false,
            curves: vec![Curve { label: None, points: cost, color: PALETTE[0], width: 2 }],
            marks,
        },
        Panel {
            title: "task error".into(),
            x_desc: "t (s)".into(),
            y_desc: "‖task error‖ (m and rad)".into(),
            log_y: true,
            curves: vec![Curve { label: None, points: error, color: PALETTE[1], width: 2 }],
            marks: Vec::new(),
        },
    ];
    let stop = match r.stopped_at {
        Some(row) => format!("stopped at path row {row} ({})", r.stop),
        None => "completed".into(),
    };
    let caption = vec![format!(
        "{} on {}, task {}: {} poses reached, {stop}; largest task error {max_error:.2e} (errors of 0 are drawn at the axis' foot).",
        r.cost_name,
        r.robot,
        r.task,
        r.samples.len()
    )];
    plot::write_panels(path, &panels, &caption)
}

/// Runs `faultline track` and returns what to print (a stop before the path's end is
/// reported on stderr after the CSV rows reached).
pub fn run(args: &TrackArgs) -> CliResult<String> {
    let report = compute(args)?;
    super::finite::check(&report)?;
    if let Some(path) = &args.plot {
        write_plot(path, &report)?;
        eprintln!("wrote {}", path.display());
    }
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    if let Some(row) = report.stopped_at {
        eprintln!(
            "note: tracking stopped at path row {row} ({}{}); the CSV holds the {} poses before",
            report.stop,
            report.outcome.map(|o| format!(": {o}")).unwrap_or_default(),
            report.samples.len()
        );
    }
    Ok(csv(&report, report.dof)?)
}
