//! `faultline view`: one self-contained HTML page (three.js embedded, no network) showing
//! the robot in 3-D, each joint's failure motion, the links' shares of its measure and, with
//! `--self-motion`, the self-motion loops with the cost along them.

use std::path::PathBuf;

use faultline::view::{self, ViewSpec};
use faultline::{CostSpec, MeasureSpec};

use super::common::{flagged, CliResult, MeshPolicyArg, PhiArg, RobotArgs, WeightingArg};
use super::cost::TaskArgs;

/// Arguments of `faultline view`.
#[derive(Debug, Clone, clap::Args)]
pub struct ViewArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Start configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// Point-error shape: `euclidean` (2(1 − cos q̃), eq. 3) or `path-length` (q̃², eq. 2).
    #[arg(long, value_enum, default_value_t = PhiArg::Euclidean)]
    phi: PhiArg,
    /// Failure model: `calibration:B` (one bound, or n), `locked:J=V[,K=W]` or `locked:V1,..,Vn`
    /// (`-` for a free joint), `free-swinging` (every joint) or `free-swinging:J`.
    #[arg(long, allow_hyphen_values = true)]
    failure: String,
    /// Interest objects: `geometry` (objects/collision/visual, ρ = 1) or `inertial` (ρ = mass density).
    #[arg(long, value_enum, default_value_t = WeightingArg::Geometry)]
    weighting: WeightingArg,
    /// What an open or inconsistently oriented mesh becomes: `hull`, `surface` or `error`.
    #[arg(long, value_enum, default_value_t = MeshPolicyArg::Hull)]
    mesh_policy: MeshPolicyArg,
    /// Show the single-object measures o_i(Ω_K) of link K's object instead of δ̂_i.
    #[arg(long)]
    link: Option<usize>,
    /// Also trace the self-motion through START (the task of --task) with the cost Σ_i of the
    /// measure along it.
    #[arg(long)]
    self_motion: bool,
    /// With --self-motion: every loop of START's task value (multi-start IK).
    #[arg(long, requires = "self_motion")]
    all_loops: bool,
    /// With --self-motion, the cost is joint I's measure alone instead of the sum over joints.
    #[arg(long, requires = "self_motion")]
    joint: Option<usize>,
    #[command(flatten)]
    task: TaskArgs,
    /// Scene file (TOML `[[obstacle]]` tables, docs/clearance.md): draws the obstacles and each
    /// joint's clearance of its failure motion (as `faultline clearance`, at the start only).
    #[arg(long)]
    scene: Option<PathBuf>,
    /// With --scene: meshes as their convex hulls in the clearances (faster, conservative).
    #[arg(long, requires = "scene")]
    hull: bool,
    /// The page to write (HTML).
    #[arg(long)]
    out: PathBuf,
}

/// Bad `faultline view` output.
#[derive(Debug, thiserror::Error)]
#[error("--out {path}: cannot write the page: {source}")]
pub struct WriteError {
    /// The file as given.
    pub path: String,
    /// The I/O error.
    pub source: std::io::Error,
}

/// The page `faultline view` writes, as text.
pub fn page(args: &ViewArgs) -> CliResult<String> {
    let model = args.robot.model()?;
    let q = model.robot.parse_q(&args.q)?;
    let measure = MeasureSpec {
        failure: args.failure.clone(),
        phi: args.phi.kind(),
        weighting: args.weighting.weighting(),
        mesh_policy: args.mesh_policy.policy(),
        link: args.link,
    };
    let self_motion = if args.self_motion {
        let task = args.task.task(&model.robot, &q)?;
        Some((task, CostSpec { measure: measure.clone(), joint: args.joint }, args.all_loops))
    } else {
        None
    };
    let mut scene = view::scene(&model, &q, &ViewSpec { measure, self_motion }).map_err(flagged)?;
    if let Some(path) = &args.scene {
        let obstacles = faultline::clearances::load_scene(path).map_err(flagged)?;
        view::add_obstacles(&mut scene, &model, &q, &obstacles, args.hull).map_err(flagged)?;
    }
    super::finite::check(&scene)?;
    Ok(view::page(&scene)?)
}

/// Runs `faultline view`: writes the page and says where and how big.
pub fn run(args: &ViewArgs) -> CliResult<String> {
    let html = page(args)?;
    std::fs::write(&args.out, &html)
        .map_err(|source| WriteError { path: args.out.display().to_string(), source })?;
    Ok(format!("wrote {} ({:.1} MB)\n", args.out.display(), html.len() as f64 / 1e6))
}
