//! `faultline paper`: the paper's four examples (Secs. V, VI-A, VI-B, VII) reproduced —
//! gradient projection from the paper's kind of start, and the global worst and best over
//! every self-motion loop inside the limits, which the paper could not give — with their
//! figures as SVG, a table, and the numbers as JSON (a contract: add fields, never rename).
//!
//! The robot files are the repository's fixtures, compiled in, so the command runs from
//! any directory.

pub mod calibration;
pub mod figure;
pub mod free_swinging;
pub mod link12;
pub mod planar;
pub mod shared;
pub mod views;

use std::fmt::Write;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use super::common::{CliError, CliResult};

/// One of the paper's examples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Example {
    /// Sec. V: the three-link planar arm, free-swinging failures, f = Σ δ̂_i (Fig. 5).
    Planar,
    /// Sec. VI-A: the K-1207i, 0.1 rad calibration error, the L on the hand (Figs. 6, 7).
    K1207iCalibration,
    /// Sec. VI-B: the K-1207i, free-swinging joint 1, every link's solid (Fig. 8).
    K1207iFreeSwinging,
    /// Sec. VII: the 12-link arm, o_6 minimised, algorithmic redundancy (Fig. 9).
    Link12,
}

/// Arguments of `faultline paper`.
#[derive(Debug, Clone, clap::Args)]
pub struct PaperArgs {
    /// Directory for the SVG figures (created if missing).
    #[arg(long, default_value = "target/paper")]
    out: PathBuf,
    /// Run one example only.
    #[arg(long, value_enum)]
    only: Option<Example>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// The JSON of `faultline paper --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct PaperOut {
    /// Sec. V.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planar: Option<planar::PlanarOut>,
    /// Sec. VI-A.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k1207i_calibration: Option<calibration::CalibrationOut>,
    /// Sec. VI-B.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub k1207i_free_swinging: Option<free_swinging::FreeSwingingOut>,
    /// Sec. VII.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub link12: Option<link12::Link12Out>,
    /// The SVG files written.
    pub figures: Vec<String>,
    /// The 3-D views written (`faultline view`'s page, one per example).
    pub views: Vec<String>,
    /// Wall-clock time of the whole run, s.
    pub seconds: f64,
}

/// Where the figures go, created if missing.
fn out_dir(dir: &Path) -> CliResult<()> {
    std::fs::create_dir_all(dir)
        .map_err(|source| CliError::OutDir { path: dir.display().to_string(), source })?;
    Ok(())
}

/// Runs the examples asked for, writes their figures into `args.out`, and returns the report.
pub fn compute(args: &PaperArgs, progress: bool) -> CliResult<PaperOut> {
    let started = Instant::now();
    out_dir(&args.out)?;
    let wanted = |e: Example| args.only.is_none_or(|o| o == e);
    let steps = [Example::Planar, Example::K1207iCalibration, Example::K1207iFreeSwinging, Example::Link12]
        .into_iter()
        .filter(|&e| wanted(e))
        .count();
    let bar = if progress {
        ProgressBar::with_draw_target(Some(steps as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    if let Ok(style) = ProgressStyle::with_template("{bar:24} {pos}/{len} {elapsed} {msg}") {
        bar.set_style(style);
    }
    let mut figures = Vec::new();
    let mut out = PaperOut {
        planar: None,
        k1207i_calibration: None,
        k1207i_free_swinging: None,
        link12: None,
        figures: vec![],
        views: vec![],
        seconds: 0.0,
    };
    if wanted(Example::Planar) {
        bar.set_message("Sec. V: the planar arm");
        out.planar = Some(planar::run(&args.out, &mut figures)?);
        bar.inc(1);
    }
    if wanted(Example::K1207iCalibration) {
        bar.set_message("Sec. VI-A: K-1207i, calibration error");
        out.k1207i_calibration = Some(calibration::run(&args.out, &mut figures)?);
        bar.inc(1);
    }
    if wanted(Example::K1207iFreeSwinging) {
        bar.set_message("Sec. VI-B: K-1207i, free-swinging joint 1");
        out.k1207i_free_swinging = Some(free_swinging::run(&args.out, &mut figures)?);
        bar.inc(1);
    }
    if wanted(Example::Link12) {
        bar.set_message("Sec. VII: the 12-link arm");
        out.link12 = Some(link12::run(&args.out, &mut figures)?);
        bar.inc(1);
    }
    bar.set_message("3-D views");
    out.views = views::write(&args.out, &out)?.iter().map(|p| p.display().to_string()).collect();
    bar.finish_and_clear();
    out.figures = figures.iter().map(|p: &PathBuf| p.display().to_string()).collect();
    out.seconds = started.elapsed().as_secs_f64();
    Ok(out)
}

/// The table of a report.
pub fn table(r: &PaperOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    if let Some(p) = &r.planar {
        planar::table(&mut s, p)?;
    }
    if let Some(c) = &r.k1207i_calibration {
        calibration::table(&mut s, c)?;
    }
    if let Some(f) = &r.k1207i_free_swinging {
        free_swinging::table(&mut s, f)?;
    }
    if let Some(l) = &r.link12 {
        link12::table(&mut s, l)?;
    }
    writeln!(s, "\nfigures ({:.1} s):", r.seconds)?;
    for f in &r.figures {
        writeln!(s, "  {f}")?;
    }
    writeln!(s, "3-D views (open in a browser):")?;
    for v in &r.views {
        writeln!(s, "  {v}")?;
    }
    Ok(s)
}

/// Runs `faultline paper` and returns what to print.
pub fn run(args: &PaperArgs) -> CliResult<String> {
    let report = compute(args, std::io::stderr().is_terminal())?;
    super::finite::check(&report)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    Ok(table(&report)?)
}
