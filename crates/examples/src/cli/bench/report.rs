//! What `faultline bench` reports: the JSON (a contract: add fields, never rename), the
//! machine it ran on, and the table printed without `--json`.

use std::fmt::Write;

use serde::Serialize;

use super::cases::CALIBRATION_BOUND;
use super::timing::human;

/// One timed case of `faultline bench --json` (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct CaseOut {
    /// The case (one of [`CASES`](super::cases::CASES)).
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
    /// Every case timed, robot by robot in [`CASES`](super::cases::CASES) order.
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

/// The machine and build of this run.
pub fn machine() -> MachineOut {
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
