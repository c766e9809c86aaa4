//! Sec. VI-B: the K-1207i at hand pose (37), a free-swinging failure of joint 1, path
//! length (φ of (2)), every link's solid with ρ = 1 m⁻³, masses and centres of mass of
//! Table III. The paper's CAD solids are not available: the solids are the cylinders of
//! `fixtures/robots/k1207i-solids.toml`. The paper does not say how the arm was mounted;
//! with gravity along −z_0 joint 1 is neutral (δ̂_1 = 0), so the headline mounting is the
//! fixture's wall mount (gravity along −x_0), and every azimuth of gravity about z_0 is
//! reported (only gravity's direction in the x_0-y_0 plane matters for joint 1). Fig. 8.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use faultline_failures::{failed_configuration, FailureModel, FreeSwinging};
use faultline_kinematics::{Chain, Frames};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use faultline_redundancy::{
    find_loops, self_motion_extrema, CostMeasure, ExtremaOptions, FailureCost, GpOptions, LoopSearchOptions,
    SelfMotionLoop, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use plotters::prelude::*;
use serde::Serialize;

use super::calibration::arm;
use super::figure::{draw_scene, shared_cube, write_svg, Look, Scene, View, AFTER, BEFORE, GUIDE};
use super::shared::{fixture, gp_pair, pose37, qrow, GpPair, QCost};
use crate::cli::common::CliResult;

/// The solids, in words (for the JSON and the captions).
pub const SOLIDS: &str = "cylinders sized from Table I (k1207i-solids.toml): odd links the pitch housing of the next joint (radius |a_k|, as long as wide, around z_k), even links the arm tube along z_k over d_(k+1) (radius of the next module), link 7 a 0.04 m flange; rho = 1 m^-3";

/// One mounting tried (extra, not in the paper).
#[derive(Debug, Serialize)]
pub struct MountingOut {
    /// Gravity in the base frame (m/s²).
    pub gravity: [f64; 3],
    /// Azimuth of gravity about z_0, measured from −x_0 (deg); null for gravity along −z_0.
    pub azimuth_deg: Option<f64>,
    /// Global worst δ̂_1 (m²).
    pub worst: f64,
    /// Global best δ̂_1 (m²).
    pub best: f64,
    /// worst / best (null when best is 0 to 1e-12 of worst: joint 1 can be left neutral).
    pub ratio: Option<f64>,
}

/// Sec. VI-B's numbers (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct FreeSwingingOut {
    /// Gravity of the headline mounting, base frame (m/s²).
    pub gravity: [f64; 3],
    /// The link solids, in words.
    pub solids: String,
    /// Global worst δ̂_1 over every loop inside the limits.
    pub worst: QCost,
    /// Global best.
    pub best: QCost,
    /// worst / best.
    pub ratio: f64,
    /// Gradient projection from the pose-(37) configuration.
    pub gradient_projection: GpPair,
    /// Total volume of the solids (m³): δ̂_1 / V is the mean squared path length (m²).
    pub volume: f64,
    /// √(δ̂_1 / V) at the worst and best (m): the paper's "translating a cube by" reading.
    pub equivalent_translation: [f64; 2],
    /// Every mounting tried.
    pub mountings: Vec<MountingOut>,
}

fn cost_for(chain: &Chain, moments: &[Moments], gravity: Vector3<f64>) -> CliResult<FailureCost> {
    let model = FreeSwinging::from_chain(chain, gravity)?.only(0)?;
    Ok(FailureCost::single(Box::new(model), PhiKind::PathLength, moments.to_vec(), CostMeasure::AllLinks, 0)?)
}

fn extremes(
    chain: &Chain,
    loops: &[SelfMotionLoop],
    cost: &FailureCost,
) -> CliResult<(faultline_redundancy::LoopPoint, faultline_redundancy::LoopPoint)> {
    let ex = self_motion_extrema(chain, loops.to_vec(), cost, &ExtremaOptions::default())?;
    match (ex.worst, ex.best) {
        (Some(w), Some(b)) => Ok((w, b)),
        _ => unreachable!("the pose-(37) configuration is inside the limits, so its loop has a feasible arc"),
    }
}

/// Runs Sec. VI-B and writes Fig. 8 (and the mounting sweep) into `dir`.
pub fn run(dir: &Path, figures: &mut Vec<PathBuf>) -> CliResult<FreeSwingingOut> {
    let robot = fixture("k1207i-solids")?;
    let chain = &robot.chain;
    let start = robot.configurations["pose37"].clone();
    let task = Task::new(TaskKind::Pose, pose37());
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let volume: f64 = moments[1..].iter().map(|m| m.m).sum();
    let gravity = robot.gravity;
    let cost = cost_for(chain, &moments, gravity)?;
    let trace = TraceOptions::default();
    let loops = find_loops(chain, &task, Some(&start), &trace, &LoopSearchOptions::default())?;
    let (w, b) = extremes(chain, &loops, &cost)?;
    let (gw, gb) = gp_pair(chain, &task, &cost, &start, &GpOptions::default())?;
    let g = 9.81;
    let mut mountings = Vec::new();
    for k in 0..=36 {
        let a = (10.0 * k as f64).to_radians();
        let gv = Vector3::new(-g * a.cos(), -g * a.sin(), 0.0);
        let (mw, mb) = extremes(chain, &loops, &cost_for(chain, &moments, gv)?)?;
        mountings.push(MountingOut {
            gravity: [gv.x, gv.y, gv.z],
            azimuth_deg: Some(10.0 * k as f64),
            worst: mw.value,
            best: mb.value,
            ratio: (mb.value > 1e-12 * mw.value).then(|| mw.value / mb.value),
        });
    }
    let down = Vector3::new(0.0, 0.0, -g);
    let (mw, mb) = extremes(chain, &loops, &cost_for(chain, &moments, down)?)?;
    mountings.push(MountingOut {
        gravity: [0.0, 0.0, -g],
        azimuth_deg: None,
        worst: mw.value,
        best: mb.value,
        ratio: (mb.value > 1e-12 * mw.value).then(|| mw.value / mb.value),
    });
    let out = FreeSwingingOut {
        gravity: [gravity.x, gravity.y, gravity.z],
        solids: SOLIDS.to_string(),
        ratio: w.value / b.value,
        equivalent_translation: [(w.value / volume).sqrt(), (b.value / volume).sqrt()],
        worst: QCost::from(&w),
        best: QCost::from(&b),
        gradient_projection: GpPair { worst: (&gw).into(), best: (&gb).into() },
        volume,
        mountings,
    };
    let model = FreeSwinging::from_chain(chain, gravity)?.only(0)?;
    let path = dir.join("fig8-k1207i-free-swinging.svg");
    draw_fig8(&path, chain, &model, &out)?;
    figures.push(path);
    let path = dir.join("fig8-k1207i-mountings.svg");
    draw_mountings(&path, &out)?;
    figures.push(path);
    Ok(out)
}

/// A world frame with z along −g, for drawing: base x_0 ↦ up when g is along −x_0.
fn world(g: &Vector3<f64>) -> Isometry3<f64> {
    let up = -g;
    let rotation =
        UnitQuaternion::rotation_between(&up, &Vector3::z()).unwrap_or_else(UnitQuaternion::identity);
    Isometry3::from_parts(Default::default(), rotation)
}

fn draw_fig8(path: &Path, chain: &Chain, model: &FreeSwinging, out: &FreeSwingingOut) -> CliResult<()> {
    let mut scenes = Vec::new();
    for (name, p) in [("worst", &out.worst), ("best", &out.best)] {
        let (errors, _) = model.joint_errors(&Frames::at(chain, &p.q)?)?;
        let after = failed_configuration(&p.q, 0, &errors)?;
        let mut scene = Scene::new();
        arm(chain, &after, &mut scene, Look::ghost(AFTER))?;
        arm(chain, &p.q, &mut scene, Look::solid(RGBColor(150, 175, 215)))?;
        // The base on its wall: a pedestal along z_0 and the wall plate under it.
        scene.pedestal(0.1016, 0.3);
        scene.cuboid(
            &Isometry3::translation(0.0, 0.0, -0.31),
            &Vector3::new(0.7, 0.7, 0.02),
            Look { alpha: 0.35, ..Look::solid(RGBColor(205, 200, 190)) },
        );
        // Gravity, drawn beside the arm.
        let g = Vector3::from(out.gravity).normalize();
        let o = Point3::new(0.3, 0.3, 0.0);
        scene.line(o, o + g * 0.25, GUIDE, 3, false);
        scene.label(o + g * 0.28, "g", GUIDE);
        // Shown in a world frame whose z is up (−g): the wall is vertical.
        let scene = scene.transformed(&world(&g));
        scenes.push((
            format!("{name}: δ̂_1 = {:.4} m², joint 1 swings {:.2} rad", p.cost, errors.value[0]),
            scene,
        ));
    }
    let bounds = shared_cube(scenes.iter().map(|(_, s)| s), 0.02);
    let caption = vec![
        "Fig. 8 (Sec. VI-B). K-1207i at hand pose (37), worst and best configurations for a free-swinging failure of joint 1 (global, every self-motion loop).".to_string(),
        format!(
            "Blue: before; orange: after joint 1 settles. Drawn in a world frame with z up (the base's x_0 turned up: the base hangs on a wall). Gravity in the base frame ({:.2}, {:.2}, {:.2}) m/s² (base on a wall). δ̂_1 worst {:.4}, best {:.4} m², ratio {:.1} (paper: 0.384, 0.038).",
            out.gravity[0], out.gravity[1], out.gravity[2], out.worst.cost, out.best.cost, out.ratio
        ),
        format!(
            "Solids: cylinders sized from Table I, volume {:.4} m³; equivalent to translating them by {:.0} cm (worst) and {:.0} cm (best).",
            out.volume,
            100.0 * out.equivalent_translation[0],
            100.0 * out.equivalent_translation[1]
        ),
    ];
    write_svg(path, (1100, 560), &caption, |area| {
        let panes = area.split_evenly((1, 2));
        for (pane, (title, scene)) in panes.iter().zip(&scenes) {
            draw_scene(pane, title, scene, View { yaw: 0.9, pitch: 0.3 }, bounds)?;
        }
        Ok(())
    })
}

fn draw_mountings(path: &Path, out: &FreeSwingingOut) -> CliResult<()> {
    let pts: Vec<&MountingOut> = out.mountings.iter().filter(|m| m.azimuth_deg.is_some()).collect();
    let top = pts.iter().map(|m| m.worst).fold(0.0, f64::max) * 1.1;
    let down = out.mountings.iter().find(|m| m.azimuth_deg.is_none());
    let caption = vec![
        "Sec. VI-B, mounting. Global worst and best δ̂_1 over the self-motion at pose (37) against the azimuth of gravity about z_0 (0° = along −x_0, the headline).".to_string(),
        format!(
            "Only gravity's direction in the x_0-y_0 plane matters for joint 1; gravity along −z_0 gives δ̂_1 = {} (joint 1 is neutral).",
            down.map(|m| format!("{:.1e}", m.worst)).unwrap_or_default()
        ),
        "Where the self-motion carries joint 1's outboard centre of mass straight over its axis, δ̂_1 jumps along the loop (a fall of nearly π one way, cut short by the stop at 3.141 rad the other): the worst is the high side's limit there, and it can jump with the mounting too (0.0570 at 219.8°, 0.0726 at 220°).".to_string(),
    ];
    write_svg(path, (800, 420), &caption, |area| {
        let mut chart = ChartBuilder::on(area)
            .caption("δ̂_1 against the mounting", ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..360.0, 0.0..top)?;
        chart.configure_mesh().x_desc("azimuth of gravity about z_0 (deg)").y_desc("δ̂_1 (m²)").draw()?;
        for (name, color, f) in [("worst", AFTER, 0), ("best", BEFORE, 1)] {
            let series: Vec<(f64, f64)> = pts
                .iter()
                .map(|m| (m.azimuth_deg.unwrap_or_default(), if f == 0 { m.worst } else { m.best }))
                .collect();
            chart
                .draw_series(LineSeries::new(series.clone(), color.stroke_width(2)))?
                .label(format!("global {name}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
            chart.draw_series(series.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(GUIDE)
            .label_font(("sans-serif", 11))
            .draw()?;
        Ok(())
    })
}

/// Appends Sec. VI-B's table.
pub fn table(s: &mut String, r: &FreeSwingingOut) -> std::fmt::Result {
    writeln!(
        s,
        "Sec. VI-B — K-1207i at pose (37): δ̂_1 for a free-swinging joint 1, φ path length, link solids ρ = 1 m⁻³"
    )?;
    writeln!(
        s,
        "  gravity ({}, {}, {}) m/s²; solids: {}",
        r.gravity[0], r.gravity[1], r.gravity[2], r.solids
    )?;
    writeln!(s, "  {:<22} {:>10}  q (rad)", "", "δ̂_1 (m²)")?;
    writeln!(s, "  {:<22} {:>10.5}  {}   (paper 0.384)", "global worst", r.worst.cost, qrow(&r.worst.q))?;
    writeln!(s, "  {:<22} {:>10.5}  {}   (paper 0.038)", "global best", r.best.cost, qrow(&r.best.q))?;
    let gp = &r.gradient_projection;
    writeln!(
        s,
        "  {:<22} {:>10.5}  {} ({})",
        "GP worst from (37)",
        gp.worst.cost,
        qrow(&gp.worst.q),
        gp.worst.stop
    )?;
    writeln!(
        s,
        "  {:<22} {:>10.5}  {} ({})",
        "GP best from (37)",
        gp.best.cost,
        qrow(&gp.best.q),
        gp.best.stop
    )?;
    writeln!(
        s,
        "  ratio {:.2} (paper 10.1); solids volume {:.4} m³, equivalent translation {:.3} m / {:.3} m (paper 0.62 / 0.19 for a 1 m cube)",
        r.ratio, r.volume, r.equivalent_translation[0], r.equivalent_translation[1]
    )?;
    write!(s, "  mountings, every 30° (azimuth of g about z_0 from −x_0: worst/best; every 10° in --json):")?;
    for m in r.mountings.iter().filter(|m| m.azimuth_deg.is_none_or(|a| a % 30.0 == 0.0 && a < 360.0)) {
        match m.azimuth_deg {
            Some(a) => write!(s, " {a:.0}° {:.4}/{:.4};", m.worst, m.best)?,
            None => write!(s, " −z_0 {:.1e}/{:.1e}", m.worst, m.best)?,
        }
    }
    writeln!(s, "\n")
}
