//! `faultline map`, `faultline map-merge` and `faultline map-plot`: workspace
//! failure-tolerance maps — at every hand position of a grid, reachable or not and the
//! best and worst failure cost over the self-motion — computed whole or in deterministic
//! shards, joined, and drawn as a heat map of one z-slice.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use faultline::mapping::{self, MapSpec};
use faultline_maps::{write_map, Grid, MapOptions, Shard};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use nalgebra::UnitQuaternion;
use plotters::prelude::*;
use serde::Serialize;

use super::common::{flagged, CliError, CliResult, PoseArgs, RobotArgs};
use super::cost::{CostArgs, TaskArg};

/// Arguments of `faultline map`.
#[derive(Debug, Clone, clap::Args)]
pub struct MapArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// The grid of tool positions (m, base frame): `X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ`, x fastest.
    #[arg(long, allow_hyphen_values = true)]
    grid: String,
    /// Tool orientation at every point as roll, pitch, yaw about fixed x, y, z (rad): `r,p,y`.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "rotation")]
    rpy: Option<String>,
    /// Tool orientation as a rotation matrix, 9 values row by row: `r11,r12,...,r33`.
    #[arg(long, allow_hyphen_values = true)]
    rotation: Option<String>,
    /// What the hand keeps: `pose` (6 rows), `position` (3) or `plane` (x, y: 2).
    #[arg(long, value_enum, default_value_t = TaskArg::Pose)]
    task: TaskArg,
    #[command(flatten)]
    cost: CostArgs,
    /// Compute only shard K of N (`K/N`): a contiguous block of the grid; `map-merge` joins the N files.
    #[arg(long)]
    shard: Option<String>,
    /// The map file: `.csv` or `.parquet` (a build with the `parquet` feature).
    #[arg(long)]
    out: PathBuf,
    /// Random IK starts per point (the self-motion loop search's starts).
    #[arg(long, default_value_t = MapOptions::default().starts)]
    starts: usize,
    /// Inner IK restarts per start.
    #[arg(long, default_value_t = MapOptions::default().ik_restarts)]
    ik_restarts: usize,
    /// The map's seed (each point's starts depend only on it and the point's grid index).
    #[arg(long, default_value_t = MapOptions::default().seed)]
    seed: u64,
    /// Print a JSON summary instead of a line of text.
    #[arg(long)]
    json: bool,
}

/// The summary of `faultline map --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct MapOut {
    /// Grid points computed (this shard's).
    pub points: usize,
    /// Of those, how many are reachable inside the limits.
    pub reachable: usize,
    /// Reachable points without extrema (a trace failure, a cost refused): their `error` column says why.
    pub errors: usize,
    /// Points of the whole grid.
    pub grid_points: usize,
    /// The shard, `K/N`.
    pub shard: String,
    /// The first and one-past-last grid index of the shard.
    pub indices: [usize; 2],
    /// Wall-clock time of the computation, s (loading the robot and writing the file excluded).
    pub seconds: f64,
    /// Wall-clock milliseconds per point.
    pub ms_per_point: f64,
    /// Worker threads (rayon; `RAYON_NUM_THREADS` sets it).
    pub threads: usize,
    /// The map file written.
    pub out: String,
}

/// Bad `map-plot` input.
fn plot_error(path: &str, problem: String) -> CliError {
    CliError::Figure { path: path.to_string(), problem }
}

fn rotation_of(args: &MapArgs) -> CliResult<UnitQuaternion<f64>> {
    let pose =
        PoseArgs { xyz: None, rpy: args.rpy.clone(), rotation: args.rotation.clone(), position_only: false };
    let orientation = pose.orientation()?;
    if !orientation.is_given() && args.task == TaskArg::Pose {
        return Err(CliError::NoOrientation.into());
    }
    orientation.rotation().map_err(flagged)
}

/// Computes `faultline map` and writes its file; `progress` draws a bar on stderr.
pub fn compute(args: &MapArgs, progress: bool) -> CliResult<MapOut> {
    // the library's error names the value; the flag that carried it is the command line's
    let grid = Grid::parse(&args.grid).map_err(|e| format!("--grid: {e}"))?;
    let shard = match &args.shard {
        Some(s) => Shard::parse(s).map_err(|e| format!("--shard: {e}"))?,
        None => Shard::whole(),
    };
    faultline_maps::Format::of(&args.out)?;
    let rotation = rotation_of(args)?;
    let model = args.robot.model()?;
    let options = MapOptions {
        starts: args.starts,
        ik_restarts: args.ik_restarts,
        seed: args.seed,
        ..MapOptions::default()
    };
    let spec = MapSpec { grid, rotation, task: args.task.kind(), cost: args.cost.spec(), shard, options };
    let indices = shard.indices(grid.len());
    let bar = if progress {
        ProgressBar::with_draw_target(Some(indices.len() as u64), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} points  {elapsed} (eta {eta})") {
        bar.set_style(style);
    }
    let started = Instant::now();
    let table = spec.compute(&model, &|| bar.inc(1)).map_err(flagged)?;
    let seconds = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    write_map(&table, &args.out)?;
    let points = table.rows.len();
    Ok(MapOut {
        points,
        reachable: table.rows.iter().filter(|r| r.reachable).count(),
        errors: table.rows.iter().filter(|r| r.error.is_some()).count(),
        grid_points: grid.len(),
        shard: shard.to_string(),
        indices: [indices.start, indices.end],
        seconds,
        ms_per_point: if points > 0 { 1e3 * seconds / points as f64 } else { 0.0 },
        threads: rayon_threads(),
        out: args.out.display().to_string(),
    })
}

fn rayon_threads() -> usize {
    std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

fn summary(r: &MapOut) -> String {
    format!(
        "{} points (shard {}, indices {}..{} of {}): {} reachable, {} with errors; {:.2} s, {:.2} ms per point on {} threads; wrote {}\n",
        r.points,
        r.shard,
        r.indices[0],
        r.indices[1],
        r.grid_points,
        r.reachable,
        r.errors,
        r.seconds,
        r.ms_per_point,
        r.threads,
        r.out
    )
}

/// Runs `faultline map` and returns what to print.
pub fn run(args: &MapArgs) -> CliResult<String> {
    let report = compute(args, !args.json && std::io::stderr().is_terminal())?;
    super::finite::check(&report)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    Ok(summary(&report))
}

/// Arguments of `faultline map-merge`.
#[derive(Debug, Clone, clap::Args)]
pub struct MapMergeArgs {
    /// The merged map file: `.csv` or `.parquet`.
    #[arg(long)]
    out: PathBuf,
    /// The shard files (`.csv` or `.parquet`, any order).
    #[arg(required = true)]
    shards: Vec<PathBuf>,
    /// Print a JSON summary instead of a line of text.
    #[arg(long)]
    json: bool,
}

/// The summary of `faultline map-merge --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct MergeOut {
    /// Shard files read.
    pub shards: usize,
    /// Grid points in the merged map.
    pub points: usize,
    /// Of those, reachable.
    pub reachable: usize,
    /// The merged map file.
    pub out: String,
}

/// Runs `faultline map-merge` and returns what to print.
pub fn run_merge(args: &MapMergeArgs) -> CliResult<String> {
    faultline_maps::Format::of(&args.out)?;
    let mut tables = Vec::with_capacity(args.shards.len());
    for p in &args.shards {
        tables.push((p.display().to_string(), mapping::read(p)?));
    }
    let shards = tables.len();
    let merged = mapping::merge(tables)?;
    write_map(&merged, &args.out)?;
    let out = MergeOut {
        shards,
        points: merged.rows.len(),
        reachable: merged.rows.iter().filter(|r| r.reachable).count(),
        out: args.out.display().to_string(),
    };
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    Ok(format!(
        "merged {} shards: {} points, {} reachable; wrote {}\n",
        out.shards, out.points, out.reachable, out.out
    ))
}

/// Arguments of `faultline map-plot`.
#[derive(Debug, Clone, clap::Args)]
pub struct MapPlotArgs {
    /// The map file (`.csv` or `.parquet`).
    #[arg(long)]
    map: PathBuf,
    /// The z of the slice (m): the grid's z value nearest it is drawn.
    #[arg(long, allow_hyphen_values = true)]
    z: f64,
    /// Draw the worst cost instead of the best.
    #[arg(long)]
    worst: bool,
    /// The SVG file.
    #[arg(long)]
    out: PathBuf,
}

/// The colour of t ∈ [0, 1]: a perceptually ordered ramp (dark blue → teal → yellow).
fn ramp(t: f64) -> RGBColor {
    const STOPS: [(f64, [f64; 3]); 5] = [
        (0.0, [68.0, 1.0, 84.0]),
        (0.25, [59.0, 82.0, 139.0]),
        (0.5, [33.0, 145.0, 140.0]),
        (0.75, [94.0, 201.0, 98.0]),
        (1.0, [253.0, 231.0, 37.0]),
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let k = STOPS.iter().position(|s| s.0 >= t).unwrap_or(STOPS.len() - 1).max(1);
    let (a, b) = (STOPS[k - 1], STOPS[k]);
    let u = (t - a.0) / (b.0 - a.0);
    let c = |i: usize| (a.1[i] + u * (b.1[i] - a.1[i])).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

/// Runs `faultline map-plot`: a heat map of the best (or worst) cost over the z-slice.
pub fn run_plot(args: &MapPlotArgs) -> CliResult<String> {
    if !args.z.is_finite() {
        return Err(CliError::NotFinite { flag: "z", value: args.z }.into());
    }
    let table = mapping::read(&args.map)?;
    let g = table.meta.grid;
    let iz = (0..g.z.count)
        .min_by(|&a, &b| (g.z.value(a) - args.z).abs().total_cmp(&(g.z.value(b) - args.z).abs()))
        .unwrap_or(0);
    let z = g.z.value(iz);
    let path = args.out.display().to_string();
    let cells: Vec<(usize, usize, Option<f64>)> = table
        .rows
        .iter()
        .filter(|r| r.cell[2] == iz)
        .map(|r| (r.cell[0], r.cell[1], if args.worst { r.worst } else { r.best }))
        .collect();
    if cells.is_empty() {
        return Err(plot_error(&path, format!("the map has no row at z = {z} m")).into());
    }
    let values: Vec<f64> = cells.iter().filter_map(|c| c.2).collect();
    let (lo, hi) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let (lo, hi) = if values.is_empty() {
        (0.0, 1.0)
    } else if hi > lo {
        (lo, hi)
    } else {
        (lo, lo + 1.0)
    };
    // cell edges halfway between grid values (a single value gets a unit-free 0.05 m cell)
    let edges = |a: &faultline_maps::GridAxis, i: usize| -> (f64, f64) {
        if a.count == 1 {
            return (a.start - 0.025, a.start + 0.025);
        }
        let h = (a.end - a.start) / (a.count - 1) as f64 / 2.0;
        let v = a.value(i);
        let (l, r) = (v - h, v + h);
        (l.min(r), l.max(r))
    };
    let (x0, _) = edges(&g.x, 0);
    let (_, x1) = edges(&g.x, g.x.count - 1);
    let (y0, _) = edges(&g.y, 0);
    let (_, y1) = edges(&g.y, g.y.count - 1);
    let (xlo, xhi) = (x0.min(x1), x0.max(x1));
    let (ylo, yhi) = (y0.min(y1), y0.max(y1));
    let what = if args.worst { "worst" } else { "best" };
    let reach = cells.iter().filter(|c| c.2.is_some()).count();
    let caption = vec![
        format!("{} — {} cost over the self-motion at z = {z:.3} m ({})", table.meta.robot, what, table.meta.cost),
        format!(
            "task {}, tool rotation (w, x, y, z) = ({:.3}, {:.3}, {:.3}, {:.3}); {} of {} cells reachable inside the limits (blank: unreachable).",
            table.meta.task,
            table.meta.rotation[0],
            table.meta.rotation[1],
            table.meta.rotation[2],
            table.meta.rotation[3],
            reach,
            cells.len()
        ),
    ];
    let (w, h) = (760u32, 600u32);
    super::paper::figure::write_svg(&args.out, (w, h), &caption, |area| {
        let (main, bar) = area.split_horizontally(w - 110);
        let mut chart = ChartBuilder::on(&main)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(50)
            .build_cartesian_2d(xlo..xhi, ylo..yhi)?;
        chart.configure_mesh().disable_mesh().x_desc("x (m)").y_desc("y (m)").draw()?;
        chart.draw_series(cells.iter().filter_map(|&(ix, iy, v)| {
            let v = v?;
            let (a, b) = edges(&g.x, ix);
            let (c, d) = edges(&g.y, iy);
            Some(Rectangle::new([(a, c), (b, d)], ramp((v - lo) / (hi - lo)).filled()))
        }))?;
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(12)
            .margin_bottom(48)
            .margin_right(40)
            .y_label_area_size(0)
            .right_y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, lo..hi)?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(6)
            // plotters sizes default labels by the area; the bar's is narrow, so set it
            .label_style(("sans-serif", 10))
            .y_label_formatter(&|v| format!("{v:.2e}"))
            .draw()?;
        let steps = 100;
        cb.draw_series((0..steps).map(|k| {
            let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
            Rectangle::new(
                [(0.0, lo + a * (hi - lo)), (1.0, lo + b * (hi - lo))],
                ramp(a + 0.5 / steps as f64).filled(),
            )
        }))?;
        Ok(())
    })?;
    Ok(format!("wrote {} ({} cost at z = {z} m, {reach} of {} cells reachable)\n", path, what, cells.len()))
}
