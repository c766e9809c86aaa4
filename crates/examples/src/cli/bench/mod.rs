//! `faultline bench`: faultline's own hot paths timed in-process on the Panda, the K-1207i
//! and random chains of n = 12, 100, 1000 (or a user's robot) — medians with min and max
//! of the per-call time, and the ratio of the finite-difference baseline to the analytic
//! gradients. The JSON is a contract (add fields, never rename).

pub mod cases;
pub mod report;
pub mod robots;
pub mod scaling;
pub mod timing;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use faultline_kinematics::{LoadOptions, Robot};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::common::CliResult;
use cases::{run_case, BenchError, Outcome, CASES};
use report::{machine, table, BenchOut, CaseOut, RatioOut, RobotOut, SkippedOut};
use robots::{BenchRobot, Missing};
use timing::Plan;

/// Arguments of `faultline bench`.
#[derive(Debug, Clone, clap::Args)]
pub struct BenchArgs {
    /// A short run (< 20 s in release): 0.1 s and at most 50 samples per case.
    #[arg(long)]
    quick: bool,
    /// Bench this robot file (.toml D-H or .urdf) instead of the built-in set.
    #[arg(long)]
    robot: Option<PathBuf>,
    /// URDF base link of `--robot` (default: the root link).
    #[arg(long, requires = "robot")]
    base: Option<String>,
    /// URDF tip link of `--robot` (default: the end of the longest chain of movable joints).
    #[arg(long, requires = "robot")]
    tip: Option<String>,
    /// Extra folders to search for `package://NAME/...` meshes of `--robot` (repeatable).
    #[arg(long = "package-path", requires = "robot")]
    package_path: Vec<PathBuf>,
    /// Configuration of `--robot`: `zeros`, a named one (`home`, the default), or n values (rad or m).
    #[arg(long, allow_hyphen_values = true, requires = "robot")]
    q: Option<String>,
    /// Exactly N samples per case after one warm-up call (for tests: a very short run).
    #[arg(long, hide = true, value_parser = clap::value_parser!(u32).range(1..))]
    samples: Option<u32>,
    /// Time FK, δ̂ and ∇δ̂ on random chains of n = 10 … 2000 (1000 with --quick), fit the
    /// growth exponents and write a log-log SVG plot.
    #[arg(long, conflicts_with = "robot")]
    scaling: bool,
    /// Where `--scaling` writes its plot.
    #[arg(long, requires = "scaling", value_name = "FILE.svg", default_value = scaling::DEFAULT_OUT)]
    out: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The robots of a run: the user's `--robot`, or the built-in set.
fn robots(args: &BenchArgs) -> CliResult<(Vec<BenchRobot>, Vec<Missing>)> {
    let Some(path) = &args.robot else {
        return robots::built_in();
    };
    let options = LoadOptions {
        base: args.base.clone(),
        tip: args.tip.clone(),
        package_paths: args.package_path.clone(),
        xacro_args: Vec::new(),
    };
    let robot = Robot::load(path, &options)?;
    let q = robot.parse_q(args.q.as_deref().unwrap_or("home"))?;
    let name = robot.chain.name.clone();
    Ok((vec![robots::from_robot(&name, robot, q, path.display().to_string())?], vec![]))
}

/// Runs every case on every robot; `progress` draws a bar on stderr.
pub fn compute(args: &BenchArgs, progress: bool) -> CliResult<BenchOut> {
    let started = Instant::now();
    let plan = plan(args);
    let (robots, missing) = robots(args)?;
    let bar = if progress {
        ProgressBar::with_draw_target(Some((robots.len() * CASES.len()) as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    if let Ok(style) = ProgressStyle::with_template("{bar:24} {pos}/{len} {elapsed} {msg}") {
        bar.set_style(style);
    }
    let mut out = BenchOut {
        cases: vec![],
        skipped: vec![],
        robots: vec![],
        ratios: vec![],
        quick: args.quick,
        machine: machine(),
        seconds: 0.0,
    };
    for m in &missing {
        out.skipped.extend(CASES.iter().map(|&name| SkippedOut {
            name,
            robot: m.name.clone(),
            n: 0,
            reason: m.reason.clone(),
        }));
    }
    for r in &robots {
        let n = r.chain.dof();
        let mut fd_error = None;
        for case in CASES {
            bar.set_message(format!("{case} on {}", r.name));
            let outcome = run_case(case, r, &plan).map_err(|source| BenchError::Case {
                case,
                robot: r.name.clone(),
                source,
            })?;
            match outcome {
                Outcome::Timed(t, agreement) => {
                    fd_error = agreement.or(fd_error);
                    out.cases.push(CaseOut {
                        name: case,
                        robot: r.name.clone(),
                        n,
                        median_ns: t.median_ns,
                        min_ns: t.min_ns,
                        max_ns: t.max_ns,
                        samples: t.samples,
                        iterations_per_sample: t.iterations_per_sample,
                    });
                }
                Outcome::Skipped(reason) => {
                    out.skipped.push(SkippedOut { name: case, robot: r.name.clone(), n, reason })
                }
            }
            bar.inc(1);
        }
        out.robots.push(RobotOut {
            name: r.name.clone(),
            n,
            source: r.source.clone(),
            objects: r.objects.clone(),
            q: r.q.clone(),
            fd_max_rel_error: fd_error,
        });
        let median =
            |name: &str| out.cases.iter().find(|c| c.robot == r.name && c.name == name).map(|c| c.median_ns);
        if let (Some(fd), Some(analytic)) = (median("delta_gradients_fd"), median("delta_gradients")) {
            out.ratios.push(RatioOut { robot: r.name.clone(), n, fd_over_analytic: fd / analytic });
        }
    }
    bar.finish_and_clear();
    out.seconds = started.elapsed().as_secs_f64();
    Ok(out)
}

/// The timing plan of `args`: `--samples`, else `--quick`, else the default.
fn plan(args: &BenchArgs) -> Plan {
    match (args.samples, args.quick) {
        (Some(s), _) => Plan::exactly(s as usize),
        (None, true) => Plan::QUICK,
        (None, false) => Plan::DEFAULT,
    }
}

/// Runs `faultline bench` and returns what to print.
pub fn run(args: &BenchArgs) -> CliResult<String> {
    if args.scaling {
        let report = scaling::compute(&plan(args), args.quick, &args.out, std::io::stderr().is_terminal())?;
        super::finite::check(&report)?;
        if args.json {
            return Ok(serde_json::to_string_pretty(&report)? + "\n");
        }
        return Ok(scaling::table(&report)?);
    }
    let report = compute(args, std::io::stderr().is_terminal())?;
    super::finite::check(&report)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    Ok(table(&report)?)
}
