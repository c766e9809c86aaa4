//! `faultline bench`: faultline's own hot paths timed in-process on the Panda, the K-1207i
//! and random chains of n = 12, 100, 1000 (or a user's robot) — medians with min and max
//! of the per-call time, and the ratio of the finite-difference baseline to the analytic
//! gradients. The JSON is a contract (add fields, never rename).

pub mod robots;
pub mod scaling;
pub mod timing;

use std::fmt::Write;
use std::hint::black_box;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use faultline_composite::{JointErrors, LinkMoments, LocalChain};
use faultline_failures::{Calibration, FailureModel, FailureScratch};
use faultline_kinematics::{Chain, Frames, LoadOptions, Robot};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, multi_object_measures_from_q, EuclideanDistance,
    MeasureScratch, Measures, PathLength, Phi, PhiKind,
};
use faultline_moments::Moments;
use faultline_redundancy::{
    gradient_projection_rate, CostMeasure, FailureCost, GpOptions, GpScratch, Task, TaskKind,
};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use nalgebra::{Matrix6xX, Point3, Vector6};
use serde::Serialize;

use super::common::CliResult;
use robots::{BenchRobot, Missing};
use timing::{human, Plan, Timing};

/// The cases, in output order.
pub const CASES: [&str; 8] = [
    "fk",
    "fk_jacobian",
    "delta_values",
    "delta_values_at",
    "delta_gradients",
    "delta_gradients_fd",
    "free_swinging_tick",
    "gp_step",
];

/// The calibration bound of the δ̂ cases, rad (or m) on every joint.
pub const CALIBRATION_BOUND: f64 = 0.1;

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

/// One timed case of `faultline bench --json` (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct CaseOut {
    /// The case (one of [`CASES`]).
    pub name: &'static str,
    /// The robot's name.
    pub robot: String,
    /// Its degrees of freedom.
    pub n: usize,
    /// Median per-call time over the samples, ns.
    pub median_ns: f64,
    /// Fastest sample's per-call time, ns.
    pub min_ns: f64,
    /// Slowest sample's per-call time, ns.
    pub max_ns: f64,
    /// Samples taken.
    pub samples: usize,
    /// Calls per sample.
    pub iterations_per_sample: u64,
}

/// A case not run for a robot, and why.
#[derive(Debug, Clone, Serialize)]
pub struct SkippedOut {
    /// The case.
    pub name: &'static str,
    /// The robot's name.
    pub robot: String,
    /// Its degrees of freedom (0 if it could not be loaded).
    pub n: usize,
    /// Why it was skipped (one line).
    pub reason: String,
}

/// A robot of the run.
#[derive(Debug, Clone, Serialize)]
pub struct RobotOut {
    /// Its name, as the cases give it.
    pub name: String,
    /// Degrees of freedom.
    pub n: usize,
    /// Where it came from.
    pub source: String,
    /// What its interest objects (the δ̂ moments) are.
    pub objects: String,
    /// The configuration every case runs at (rad or m).
    pub q: Vec<f64>,
    /// max |∇δ̂ by central differences − analytic ∇δ̂| / max |analytic ∇δ̂| over all i, j:
    /// the timed baseline's own output against the analytic case's (null if it did not run).
    pub fd_max_rel_error: Option<f64>,
}

/// delta_gradients_fd / delta_gradients for one robot (how much the analytic gradients save).
#[derive(Debug, Clone, Serialize)]
pub struct RatioOut {
    /// The robot's name.
    pub robot: String,
    /// Its degrees of freedom.
    pub n: usize,
    /// Median of the finite-difference baseline over the median of the analytic gradients.
    pub fd_over_analytic: f64,
}

/// The machine and build the numbers come from.
#[derive(Debug, Clone, Serialize)]
pub struct MachineOut {
    /// `std::env::consts::OS`.
    pub os: &'static str,
    /// `std::env::consts::ARCH`.
    pub arch: &'static str,
    /// Threads the OS offers this process.
    pub cores: usize,
    /// The CPU model from /proc/cpuinfo, where there is one.
    pub cpu: Option<String>,
    /// `release` (optimised, no debug assertions) or `debug`: debug numbers mean little.
    pub build: &'static str,
    /// The vector instructions the hot loops ran with, chosen at run time
    /// (`faultline_kinematics::vector::instruction_set`): `x86-64-v3` (AVX2), `baseline`, or
    /// `simd` on other architectures.
    pub instruction_set: &'static str,
}

/// The JSON of `faultline bench --json` (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct BenchOut {
    /// Every case timed, robot by robot in [`CASES`] order.
    pub cases: Vec<CaseOut>,
    /// Every case not run, with the reason.
    pub skipped: Vec<SkippedOut>,
    /// The robots and their setup.
    pub robots: Vec<RobotOut>,
    /// delta_gradients_fd / delta_gradients per robot.
    pub ratios: Vec<RatioOut>,
    /// Whether this was a `--quick` run.
    pub quick: bool,
    /// Where it ran.
    pub machine: MachineOut,
    /// Wall-clock time of the whole run (loading included), s.
    pub seconds: f64,
}

/// Errors of `faultline bench` beyond the library's own.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BenchError {
    /// A case failed on a robot (the library's error is the source).
    #[error("bench {case} on {robot}: {source}")]
    Case {
        /// The case.
        case: &'static str,
        /// The robot.
        robot: String,
        /// What the library said.
        source: Box<dyn std::error::Error>,
    },
}

/// Scratch of [`fd_gradients`]: the perturbed q, frames and two value passes.
#[derive(Debug, Clone)]
pub struct FdScratch {
    q: Vec<f64>,
    frames: Frames,
    ws: MeasureScratch,
    plus: Measures,
    minus: Measures,
}

impl FdScratch {
    /// Buffers for `chain`.
    pub fn new(chain: &Chain) -> Self {
        let n = chain.dof();
        FdScratch {
            q: vec![0.0; n],
            frames: Frames::new(chain),
            ws: MeasureScratch::new(n),
            plus: Measures::new(n),
            minus: Measures::new(n),
        }
    }
}

/// ∂δ̂_i/∂q_j for all i, j by central differences of FK + δ̂ values (2n evaluations, step
/// h_j = ε^{1/3}·max(1, |q_j|)) into row-major n × n `gradient` (per rad or m): the
/// baseline the analytic O(n²) gradients replace. `errors` is held fixed (a calibration
/// failure's q̃ does not depend on q).
pub fn fd_gradients(
    chain: &Chain,
    q: &[f64],
    moments: &[Moments],
    phi: &dyn Phi,
    errors: &JointErrors,
    s: &mut FdScratch,
    gradient: &mut [f64],
) -> CliResult<()> {
    let n = chain.dof();
    s.q.copy_from_slice(q);
    for j in 0..n {
        let h = f64::EPSILON.cbrt() * q[j].abs().max(1.0);
        s.q[j] = q[j] + h;
        s.frames.update(chain, &s.q)?;
        multi_object_measures(&s.frames, moments, phi, errors, &mut s.ws, &mut s.plus)?;
        s.q[j] = q[j] - h;
        s.frames.update(chain, &s.q)?;
        multi_object_measures(&s.frames, moments, phi, errors, &mut s.ws, &mut s.minus)?;
        s.q[j] = q[j];
        for i in 0..n {
            gradient[i * n + j] = (s.plus.value[i] - s.minus.value[i]) / (2.0 * h);
        }
    }
    Ok(())
}

/// The calibration failure of the δ̂ cases: q̃_i = [`CALIBRATION_BOUND`], ∇q̃ = 0.
pub fn calibration_errors(chain: &Chain, frames: &Frames) -> CliResult<JointErrors> {
    let n = chain.dof();
    let model = Calibration::uniform(n, CALIBRATION_BOUND)?;
    let mut errors = JointErrors::zeros(n);
    model.evaluate(frames, &mut FailureScratch::new(n), &mut errors)?;
    Ok(errors)
}

/// The analytic ∇δ̂ (calibration errors, Euclidean φ) at the robot's q, row-major n × n.
pub fn analytic_gradients(r: &BenchRobot) -> CliResult<Vec<f64>> {
    let n = r.chain.dof();
    let frames = Frames::at(&r.chain, &r.q)?;
    let errors = calibration_errors(&r.chain, &frames)?;
    let mut out = Measures::new(n);
    let mut ws = MeasureScratch::new(n);
    multi_object_gradients(&frames, &r.moments, &EuclideanDistance, &errors, &mut ws, &mut out)?;
    Ok(out.gradient)
}

/// max |fd − analytic| / max |analytic| over all entries; the absolute difference when
/// the analytic gradient is zero.
pub fn relative_difference(fd: &[f64], analytic: &[f64]) -> f64 {
    let scale = analytic.iter().fold(0.0f64, |m, g| m.max(g.abs()));
    let worst = fd.iter().zip(analytic).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    if scale > 0.0 {
        worst / scale
    } else {
        worst
    }
}

/// What happened to one case on one robot.
enum Outcome {
    /// Timed; for `delta_gradients_fd`, with the relative difference of its last output
    /// from the analytic gradients.
    Timed(Timing, Option<f64>),
    Skipped(String),
}

/// Times one case on one robot.
fn run_case(case: &'static str, r: &BenchRobot, plan: &Plan) -> CliResult<Outcome> {
    let chain = &r.chain;
    let q = r.q.as_slice();
    let n = chain.dof();
    let moments = r.moments.as_slice();
    // checked once, as a control loop that keeps its robot's moments does
    let links = LinkMoments::new(r.moments.clone())?;
    let mut frames = Frames::at(chain, q)?;
    let errors = calibration_errors(chain, &frames)?;
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let phi = &EuclideanDistance;
    // a calibration model's bounds do not change: the φ memo (opt-in) keeps φ(q̃) between
    // calls, as a control loop with such a model would ask it to
    ws.memoize(phi);
    let timing = match case {
        "fk" => timing::time(plan, || {
            frames.update(chain, black_box(q))?;
            black_box(&frames.tool_pose());
            Ok(())
        })?,
        "fk_jacobian" => {
            let mut jac = Matrix6xX::zeros(n);
            timing::time(plan, || {
                frames.update(chain, black_box(q))?;
                let tool = Point3::from(frames.tool_pose().translation.vector);
                frames.jacobian_into(n, &tool, &mut jac)?;
                black_box(&jac);
                Ok(())
            })?
        }
        "delta_values" => timing::time(plan, || {
            multi_object_measures(black_box(&frames), &links, phi, &errors, &mut ws, &mut out)?;
            black_box(&out.value);
            Ok(())
        })?,
        "delta_values_at" => {
            // the same values straight from q: no frames, the forward pass fused away
            let local = LocalChain::new(chain);
            timing::time(plan, || {
                multi_object_measures_from_q(&local, black_box(q), &links, phi, &errors, &mut ws, &mut out)?;
                black_box(&out.value);
                Ok(())
            })?
        }
        "delta_gradients" => timing::time(plan, || {
            multi_object_gradients(black_box(&frames), &links, phi, &errors, &mut ws, &mut out)?;
            black_box(&out.gradient);
            Ok(())
        })?,
        "delta_gradients_fd" => {
            let mut scratch = FdScratch::new(chain);
            let mut gradient = vec![0.0; n * n];
            let t = timing::time(plan, || {
                fd_gradients(chain, black_box(q), moments, phi, &errors, &mut scratch, &mut gradient)?;
                black_box(&gradient);
                Ok(())
            })?;
            // What was timed computes the analytic case's numbers (on its own last output).
            let agreement = relative_difference(&gradient, &analytic_gradients(r)?);
            return Ok(Outcome::Timed(t, Some(agreement)));
        }
        "free_swinging_tick" => {
            let model = match &r.free_swinging {
                Ok(m) => m,
                Err(reason) => return Ok(Outcome::Skipped(reason.clone())),
            };
            let mut fws = FailureScratch::new(n);
            let mut swing = JointErrors::zeros(n);
            timing::time(plan, || {
                frames.update(chain, black_box(q))?;
                model.evaluate(&frames, &mut fws, &mut swing)?;
                multi_object_gradients(&frames, &links, &PathLength, &swing, &mut ws, &mut out)?;
                black_box(&out.gradient);
                Ok(())
            })?
        }
        "gp_step" => {
            let model = match &r.free_swinging {
                Ok(m) => m.clone(),
                Err(reason) => return Ok(Outcome::Skipped(reason.clone())),
            };
            if n <= TaskKind::Pose.rows() {
                return Ok(Outcome::Skipped(format!(
                    "n = {n} ≤ 6: the 6-D pose task leaves no redundancy to project into"
                )));
            }
            let cost = FailureCost::sum(
                Box::new(model),
                PhiKind::PathLength,
                moments.to_vec(),
                CostMeasure::AllLinks,
            )?;
            let task = Task::at(TaskKind::Pose, chain, q)?;
            let mut gws = GpScratch::new(chain);
            let mut rate = vec![0.0; n];
            let xdot = Vector6::new(0.01, 0.0, 0.0, 0.0, 0.0, 0.0);
            let options = GpOptions::default();
            timing::time(plan, || {
                let f = gradient_projection_rate(
                    chain,
                    &task,
                    &cost,
                    black_box(q),
                    &xdot,
                    1.0,
                    &options,
                    &mut gws,
                    &mut rate,
                )?;
                black_box((f, &rate));
                Ok(())
            })?
        }
        _ => unreachable!("no case {case}"),
    };
    Ok(Outcome::Timed(timing, None))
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
    };
    let robot = Robot::load(path, &options)?;
    let q = robot.parse_q(args.q.as_deref().unwrap_or("home"))?;
    let name = robot.chain.name.clone();
    Ok((vec![robots::from_robot(&name, robot, q, path.display().to_string())?], vec![]))
}

fn machine() -> MachineOut {
    let cpu = std::fs::read_to_string("/proc/cpuinfo").ok().and_then(|s| {
        s.lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split_once(':'))
            .map(|(_, v)| v.trim().to_string())
    });
    MachineOut {
        os: std::env::consts::OS,
        arch: std::env::consts::ARCH,
        cores: std::thread::available_parallelism().map_or(1, |c| c.get()),
        cpu,
        build: if cfg!(debug_assertions) { "debug" } else { "release" },
        instruction_set: faultline_kinematics::vector::instruction_set(),
    }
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

/// The table of a report: one row per case, robot by robot, then what was skipped and the
/// finite-difference / analytic ratios.
pub fn table(r: &BenchOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    let m = &r.machine;
    writeln!(
        s,
        "faultline bench{} — {} build ({}), {} threads, {} {}{} — {:.1} s",
        if r.quick { " --quick" } else { "" },
        m.build,
        m.instruction_set,
        m.cores,
        m.os,
        m.arch,
        m.cpu.as_deref().map(|c| format!(", {c}")).unwrap_or_default(),
        r.seconds
    )?;
    if m.build == "debug" {
        writeln!(
            s,
            "note: a debug build — time a release build (cargo run --release) for numbers that mean anything"
        )?;
    }
    writeln!(
        s,
        "per-call time over samples of ≥ 1 ms (or one call); δ̂ cases: calibration q̃ = {CALIBRATION_BOUND} on every joint, Euclidean φ; free-swinging cases: every joint, path-length φ"
    )?;
    writeln!(
        s,
        "\n{:<20} {:<11} {:>5} {:>10} {:>10} {:>10}  samples × calls",
        "case", "robot", "n", "median", "min", "max"
    )?;
    let mut last = None;
    for c in &r.cases {
        if last.is_some_and(|l: &str| l != c.robot) {
            writeln!(s)?;
        }
        last = Some(c.robot.as_str());
        writeln!(
            s,
            "{:<20} {:<11} {:>5} {:>10} {:>10} {:>10}  {} × {}",
            c.name,
            c.robot,
            c.n,
            human(c.median_ns),
            human(c.min_ns),
            human(c.max_ns),
            c.samples,
            c.iterations_per_sample
        )?;
    }
    if !r.skipped.is_empty() {
        writeln!(s, "\nskipped:")?;
        for k in &r.skipped {
            writeln!(s, "  {} on {}: {}", k.name, k.robot, k.reason)?;
        }
    }
    writeln!(s, "\nanalytic ∇δ̂ against its baseline (central differences of FK + δ̂, 2n evaluations):")?;
    writeln!(
        s,
        "{:<11} {:>5} {:>22} {:>28}",
        "robot", "n", "fd / analytic (time)", "fd vs analytic (max rel.)"
    )?;
    for ratio in &r.ratios {
        let agreement = r
            .robots
            .iter()
            .find(|x| x.name == ratio.robot)
            .and_then(|x| x.fd_max_rel_error)
            .map_or("—".to_string(), |e| format!("{e:.1e}"));
        writeln!(
            s,
            "{:<11} {:>5} {:>21.1}× {:>28}",
            ratio.robot, ratio.n, ratio.fd_over_analytic, agreement
        )?;
    }
    Ok(s)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// [`relative_difference`] of a fresh [`fd_gradients`] against [`analytic_gradients`]
    /// at the robot's q (what the timed `delta_gradients_fd` case checks on its own output).
    fn fd_agreement(r: &BenchRobot) -> CliResult<f64> {
        let n = r.chain.dof();
        let frames = Frames::at(&r.chain, &r.q)?;
        let errors = calibration_errors(&r.chain, &frames)?;
        let mut fd = vec![0.0; n * n];
        let mut scratch = FdScratch::new(&r.chain);
        fd_gradients(&r.chain, &r.q, &r.moments, &EuclideanDistance, &errors, &mut scratch, &mut fd)?;
        Ok(relative_difference(&fd, &analytic_gradients(r)?))
    }

    #[test]
    fn the_baseline_computes_the_analytic_gradients_on_the_panda() {
        let (robots, missing) = robots::built_in().unwrap();
        assert!(missing.is_empty(), "{missing:?}");
        let panda = robots.iter().find(|r| r.name == "panda").unwrap();
        assert_eq!(panda.chain.dof(), 7);
        let e = fd_agreement(panda).unwrap();
        assert!(e < 1e-6, "finite differences disagree with the analytic ∇δ̂ by {e:e} relative");
        // and they do measure something: the gradients are not all zero
        let frames = Frames::at(&panda.chain, &panda.q).unwrap();
        let errors = calibration_errors(&panda.chain, &frames).unwrap();
        let mut out = Measures::new(7);
        multi_object_gradients(
            &frames,
            &panda.moments,
            &EuclideanDistance,
            &errors,
            &mut MeasureScratch::new(7),
            &mut out,
        )
        .unwrap();
        assert!(out.gradient.iter().any(|g| g.abs() > 1e-6));
    }

    #[test]
    fn the_random_chains_are_deterministic_and_inside_their_limits() {
        let a = robots::random(12).unwrap();
        let b = robots::random(12).unwrap();
        assert_eq!(a.q, b.q);
        assert_eq!(a.chain, b.chain);
        assert!(a.chain.within_limits(&a.q));
        assert!(a.free_swinging.is_ok());
        assert!(fd_agreement(&a).unwrap() < 1e-6);
    }
}
