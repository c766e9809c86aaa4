//! `faultline ik`: a configuration that puts the tool frame at a given pose.

use std::fmt::Write;

use faultline_kinematics::{solve_ik_restarts, IkOptions};
use serde::Serialize;

use super::common::{CliError, CliResult, PoseArgs, RobotArgs};
use super::format;

/// Arguments of `faultline ik`.
#[derive(Debug, Clone, clap::Args)]
pub struct IkArgs {
    #[command(flatten)]
    robot: RobotArgs,
    #[command(flatten)]
    target: PoseArgs,
    /// Start configuration: `zeros`, a named one (default `home`), or n values.
    #[arg(long, allow_hyphen_values = true, default_value = "home")]
    start: String,
    /// Further random starts inside the limits to try while the first does not converge.
    #[arg(long, default_value_t = 100)]
    restarts: usize,
    /// Seed of the random starts (results repeat for the same seed).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// The JSON of `faultline ik --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct IkOut {
    /// The chain's name.
    pub robot: String,
    /// The configuration found (rad or m), inside the limits.
    pub q: Vec<f64>,
    /// Final position error, m.
    pub position_residual: f64,
    /// Final orientation error (rotation angle), rad.
    pub orientation_residual: f64,
    /// Iterations of the successful start.
    pub iterations: usize,
    /// The target position, m, base frame (for the table).
    #[serde(skip)]
    pub target: [f64; 3],
}

/// Computes `faultline ik`'s report.
pub fn compute(args: &IkArgs) -> CliResult<IkOut> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let start = robot.parse_q(&args.start)?;
    let target = args.target.pose()?.ok_or(CliError::NoTarget)?;
    let options = IkOptions { position_only: args.target.position_only, ..IkOptions::default() };
    let sol = solve_ik_restarts(chain, &target, &start, &options, args.restarts, args.seed)?;
    let t = target.translation.vector;
    Ok(IkOut {
        robot: chain.name.clone(),
        q: sol.q,
        position_residual: sol.position_residual,
        orientation_residual: sol.orientation_residual,
        iterations: sol.iterations,
        target: [t.x, t.y, t.z],
    })
}

/// The text of a report.
pub fn table(out: &IkOut, start: &str) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    writeln!(s, "robot {} — tool frame at {:?} from start {}", out.robot, out.target, start)?;
    let cells: Vec<String> = out.q.iter().map(|v| format!("{v}")).collect();
    writeln!(s, "q = {}", cells.join(","))?;
    writeln!(
        s,
        "residuals: position {} m, orientation {} rad, after {} iterations",
        format::sci(out.position_residual, 0.0, 2, 0),
        format::sci(out.orientation_residual, 0.0, 2, 0),
        out.iterations
    )?;
    Ok(s)
}

/// Runs `faultline ik` and returns what to print.
pub fn run(args: &IkArgs) -> CliResult<String> {
    let out = compute(args)?;
    super::finite::check(&out)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    Ok(table(&out, &args.start)?)
}
