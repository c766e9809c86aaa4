//! `faultline clearance`: per joint, the clearance of its failure motion against a scene of
//! obstacles (start, smallest and where, first contact, which link and obstacle).

use std::fmt::Write;
use std::path::PathBuf;

use faultline::clearances;
use serde::Serialize;

use super::common::{flagged, CliResult, RobotArgs};

/// Arguments of `faultline clearance`.
#[derive(Debug, Clone, clap::Args)]
pub struct ClearanceArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// Failure model: `calibration:B` (both directions, the worse reported), `locked:...`, `free-swinging`.
    #[arg(long)]
    failure: String,
    /// Scene file (TOML: `[[obstacle]]` tables, docs/clearance.md); without it, the robot
    /// file's own surroundings (an MJCF worldbody's geoms off the chain).
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Only this joint, 1..n.
    #[arg(long)]
    joint: Option<usize>,
    /// Meshes as their convex hulls (faster, conservative) instead of their triangle surfaces.
    #[arg(long)]
    hull: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The JSON of `faultline clearance --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct ClearanceOut {
    /// The chain's name.
    pub robot: String,
    /// The scene file as given (the robot file's, when the scene is its surroundings).
    pub scene: String,
    /// The failure spec as given.
    pub failure: String,
    /// Whether meshes were taken as convex hulls.
    pub hull: bool,
    /// One entry per joint analysed.
    pub joints: Vec<clearances::JointReport>,
    /// What building the collision model decided (links without collision geometry, …).
    pub notices: Vec<String>,
}

/// Runs `faultline clearance` and returns what to print.
pub fn run(args: &ClearanceArgs) -> CliResult<String> {
    let out = compute(args)?;
    super::finite::check(&out)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    Ok(table(&out)?)
}

/// Computes `faultline clearance`'s report.
pub fn compute(args: &ClearanceArgs) -> CliResult<ClearanceOut> {
    let robot = args.robot.load()?;
    let q = robot.parse_q(&args.q)?;
    let scene = clearances::scene_for(&robot, args.scene.as_deref()).map_err(flagged)?;
    let model = clearances::model(&robot, &scene, args.hull).map_err(flagged)?;
    let report = clearances::clearance(&robot, &model, &q, &args.failure, args.joint).map_err(flagged)?;
    Ok(ClearanceOut {
        robot: robot.chain.name.clone(),
        scene: args.scene.as_ref().unwrap_or(&robot.source).display().to_string(),
        failure: args.failure.clone(),
        hull: args.hull,
        joints: report.reports(&model),
        notices: model.notices().iter().map(ToString::to_string).collect(),
    })
}

/// The text of a report.
pub fn table(out: &ClearanceOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    let meshes = if out.hull { "convex hulls" } else { "triangle surfaces" };
    writeln!(s, "robot {} — scene {} — failure {} — meshes as {meshes}", out.robot, out.scene, out.failure)?;
    for n in &out.notices {
        writeln!(s, "note: {n}")?;
    }
    let mm = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{:.2}", v * 1e3));
    let t = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{v:.9}"));
    writeln!(
        s,
        "{:>5}  {:>10}  {:>10}  {:>10}  {:>11}  {:>16}  {:<16} {:<14} outcome",
        "joint", "q̃", "start mm", "min mm", "at t", "first contact t", "link", "obstacle"
    )?;
    for j in &out.joints {
        writeln!(
            s,
            "{:>5}  {:>+10.5}  {:>10}  {:>10}  {:>11}  {:>16}  {:<16} {:<14} {}",
            j.joint,
            j.q_error,
            mm(j.start_clearance),
            mm(j.min_clearance),
            j.at_fraction.map_or("—".to_string(), |v| format!("{v:.6}")),
            t(j.first_contact_fraction),
            j.link.as_deref().unwrap_or("—"),
            j.obstacle.as_deref().unwrap_or("—"),
            j.outcome.replace('_', " "),
        )?;
    }
    Ok(s)
}

/// The soft-min width (m) of `optimize --criterion clearance`: the gradient-projection
/// criterion is −(−τ log Σ_i exp(−c_i/τ)), within τ log n of the hard min.
pub const SOFTMIN: f64 = 0.005;

/// The cost's name in the resolvers' output for `--criterion clearance`.
pub const COST_NAME: &str = "−min_i clearance_i (m)";

/// The criterion a resolver searches with (`self-motion`, `optimize`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CriterionArg {
    /// The failure cost of --failure, --phi, --joint, --link (the default).
    Cost,
    /// The worst joint's clearance along its failure motion against --scene (maximised by `best`).
    Clearance,
}

/// The criterion flags shared by `self-motion` and `optimize`.
#[derive(Debug, Clone, clap::Args)]
pub struct CriterionArgs {
    /// What to search with: `cost` (the failure cost) or `clearance` (the worst joint's clearance against --scene; its cost is minus that clearance, m).
    #[arg(long, value_enum, default_value_t = CriterionArg::Cost)]
    pub criterion: CriterionArg,
    /// Scene file for `--criterion clearance` (default: the robot file's own surroundings, an
    /// MJCF worldbody's geoms off the chain).
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// Meshes as convex hulls for `--criterion clearance`.
    #[arg(long)]
    pub hull: bool,
}

impl CriterionArgs {
    /// The clearance criterion these flags name (None for `--criterion cost`); `smoothing` m.
    pub fn clearance(
        &self,
        robot: &faultline::kinematics::Robot,
        failure: &str,
        smoothing: f64,
    ) -> CliResult<Option<faultline::redundancy::ClearanceCost>> {
        if self.criterion == CriterionArg::Cost {
            return Ok(None);
        }
        let scene = clearances::scene_for(robot, self.scene.as_deref()).map_err(flagged)?;
        Ok(Some(clearances::criterion(robot, &scene, failure, self.hull, smoothing).map_err(flagged)?))
    }
}

/// `self-motion --criterion clearance`: the value search over the traced loops, as the
/// self-motion report (no interior extrema: `best` is the traced point with most clearance).
pub fn self_motion(
    args: &CriterionArgs,
    model: &faultline::Model,
    task: &faultline::redundancy::Task,
    start: &[f64],
    cost: &super::cost::CostArgs,
    all_loops: bool,
) -> CliResult<Option<super::self_motion::SelfMotionOut>> {
    use super::self_motion::{LoopOut, PointOut, SelfMotionOut};
    let Some(criterion) = args.clearance(&model.robot, &cost.failure, 0.0)? else { return Ok(None) };
    let chain = model.chain();
    let found = clearances::self_motion_search(chain, task, &criterion, start, all_loops).map_err(flagged)?;
    let point = |p: &faultline::redundancy::LoopPoint| PointOut {
        q: p.q.clone(),
        cost: p.value,
        r#loop: p.loop_index,
        at_limit: p.at_limit,
        arc: p.arc,
    };
    let t = task.target.translation.vector;
    Ok(Some(SelfMotionOut {
        robot: chain.name.clone(),
        task: task.kind.as_str(),
        loops: found
            .loops
            .iter()
            .map(|l| LoopOut {
                closed: l.closed,
                length: l.length,
                // the share of traced points inside the limits (the trace's resolution)
                feasible_fraction: l
                    .points
                    .iter()
                    .filter(|q| faultline::redundancy::wrap_into_limits(chain, q).is_some())
                    .count() as f64
                    / l.points.len().max(1) as f64,
                points: l.points.len(),
                arcs: Vec::new(),
                winding: l.winding.clone(),
            })
            .collect(),
        worst: found.worst.as_ref().map(point),
        best: found.best.as_ref().map(point),
        local_minima: Vec::new(),
        local_maxima: Vec::new(),
        start_cost: found.start_value,
        cost_name: COST_NAME.to_string(),
        failure: cost.failure.clone(),
        phi: "clearance",
        target_position: [t.x, t.y, t.z],
        profiles: found.profiles,
    }))
}
