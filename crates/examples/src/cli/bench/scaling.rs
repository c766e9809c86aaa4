//! `faultline bench --scaling`: FK, all-joint δ̂ and all-joint ∇δ̂ timed on the seeded
//! random chains at n = 10 … 2000, the growth exponents fitted by least squares of
//! log(time) on log(n) over n ≥ [`FIT_FROM`] (and the two-point exponent 100 → 1000 the
//! targets are stated in), a table, and a log-log SVG plot.

use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

use faultline_measures::MeasureScratch;

/// The joint count from which ∇δ̂'s rows run in parallel.
const PARALLEL_FROM: usize = MeasureScratch::PARALLEL_FROM;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use plotters::prelude::*;
use serde::Serialize;

use super::super::common::{CliError, CliResult};
use super::super::paper::figure::{write_svg, AFTER, BEFORE, GUIDE, OBJECT};
use super::cases::{run_case, BenchError, Outcome, CALIBRATION_BOUND};
use super::report::{machine, MachineOut};
use super::robots;
use super::timing::{human, Plan};

/// The chain sizes of a run; `--quick` stops at 1000.
pub const SIZES: [usize; 8] = [10, 20, 50, 100, 200, 500, 1000, 2000];

/// Where the plot goes without `--out`.
pub const DEFAULT_OUT: &str = "target/bench/scaling.svg";

/// The largest size of a `--quick` run.
pub const QUICK_MAX: usize = 1000;

/// The least-squares fit uses the sizes n ≥ this (below it, fixed costs hide the growth).
pub const FIT_FROM: usize = 100;

/// The sizes of the two-point exponent (the targets are stated in it).
pub const TWO_POINT: (usize, usize) = (100, 1000);

/// The targets of the two-point exponents: δ̂ values, ∇δ̂.
pub const TARGETS: (f64, f64) = (1.1, 2.1);

/// The three timed cases, their JSON names and their legend names.
const QUANTITIES: [(&str, &str, &str); 3] =
    [("fk", "fk", "FK"), ("delta_values", "values", "δ̂ values"), ("delta_gradients", "gradients", "∇δ̂")];

/// The growth exponents of one quantity.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ExponentOut {
    /// Slope of the least-squares line of ln(time) on ln(n) over n ≥ [`FIT_FROM`].
    pub least_squares: f64,
    /// Its intercept: time ≈ e^intercept · n^least_squares ns.
    pub intercept: f64,
    /// ln(t(1000) / t(100)) / ln(10) (null if a size is missing).
    pub two_point_100_1000: Option<f64>,
    /// The bound on the two-point exponent (values 1.1, gradients 2.1; null for FK).
    pub target: Option<f64>,
}

/// The exponents of the three quantities.
#[derive(Debug, Clone, Serialize)]
pub struct ExponentsOut {
    /// The fitted sizes: n ≥ this.
    pub fit_from_n: usize,
    /// Forward kinematics.
    pub fk: ExponentOut,
    /// All-joint δ̂.
    pub values: ExponentOut,
    /// All-joint ∇δ̂.
    pub gradients: ExponentOut,
}

/// The measurements of a scaling run.
#[derive(Debug, Clone, Serialize)]
pub struct ScalingData {
    /// Degrees of freedom of the random chains, ascending.
    pub n: Vec<usize>,
    /// Median per-call time of `fk` at each n, ns.
    pub fk_ns: Vec<f64>,
    /// Median per-call time of `delta_values` at each n, ns.
    pub values_ns: Vec<f64>,
    /// Median per-call time of `delta_gradients` at each n, ns.
    pub gradients_ns: Vec<f64>,
    /// The growth exponents.
    pub exponents: ExponentsOut,
}

/// The JSON of `faultline bench --scaling --json` (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct ScalingOut {
    /// The times and the exponents.
    pub scaling: ScalingData,
    /// The SVG written.
    pub figure: String,
    /// Whether this was a `--quick` run.
    pub quick: bool,
    /// Where it ran.
    pub machine: MachineOut,
    /// Threads ∇δ̂'s rows ran on from n = `PARALLEL_FROM` (rayon's pool: `RAYON_NUM_THREADS`,
    /// else one per core; 1 without faultline-measures' feature `parallel`).
    pub gradient_threads: usize,
    /// The 1-minute load average when the run started (/proc/loadavg; null elsewhere):
    /// above the core count, other processes shared the CPU and the times read high.
    pub load_average: Option<f64>,
    /// Wall-clock time of the whole run (chains generated, plot written), s.
    pub seconds: f64,
}

/// Least squares of ln(t) on ln(n): (slope, intercept), so t ≈ e^intercept · n^slope.
/// NaN when fewer than two distinct n are given.
pub fn fit_exponent(n: &[f64], t: &[f64]) -> (f64, f64) {
    let x: Vec<f64> = n.iter().map(|v| v.ln()).collect();
    let y: Vec<f64> = t.iter().map(|v| v.ln()).collect();
    let k = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / k, y.iter().sum::<f64>() / k);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    let slope = if sxx > 0.0 { sxy / sxx } else { f64::NAN };
    (slope, my - slope * mx)
}

/// The exponents of one series of medians `t` at sizes `n`.
fn exponent(n: &[usize], t: &[f64], target: Option<f64>) -> ExponentOut {
    let (fit_n, fit_t): (Vec<f64>, Vec<f64>) =
        n.iter().zip(t).filter(|(&n, _)| n >= FIT_FROM).map(|(&n, &t)| (n as f64, t)).unzip();
    let (least_squares, intercept) = fit_exponent(&fit_n, &fit_t);
    let at = |m: usize| n.iter().position(|&v| v == m).map(|i| t[i]);
    let two_point_100_1000 = match (at(TWO_POINT.0), at(TWO_POINT.1)) {
        (Some(a), Some(b)) => Some((b / a).ln() / (TWO_POINT.1 as f64 / TWO_POINT.0 as f64).ln()),
        _ => None,
    };
    ExponentOut { least_squares, intercept, two_point_100_1000, target }
}

/// Times the three quantities at every size and writes the plot to `out`.
pub fn compute(plan: &Plan, quick: bool, out: &Path, progress: bool) -> CliResult<ScalingOut> {
    let started = Instant::now();
    let load_average = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().and_then(|v| v.parse().ok()));
    let sizes: Vec<usize> = SIZES.iter().copied().filter(|&n| !quick || n <= QUICK_MAX).collect();
    let bar = if progress {
        ProgressBar::with_draw_target(
            Some((sizes.len() * QUANTITIES.len()) as u64),
            ProgressDrawTarget::stderr(),
        )
    } else {
        ProgressBar::hidden()
    };
    if let Ok(style) = ProgressStyle::with_template("{bar:24} {pos}/{len} {elapsed} {msg}") {
        bar.set_style(style);
    }
    let mut times: [Vec<f64>; 3] = Default::default();
    for &n in &sizes {
        let r = robots::random(n)?;
        for (k, &(case, _, _)) in QUANTITIES.iter().enumerate() {
            bar.set_message(format!("{case} on {}", r.name));
            let outcome = run_case(case, &r, plan).map_err(|source| BenchError::Case {
                case,
                robot: r.name.clone(),
                source,
            })?;
            match outcome {
                Outcome::Timed(t, _) => times[k].push(t.median_ns),
                Outcome::Skipped(reason) => unreachable!("{case} is never skipped: {reason}"),
            }
            bar.inc(1);
        }
    }
    bar.finish_and_clear();
    let [fk_ns, values_ns, gradients_ns] = times;
    let exponents = ExponentsOut {
        fit_from_n: FIT_FROM,
        fk: exponent(&sizes, &fk_ns, None),
        values: exponent(&sizes, &values_ns, Some(TARGETS.0)),
        gradients: exponent(&sizes, &gradients_ns, Some(TARGETS.1)),
    };
    let mut report = ScalingOut {
        scaling: ScalingData { n: sizes, fk_ns, values_ns, gradients_ns, exponents },
        figure: out.display().to_string(),
        quick,
        machine: machine(),
        gradient_threads: faultline_measures::MeasureScratch::gradient_threads(),
        load_average,
        seconds: 0.0,
    };
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|source| CliError::OutDir { path: dir.display().to_string(), source })?;
    }
    plot(&report, out)?;
    report.seconds = started.elapsed().as_secs_f64();
    Ok(report)
}

/// "1 thread", "2 threads".
fn threads(k: usize) -> String {
    format!("{k} thread{}", if k == 1 { "" } else { "s" })
}

/// The machine, build and load, as the table and the plot caption say them.
fn machine_line(r: &ScalingOut) -> String {
    let m = &r.machine;
    format!(
        "{} build ({}), {} threads, {} {}{}{}",
        m.build,
        m.instruction_set,
        m.cores,
        m.os,
        m.arch,
        m.cpu.as_deref().map(|c| format!(", {c}")).unwrap_or_default(),
        r.load_average.map(|l| format!(", load average {l:.1} at the start")).unwrap_or_default()
    )
}

fn exponent_text(e: &ExponentOut) -> String {
    let two = e.two_point_100_1000.map_or("—".to_string(), |v| format!("{v:.2}"));
    format!("{:.2} (least squares, n ≥ {FIT_FROM}), {two} (100 → 1000)", e.least_squares)
}

/// The table of a scaling run: medians per n, then the exponents against the targets.
pub fn table(r: &ScalingOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    let d = &r.scaling;
    writeln!(
        s,
        "faultline bench --scaling{} — {} — {:.1} s",
        if r.quick { " --quick" } else { "" },
        machine_line(r),
        r.seconds
    )?;
    if r.machine.build == "debug" {
        writeln!(
            s,
            "note: a debug build — time a release build (cargo run --release) for numbers that mean anything"
        )?;
    }
    writeln!(
        s,
        "median per-call time on the seeded random chains random-n; δ̂: calibration q̃ = {CALIBRATION_BOUND} on every joint, Euclidean φ, frames given"
    )?;
    writeln!(s, "\n{:>6} {:>10} {} {}", "n", "fk", right("δ̂ values", 12), right("∇δ̂", 12))?;
    for i in 0..d.n.len() {
        writeln!(
            s,
            "{:>6} {:>10} {:>12} {:>12}",
            d.n[i],
            human(d.fk_ns[i]),
            human(d.values_ns[i]),
            human(d.gradients_ns[i])
        )?;
    }
    writeln!(s, "\ngrowth exponent of time in n:")?;
    let e = &d.exponents;
    for (name, x) in [("fk", &e.fk), ("δ̂ values", &e.values), ("∇δ̂", &e.gradients)] {
        let verdict = match (x.target, x.two_point_100_1000) {
            (Some(t), Some(v)) => format!("  — target ≤ {t}: {}", if v <= t { "met" } else { "NOT met" }),
            _ => String::new(),
        };
        writeln!(s, "  {} {}{verdict}", left(name, 10), exponent_text(x))?;
    }
    writeln!(
        s,
        "(∇δ̂ splits its rows over {} from n = {PARALLEL_FROM}: faultline-measures' default feature parallel, RAYON_NUM_THREADS)",
        threads(r.gradient_threads)
    )?;
    writeln!(s, "plot: {}", r.figure)?;
    Ok(s)
}

/// Characters as they show: combining marks (the hat of δ̂) take no column.
fn columns(s: &str) -> usize {
    s.chars().filter(|c| !('\u{300}'..='\u{36f}').contains(c)).count()
}

/// `s` right-aligned in `width` columns.
fn right(s: &str, width: usize) -> String {
    format!("{}{s}", " ".repeat(width.saturating_sub(columns(s))))
}

/// `s` left-aligned in `width` columns.
fn left(s: &str, width: usize) -> String {
    format!("{s}{}", " ".repeat(width.saturating_sub(columns(s))))
}

/// Tick labels of a log axis: 10, 20, 50, 100, …, 1000 as plain numbers; 2000 as 2k etc.
fn tick(v: f64) -> String {
    let mantissa = v / 10f64.powf(v.log10().floor());
    if !((mantissa - 1.0).abs() < 1e-6 || (mantissa - 2.0).abs() < 1e-6 || (mantissa - 5.0).abs() < 1e-6) {
        return String::new();
    }
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let digits = (-v.log10().floor()) as usize;
        format!("{v:.digits$}")
    }
}

/// Writes the log-log plot of `r` to `path`.
fn plot(r: &ScalingOut, path: &Path) -> CliResult<()> {
    let d = &r.scaling;
    let e = &d.exponents;
    let us = |t: &[f64]| t.iter().map(|v| v / 1e3).collect::<Vec<f64>>();
    let series = [
        (us(&d.fk_ns), &e.fk, BEFORE),
        (us(&d.values_ns), &e.values, OBJECT),
        (us(&d.gradients_ns), &e.gradients, AFTER),
    ];
    let n: Vec<f64> = d.n.iter().map(|&v| v as f64).collect();
    let (nlo, nhi) = (n[0] / 1.3, n[n.len() - 1] * 1.3);
    let all = series.iter().flat_map(|s| s.0.iter().copied());
    let (tlo, thi) = all.fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
    let (tlo, thi) = (tlo / 2.0, thi * 2.5);
    let caption = vec![
        format!(
            "faultline bench --scaling{}: median time per call against n on the seeded random revolute chains random-n (links ≈ 4/n m, inertials as interest objects).",
            if r.quick { " --quick" } else { "" }
        ),
        format!(
            "δ̂ values and ∇δ̂: every joint, calibration q̃ = {CALIBRATION_BOUND}, Euclidean φ, frames given. Lines: least squares of ln t on ln n over n ≥ {FIT_FROM}; targets 100 → 1000: δ̂ ≤ {}, ∇δ̂ ≤ {}.",
            TARGETS.0, TARGETS.1
        ),
        format!(
            "∇δ̂ splits its rows over {} from n = {PARALLEL_FROM} (faultline-measures' default feature parallel). Machine: {}.",
            threads(r.gradient_threads),
            machine_line(r)
        ),
    ];
    write_svg(path, (900, 560), &caption, |area| {
        let mut chart = ChartBuilder::on(area)
            .caption("Time per call against chain length (log-log)", ("sans-serif", 16))
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d((nlo..nhi).log_scale(), (tlo..thi).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("n (joints)")
            .y_desc("time per call (µs)")
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .light_line_style(RGBColor(235, 235, 235))
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14))
            .draw()?;
        let fit_lo = FIT_FROM as f64;
        for ((t, x, color), (_, _, name)) in series.iter().zip(QUANTITIES) {
            let color = *color;
            let line: Vec<(f64, f64)> = [fit_lo, n[n.len() - 1]]
                .iter()
                .map(|&m| (m, (x.intercept + x.least_squares * m.ln()).exp() / 1e3))
                .collect();
            chart
                .draw_series(LineSeries::new(line, color.stroke_width(2)))?
                .label(format!(
                    "{name}: fitted exponent {:.2} (n ≥ {FIT_FROM});  100 → 1000: {}",
                    x.least_squares,
                    x.two_point_100_1000.map_or("—".into(), |v| format!("{v:.2}"))
                ))
                .legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (18, 0)], color.stroke_width(2))
                        + Circle::new((9, 0), 4, color.filled())
                });
            chart.draw_series(n.iter().zip(t).map(|(&m, &v)| Circle::new((m, v), 4, color.filled())))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(GUIDE)
            .label_font(("sans-serif", 12))
            .draw()?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_recovers_an_exact_power_law() {
        let n = [100.0, 200.0, 500.0, 1000.0, 2000.0];
        let t: Vec<f64> = n.iter().map(|v: &f64| 3.5 * v * v).collect();
        let (slope, intercept) = fit_exponent(&n, &t);
        assert!((slope - 2.0).abs() < 1e-12, "{slope}");
        assert!((intercept - 3.5f64.ln()).abs() < 1e-10, "{intercept}");
        let t: Vec<f64> = n.iter().map(|v: &f64| 7.0 * v).collect();
        assert!((fit_exponent(&n, &t).0 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_fit_is_the_closed_form_least_squares_slope() {
        // Three points off a line: ln t = (0, 1, 3) at ln n = (0, 1, 2) → slope 1.5, intercept −1/6.
        let e = std::f64::consts::E;
        let (slope, intercept) = fit_exponent(&[1.0, e, e * e], &[1.0, e, e.powi(3)]);
        assert!((slope - 1.5).abs() < 1e-12, "{slope}");
        assert!((intercept + 1.0 / 6.0).abs() < 1e-12, "{intercept}");
        assert!(fit_exponent(&[5.0], &[1.0]).0.is_nan());
    }

    #[test]
    fn the_exponents_use_n_from_100_and_the_two_point_sizes() {
        let n = [10, 50, 100, 1000, 2000];
        // t = n² above 100, a large fixed cost below it (which the fit must ignore).
        let t: Vec<f64> = n.iter().map(|&v| if v < 100 { 1e9 } else { (v * v) as f64 }).collect();
        let x = exponent(&n, &t, Some(2.1));
        assert!((x.least_squares - 2.0).abs() < 1e-12);
        assert!((x.two_point_100_1000.unwrap() - 2.0).abs() < 1e-12);
        assert!(exponent(&[10, 100, 200], &[1.0, 2.0, 3.0], None).two_point_100_1000.is_none());
    }

    #[test]
    fn log_ticks_label_1_2_5_only() {
        assert_eq!(tick(10.0), "10");
        assert_eq!(tick(2000.0), "2000");
        assert_eq!(tick(0.5), "0.5");
        assert_eq!(tick(0.02), "0.02");
        assert_eq!(tick(30.0), "");
    }
}
