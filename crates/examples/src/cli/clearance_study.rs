//! `faultline clearance-study`: issue 31's question on a robot in a work cell — over the
//! self-motion loops of many hand poses, is the configuration minimising Σδ̂ (path-length φ)
//! collision-free along every joint's failure motion, and how much clearance does it give
//! up against the clearance-maximising configuration of the same loop? A summary, the
//! per-pose numbers as JSON, and a scatter figure (SVG).

use std::fmt::Write;
use std::path::PathBuf;

use faultline::clearance_study::{study, Study};
use faultline::clearances;
use plotters::prelude::*;
use serde::Serialize;

use super::common::{flagged, CliResult, RobotArgs};
use super::paper::figure::{write_svg, AFTER, BEFORE, GUIDE};

/// Arguments of `faultline clearance-study`.
#[derive(Debug, Clone, clap::Args)]
pub struct StudyArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Scene file (TOML `[[obstacle]]` tables).
    #[arg(long)]
    scene: PathBuf,
    /// Failure model of both Σδ̂ and the clearance.
    #[arg(long, default_value = "free-swinging")]
    failure: String,
    /// Hand poses (tool poses of seeded random configurations).
    #[arg(long, default_value_t = 100)]
    poses: usize,
    /// Seed of the poses.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Meshes as convex hulls.
    #[arg(long)]
    hull: bool,
    /// Write the scatter figure here (SVG).
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Print JSON instead of a summary.
    #[arg(long)]
    json: bool,
}

/// The JSON of `faultline clearance-study --json`.
#[derive(Debug, Serialize)]
pub struct StudyOut {
    /// The chain's name.
    pub robot: String,
    /// The scene file.
    pub scene: String,
    /// The failure spec.
    pub failure: String,
    /// Poses analysed.
    pub poses: usize,
    /// Poses skipped (loop did not trace or lies outside the limits).
    pub skipped: usize,
    /// Sampled configurations dropped because they touch an obstacle themselves.
    pub rejected: usize,
    /// Poses whose Σδ̂ minimiser is collision-free.
    pub min_cost_free: usize,
    /// Poses whose loop has a collision-free point (the clearance maximiser is free).
    pub some_free: usize,
    /// Median over poses of max clearance − clearance at the Σδ̂ minimiser, m (contact counted as 0 clearance).
    pub median_given_up: f64,
    /// Mean of the same, m.
    pub mean_given_up: f64,
    /// Over the poses whose loop has a collision-free point: median clearance given up, m.
    pub median_given_up_where_free: f64,
    /// Over the same poses: mean clearance given up, m.
    pub mean_given_up_where_free: f64,
    /// Per pose: [clearance at the Σδ̂ minimiser, max clearance], m (negative: contact).
    pub pairs: Vec<[f64; 2]>,
    /// Per pose: Σδ̂ at its minimiser (m², path-length φ).
    pub min_cost: Vec<f64>,
}

/// Runs `faultline clearance-study` and returns what to print.
pub fn run(args: &StudyArgs) -> CliResult<String> {
    let out = compute(args)?;
    super::finite::check(&out)?;
    if let Some(path) = &args.svg {
        figure(path, &out)?;
    }
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    let mut s = String::new();
    writeln!(s, "robot {} — scene {} — failure {} — {} poses (seed {}), {} skipped, {} sampled configurations in contact dropped", out.robot, out.scene, out.failure, out.poses, args.seed, out.skipped, out.rejected)?;
    writeln!(
        s,
        "Σδ̂ minimiser collision-free: {} of {} ({:.0} %)",
        out.min_cost_free,
        out.poses,
        pct(out.min_cost_free, out.poses)
    )?;
    writeln!(
        s,
        "some configuration of the loop collision-free: {} of {} ({:.0} %)",
        out.some_free,
        out.poses,
        pct(out.some_free, out.poses)
    )?;
    writeln!(
        s,
        "clearance given up by the Σδ̂ minimiser: median {:.1} mm, mean {:.1} mm",
        out.median_given_up * 1e3,
        out.mean_given_up * 1e3
    )?;
    writeln!(
        s,
        "  where the loop has a collision-free point: median {:.1} mm, mean {:.1} mm",
        out.median_given_up_where_free * 1e3,
        out.mean_given_up_where_free * 1e3
    )?;
    Ok(s)
}

fn pct(a: usize, b: usize) -> f64 {
    100.0 * a as f64 / b.max(1) as f64
}

/// Computes the study's report.
pub fn compute(args: &StudyArgs) -> CliResult<StudyOut> {
    let model = args.robot.model()?;
    let scene = clearances::load_scene(&args.scene).map_err(flagged)?;
    let Study { poses, skipped, rejected } =
        study(&model, &scene, &args.failure, args.poses, args.seed, args.hull).map_err(flagged)?;
    let mut given: Vec<f64> =
        poses.iter().map(|p| p.max_clearance.max(0.0) - p.clearance_at_min_cost.max(0.0)).collect();
    given.sort_by(f64::total_cmp);
    let stats = |v: &[f64]| {
        let median = if v.is_empty() { 0.0 } else { v[v.len() / 2] };
        (median, v.iter().sum::<f64>() / v.len().max(1) as f64)
    };
    let (median, mean) = stats(&given);
    let mut free: Vec<f64> = poses
        .iter()
        .filter(|p| p.max_clearance > 0.0)
        .map(|p| p.max_clearance - p.clearance_at_min_cost.max(0.0))
        .collect();
    free.sort_by(f64::total_cmp);
    let (median_free, mean_free) = stats(&free);
    Ok(StudyOut {
        robot: model.chain().name.clone(),
        scene: args.scene.display().to_string(),
        failure: args.failure.clone(),
        poses: poses.len(),
        skipped,
        rejected,
        min_cost_free: poses.iter().filter(|p| p.clearance_at_min_cost > 0.0).count(),
        some_free: poses.iter().filter(|p| p.max_clearance > 0.0).count(),
        median_given_up: median,
        mean_given_up: mean,
        median_given_up_where_free: median_free,
        mean_given_up_where_free: mean_free,
        pairs: poses.iter().map(|p| [p.clearance_at_min_cost, p.max_clearance]).collect(),
        min_cost: poses.iter().map(|p| p.min_cost).collect(),
    })
}

/// The scatter: per pose, the clearance at the Σδ̂ minimiser against the loop's best.
fn figure(path: &std::path::Path, out: &StudyOut) -> CliResult<()> {
    let mm = |v: f64| v.max(0.0) * 1e3;
    let top = out.pairs.iter().map(|p| mm(p[1])).fold(10.0, f64::max) * 1.05;
    let caption = vec![
        format!(
            "{} in {}, failure {}: per hand pose (one dot), the worst joint's clearance along its failure motion at the Σδ̂ minimiser of the self-motion loop (x) and the most any point of that loop gives (y); contact drawn at 0.",
            out.robot, out.scene, out.failure
        ),
        format!(
            "{} poses: the Σδ̂ minimiser is collision-free at {} ({:.0} %); the loop has a collision-free point at {} ({:.0} %); where it has, the Σδ̂ minimiser gives up a median {:.1} mm (mean {:.1} mm) of clearance.",
            out.poses,
            out.min_cost_free,
            pct(out.min_cost_free, out.poses),
            out.some_free,
            pct(out.some_free, out.poses),
            out.median_given_up_where_free * 1e3,
            out.mean_given_up_where_free * 1e3
        ),
    ];
    write_svg(path, (640, 520), &caption, |area| {
        let mut chart = ChartBuilder::on(area)
            .caption("Clearance at the Σδ̂ minimiser against the loop's most", ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..top, 0.0..top)?;
        chart
            .configure_mesh()
            .x_desc("clearance at the Σδ̂ minimiser (mm)")
            .y_desc("largest clearance on the loop (mm)")
            .draw()?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (top, top)],
            GUIDE.stroke_width(1),
        )))?;
        chart.draw_series(out.pairs.iter().map(|p| {
            let color = if p[0] > 0.0 { BEFORE } else { AFTER };
            Circle::new((mm(p[0]), mm(p[1])), 3, color.filled())
        }))?;
        Ok(())
    })
}
