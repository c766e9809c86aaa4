//! Sec. V: the three-link planar arm (unit links, unit masses at the link centres, vertical
//! plane), end point (0.61, −1.92), a free-swinging failure anticipated in every joint,
//! f = Σ_i δ̂_i with φ of (3) over the link segments (ρ = 1 m⁻¹). Fig. 5: the worst and
//! best configurations, and f over the whole self-motion loop against q_1.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use faultline_failures::{failed_configuration, FailureModel, FreeSwinging};
use faultline_kinematics::Frames;
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    find_loops, project_onto_task, self_motion_extrema, CostMeasure, ExtremaOptions, FailureCost, GpOptions,
    LoopSearchOptions, ProjectionOptions, ProjectionScratch, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use plotters::prelude::*;
use serde::Serialize;

use super::figure::{write_svg, AFTER, BEFORE, GUIDE};
use super::shared::{cost_from_q, fixture, gp_pair, qrow, GpPair, QCost};
use crate::cli::common::CliResult;

/// The end point of Sec. V (m, base x-y plane).
pub const END_POINT: [f64; 2] = [0.61, -1.92];

/// Sec. V's numbers (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct PlanarOut {
    /// The end point held (m).
    pub end_point: [f64; 2],
    /// The global worst over the self-motion loop.
    pub worst: QCost,
    /// The global best over the self-motion loop.
    pub best: QCost,
    /// worst / best.
    pub ratio: f64,
    /// Every interior local minimum of f on the loop.
    pub local_minima: Vec<QCost>,
    /// Every interior local maximum of f on the loop.
    pub local_maxima: Vec<QCost>,
    /// Gradient projection from the stated start (the robot file's `home` put on the task).
    pub gradient_projection: GpPair,
    /// Self-motion loops found (multi-start IK) and their lengths (rad).
    pub loop_lengths: Vec<f64>,
    /// δ̂_1, δ̂_2, δ̂_3 at the worst configuration (the trade-off the paper describes).
    pub worst_per_joint: Vec<f64>,
    /// δ̂_1, δ̂_2, δ̂_3 at the best configuration.
    pub best_per_joint: Vec<f64>,
}

fn task() -> Task {
    let p =
        Isometry3::from_parts(Translation3::new(END_POINT[0], END_POINT[1], 0.0), UnitQuaternion::identity());
    Task::new(TaskKind::Plane, p)
}

/// Runs Sec. V and writes Fig. 5 (two SVGs) into `dir`.
pub fn run(dir: &Path, figures: &mut Vec<PathBuf>) -> CliResult<PlanarOut> {
    let robot = fixture("planar3")?;
    let chain = &robot.chain;
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let model = FreeSwinging::from_robot(&robot)?;
    let cost = FailureCost::sum(Box::new(model.clone()), PhiKind::Euclidean, moments, CostMeasure::AllLinks)?;
    let task = task();
    // The stated start: the robot file's home configuration, put on the task by Newton.
    let mut start = robot.configurations["home"].clone();
    let mut frames = Frames::new(chain);
    let mut scratch = ProjectionScratch::new(chain.dof());
    project_onto_task(chain, &task, &mut start, &mut frames, &mut scratch, &ProjectionOptions::default())?;
    let (gw, gb) = gp_pair(chain, &task, &cost, &start, &GpOptions::default())?;
    let trace = TraceOptions::default();
    let loops = find_loops(chain, &task, Some(&start), &trace, &LoopSearchOptions::default())?;
    let extrema =
        self_motion_extrema(chain, loops, &cost, &ExtremaOptions { trace, ..ExtremaOptions::default() })?;
    let (Some(worst), Some(best)) = (extrema.worst.clone(), extrema.best.clone()) else {
        unreachable!("the planar arm has no joint limits: every loop point is feasible")
    };
    let per_joint = |q: &[f64]| -> CliResult<Vec<f64>> { Ok(cost.measures(&Frames::at(chain, q)?)?.0) };
    let out = PlanarOut {
        end_point: END_POINT,
        worst: QCost::from(&worst),
        best: QCost::from(&best),
        ratio: worst.value / best.value,
        local_minima: extrema.loops.iter().flat_map(|l| l.local_minima.iter().map(QCost::from)).collect(),
        local_maxima: extrema.loops.iter().flat_map(|l| l.local_maxima.iter().map(QCost::from)).collect(),
        gradient_projection: GpPair { worst: (&gw).into(), best: (&gb).into() },
        loop_lengths: extrema.loops.iter().map(|l| l.trace.length).collect(),
        worst_per_joint: per_joint(&worst.q)?,
        best_per_joint: per_joint(&best.q)?,
    };
    // The curve: f at every traced point, against q_1 wrapped to (−π, π], split by elbow
    // branch (the sign of sin q_3).
    let mut curve: Vec<Vec<(f64, f64, bool)>> = Vec::new();
    for l in &extrema.loops {
        let mut run: Vec<(f64, f64, bool)> = Vec::new();
        for q in &l.trace.points {
            let q1 = wrap(q[0]);
            let up = q[2].sin() >= 0.0;
            let f = cost_from_q(&robot, &cost, q)?;
            if let Some(&(p1, pf, pu)) = run.last() {
                if (q1 - p1).abs() > 1.0 {
                    curve.push(std::mem::take(&mut run));
                } else if pu != up {
                    // The branch changes: the new run starts where the old one ended.
                    curve.push(std::mem::take(&mut run));
                    run.push((p1, pf, up));
                }
            }
            run.push((q1, f, up));
        }
        curve.push(run);
    }
    let path = dir.join("fig5-planar-configurations.svg");
    draw_configurations(&path, &robot, &model, &out)?;
    figures.push(path);
    let path = dir.join("fig5-planar-cost.svg");
    draw_curve(&path, &curve, &out)?;
    figures.push(path);
    Ok(out)
}

fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    a - t * ((a + std::f64::consts::PI) / t).floor()
}

/// The joint positions o_0 … o_3 in the plane (m).
fn polyline(robot: &faultline_kinematics::Robot, q: &[f64]) -> CliResult<Vec<(f64, f64)>> {
    let f = Frames::at(&robot.chain, q)?;
    Ok(f.link_poses().iter().map(|t| (t.translation.vector.x, t.translation.vector.y)).collect())
}

fn draw_configurations(
    path: &Path,
    robot: &faultline_kinematics::Robot,
    model: &FreeSwinging,
    out: &PlanarOut,
) -> CliResult<()> {
    let panels = [("worst", &out.worst, &out.worst_per_joint), ("best", &out.best, &out.best_per_joint)];
    let mut drawn = Vec::new();
    for (name, p, per) in panels {
        let before = polyline(robot, &p.q)?;
        let (errors, _) = model.joint_errors(&Frames::at(&robot.chain, &p.q)?)?;
        let mut after = Vec::new();
        for i in 0..3 {
            after.push(polyline(robot, &failed_configuration(&p.q, i, &errors)?)?);
        }
        drawn.push((name, p.cost, per.clone(), before, after));
    }
    let caption = vec![
        format!(
            "Fig. 5 (Sec. V). Three-link planar arm, end point ({}, {}) m, free-swinging failure anticipated in every joint,",
            END_POINT[0], END_POINT[1]
        ),
        format!(
            "f = Σ δ̂_i (φ Euclidean, segments ρ = 1 m⁻¹). Worst f = {:.4} m², best f = {:.4} m², ratio {:.2} (paper: more than 5).",
            out.worst.cost, out.best.cost, out.ratio
        ),
        "Solid: the configuration; dashed: where it settles after joint 1, 2 or 3 swings free (gravity −y).".to_string(),
    ];
    write_svg(path, (1000, 500), &caption, |area| {
        let panes = area.split_evenly((1, 2));
        for (pane, (name, f, per, before, after)) in panes.iter().zip(&drawn) {
            let mut chart = ChartBuilder::on(pane)
                .caption(
                    format!("{name}: f = {f:.4} m²  (δ̂ = {:.3}, {:.3}, {:.3})", per[0], per[1], per[2]),
                    ("sans-serif", 15),
                )
                .margin(10)
                .x_label_area_size(34)
                .y_label_area_size(44)
                .build_cartesian_2d(-1.6..2.4, -3.2..0.8)?;
            chart
                .configure_mesh()
                .x_desc("x (m)")
                .y_desc("y (m)")
                .light_line_style(RGBColor(235, 235, 235))
                .draw()?;
            let colors = [AFTER, RGBColor(150, 60, 170), RGBColor(200, 150, 20)];
            for (i, a) in after.iter().enumerate() {
                chart
                    .draw_series(DashedLineSeries::new(a.clone(), 7, 4, colors[i].stroke_width(2)))?
                    .label(format!("after joint {} fails", i + 1))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], colors[i].stroke_width(2))
                    });
            }
            chart
                .draw_series(LineSeries::new(before.clone(), BEFORE.stroke_width(4)))?
                .label("configuration")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BEFORE.stroke_width(4)));
            chart.draw_series(before.iter().map(|&p| Circle::new(p, 4, BLACK.filled())))?;
            chart.draw_series(std::iter::once(Cross::new(
                (END_POINT[0], END_POINT[1]),
                7,
                GUIDE.stroke_width(2),
            )))?;
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(GUIDE)
                .label_font(("sans-serif", 11))
                .draw()?;
        }
        Ok(())
    })
}

fn draw_curve(path: &Path, curve: &[Vec<(f64, f64, bool)>], out: &PlanarOut) -> CliResult<()> {
    let fmax = curve.iter().flatten().map(|p| p.1).fold(0.0, f64::max) * 1.08;
    let (xlo, xhi) =
        curve.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| (l.min(p.0), h.max(p.0)));
    let pad = 0.05 * (xhi - xlo);
    let caption = vec![
        format!(
            "Fig. 5, right (Sec. V). f = Σ δ̂_i over the whole self-motion loop at ({}, {}) m against q_1; the two elbow branches (sign of sin q_3) in two colours.",
            END_POINT[0], END_POINT[1]
        ),
        format!(
            "Local minima (▼) {}; local maxima (▲) {}. Gradient projection from home: best {:.4}, worst {:.4}.",
            out.local_minima.iter().map(|p| format!("{:.4}", p.cost)).collect::<Vec<_>>().join(", "),
            out.local_maxima.iter().map(|p| format!("{:.4}", p.cost)).collect::<Vec<_>>().join(", "),
            out.gradient_projection.best.cost,
            out.gradient_projection.worst.cost
        ),
    ];
    write_svg(path, (900, 460), &caption, |area| {
        let mut chart = ChartBuilder::on(area)
            .caption("f over the self-motion loop", ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(52)
            .build_cartesian_2d((xlo - pad)..(xhi + pad), 0.0..fmax)?;
        chart.configure_mesh().x_desc("q_1 (rad)").y_desc("f = Σ δ̂_i (m²)").draw()?;
        let mut labelled = [false, false];
        for run in curve {
            let up = run.first().is_some_and(|p| p.2);
            let color = if up { BEFORE } else { AFTER };
            let s =
                chart.draw_series(LineSeries::new(run.iter().map(|p| (p.0, p.1)), color.stroke_width(2)))?;
            if !labelled[up as usize] {
                labelled[up as usize] = true;
                let name = if up { "elbow branch sin q_3 ≥ 0" } else { "elbow branch sin q_3 < 0" };
                s.label(name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
            }
        }
        let mark = |p: &QCost| (wrap(p.q[0]), p.cost);
        chart.draw_series(out.local_minima.iter().map(|p| {
            EmptyElement::at(mark(p)) + Polygon::new(vec![(-6, -5), (6, -5), (0, 6)], BLACK.filled())
        }))?;
        chart
            .draw_series(out.local_maxima.iter().map(|p| TriangleMarker::new(mark(p), 7, BLACK.filled())))?;
        for (name, p) in [("worst", &out.worst), ("best", &out.best)] {
            let (x, y) = mark(p);
            chart.draw_series(std::iter::once(Text::new(
                format!("{name} {:.4}", p.cost),
                (x + 0.06, y + 0.02 * fmax),
                ("sans-serif", 12),
            )))?;
        }
        chart
            .draw_series(std::iter::once(Circle::new(
                (wrap(out.gradient_projection.best.start_q[0]), out.gradient_projection.best.start_cost),
                5,
                GUIDE.filled(),
            )))?
            .label("gradient-projection start (home on the task)")
            .legend(|(x, y)| Circle::new((x + 9, y), 4, GUIDE.filled()));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .background_style(WHITE.mix(0.85))
            .border_style(GUIDE)
            .label_font(("sans-serif", 11))
            .draw()?;
        Ok(())
    })?;
    Ok(())
}

/// Appends Sec. V's table.
pub fn table(s: &mut String, r: &PlanarOut) -> std::fmt::Result {
    writeln!(
        s,
        "Sec. V — planar arm at ({}, {}): f = Σ δ̂_i, free-swinging in every joint, φ Euclidean, segments ρ = 1 m⁻¹",
        r.end_point[0], r.end_point[1]
    )?;
    writeln!(s, "  {:<26} {:>10}  q (rad)", "", "f (m²)")?;
    writeln!(s, "  {:<26} {:>10.5}  {}", "global worst (loop)", r.worst.cost, qrow(&r.worst.q))?;
    writeln!(s, "  {:<26} {:>10.5}  {}", "global best (loop)", r.best.cost, qrow(&r.best.q))?;
    let gp = &r.gradient_projection;
    writeln!(
        s,
        "  {:<26} {:>10.5}  {}",
        "start (home on the task)",
        gp.best.start_cost,
        qrow(&gp.best.start_q)
    )?;
    writeln!(
        s,
        "  {:<26} {:>10.5}  {} ({})",
        "GP worst from start",
        gp.worst.cost,
        qrow(&gp.worst.q),
        gp.worst.stop
    )?;
    writeln!(
        s,
        "  {:<26} {:>10.5}  {} ({})",
        "GP best from start",
        gp.best.cost,
        qrow(&gp.best.q),
        gp.best.stop
    )?;
    for p in &r.local_maxima {
        writeln!(s, "  {:<26} {:>10.5}  {}", "local max", p.cost, qrow(&p.q))?;
    }
    for p in &r.local_minima {
        writeln!(s, "  {:<26} {:>10.5}  {}", "local min", p.cost, qrow(&p.q))?;
    }
    writeln!(s, "  worst/best ratio {:.3} (paper: more than 5)\n", r.ratio)
}
