//! Sec. VI-A: the K-1207i at hand pose (37), a 0.1 rad calibration error, the L of four
//! 0.06 m cubes on the hand (ρ = 1 m⁻³), φ of (3). For joints 2–5: the worst and best o_i
//! by gradient projection from the fixture's pose-(37) configuration and globally over
//! every self-motion loop inside the limits; o_1 and o_7 constant. The L's layout is not
//! fully fixed by the text: the fixture's layout is the headline, and every other layout
//! consistent with the text is run too and reported. Figs. 6 and 7.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use faultline_failures::Calibration;
use faultline_kinematics::{Chain, Frames, Geometry, Shape};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    find_loops, self_motion_extrema, CostMeasure, ExtremaOptions, FailureCost, GpOptions, LoopSearchOptions,
    SelfMotionLoop, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Translation3, Vector3};
use plotters::prelude::*;
use serde::Serialize;

use super::figure::{draw_scene, shared_cube, write_svg, Look, Scene, View, AFTER, GUIDE, OBJECT};
use super::shared::{fixture, gp_pair, pose37, qrow, QCost};
use crate::cli::common::CliResult;

/// The calibration error bound of Sec. VI-A (rad).
pub const JOINT_ERROR: f64 = 0.1;

/// One joint's worst and best o_i (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct JointOut {
    /// The joint (1..7).
    pub joint: usize,
    /// The global worst over every loop inside the limits.
    pub worst: QCost,
    /// The global best.
    pub best: QCost,
    /// worst / best (global).
    pub ratio: f64,
    /// Gradient projection from the pose-(37) configuration.
    pub gradient_projection: GpRatio,
    /// Whether the global worst (best) lies at a joint limit rather than at an interior extremum.
    pub worst_at_limit: bool,
    /// See `worst_at_limit`.
    pub best_at_limit: bool,
}

/// Gradient projection's worst, best and their ratio (a contract).
#[derive(Debug, Serialize)]
pub struct GpRatio {
    /// Ascent from the start.
    pub worst: super::shared::GpOut,
    /// Descent from the start.
    pub best: super::shared::GpOut,
    /// worst / best.
    pub ratio: f64,
}

/// o_1 and o_7's relative variation over every loop (a contract).
#[derive(Debug, Serialize)]
pub struct Constant {
    /// (max − min) / max of o_1 over every traced loop point.
    pub o1_relative_variation: f64,
    /// The same for o_7.
    pub o7_relative_variation: f64,
    /// o_1 (m²).
    pub o1: f64,
    /// o_7 (m²).
    pub o7: f64,
}

/// An L layout tried and its global ratios (extra, not in the paper).
#[derive(Debug, Serialize)]
pub struct LayoutOut {
    /// Short name.
    pub name: &'static str,
    /// In words.
    pub description: &'static str,
    /// The four cube centres in the end frame (m).
    pub cubes: Vec<[f64; 3]>,
    /// Global worst/best ratios of o_2 … o_5.
    pub ratios: Vec<f64>,
    /// Gradient-projection worst/best ratios of o_2 … o_5 from the pose-(37) configuration.
    pub gradient_projection_ratios: Vec<f64>,
}

/// Sec. VI-A's numbers (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct CalibrationOut {
    /// The calibration error (rad).
    pub joint_error: f64,
    /// The L's layout used for the headline numbers.
    pub layout: String,
    /// Joints 2–5.
    pub joints: Vec<JointOut>,
    /// o_1 and o_7 along the loops.
    pub constant: Constant,
    /// The self-motion loops: length (rad) and fraction inside the limits.
    pub loops: Vec<[f64; 2]>,
    /// Every layout tried (the first is the headline one).
    pub layouts: Vec<LayoutOut>,
    /// The start of gradient projection: the fixture's pose-(37) configuration (rad).
    pub start_q: Vec<f64>,
}

struct Layout {
    name: &'static str,
    description: &'static str,
    cubes: [[f64; 3]; 4],
}

/// The layouts consistent with "four cubes of edge 0.06 m, L-shaped, the top 0.10 m from
/// the end frame along z" (the face nearest the end frame at z = 0.10 m).
const LAYOUTS: [Layout; 5] = [
    Layout {
        name: "column-foot-far-x",
        description: "a column of three cubes on the end frame's z axis from z = 0.10 m to 0.28 m, the fourth beside the far one along +x (the fixture's)",
        cubes: [[0.0, 0.0, 0.13], [0.0, 0.0, 0.19], [0.0, 0.0, 0.25], [0.06, 0.0, 0.25]],
    },
    Layout {
        name: "column-foot-near-x",
        description: "the same column, the fourth cube beside the near one (at the top) along +x",
        cubes: [[0.0, 0.0, 0.13], [0.0, 0.0, 0.19], [0.0, 0.0, 0.25], [0.06, 0.0, 0.13]],
    },
    Layout {
        name: "column-foot-far-y",
        description: "the same column, the fourth cube beside the far one along +y",
        cubes: [[0.0, 0.0, 0.13], [0.0, 0.0, 0.19], [0.0, 0.0, 0.25], [0.0, 0.06, 0.25]],
    },
    Layout {
        name: "bar-across-x",
        description: "three cubes in a bar along +x at the top (z = 0.10 m to 0.16 m) and the fourth below the first",
        cubes: [[0.0, 0.0, 0.13], [0.06, 0.0, 0.13], [0.12, 0.0, 0.13], [0.0, 0.0, 0.19]],
    },
    Layout {
        name: "column-centred",
        description: "column and foot as the fixture's, shifted by −0.03 m along x so the L straddles the z axis",
        cubes: [[-0.03, 0.0, 0.13], [-0.03, 0.0, 0.19], [-0.03, 0.0, 0.25], [0.03, 0.0, 0.25]],
    },
];

fn with_layout(chain: &Chain, layout: &Layout) -> Chain {
    let mut c = chain.clone();
    c.bodies[7].objects = layout
        .cubes
        .iter()
        .map(|p| Shape {
            pose: Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), Default::default()),
            geometry: Geometry::Box { size: Vector3::repeat(0.06) },
            density: Some(1.0),
        })
        .collect();
    c
}

/// o_j(Ω_7) under a 0.1 rad calibration error, for `chain`'s objects.
fn object_cost(chain: &Chain, joint: usize) -> CliResult<FailureCost> {
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let model = Calibration::uniform(chain.dof(), JOINT_ERROR)?;
    Ok(FailureCost::single(
        Box::new(model),
        PhiKind::Euclidean,
        moments,
        CostMeasure::Object { link: 7 },
        joint - 1,
    )?)
}

fn joint_result(
    chain: &Chain,
    loops: &[SelfMotionLoop],
    task: &Task,
    start: &[f64],
    joint: usize,
) -> CliResult<(JointOut, Vec<[f64; 2]>)> {
    let cost = object_cost(chain, joint)?;
    let ex = self_motion_extrema(chain, loops.to_vec(), &cost, &ExtremaOptions::default())?;
    let (Some(w), Some(b)) = (ex.worst, ex.best) else {
        unreachable!("the pose-(37) configuration is inside the limits, so its loop has a feasible arc")
    };
    let (gw, gb) = gp_pair(chain, task, &cost, start, &GpOptions::default())?;
    // Each loop's length and the fraction of it inside the limits (the same for every joint).
    let loops_out = ex.loops.iter().map(|l| [l.trace.length, l.feasible_fraction]).collect();
    let out = JointOut {
        joint,
        ratio: w.value / b.value,
        worst_at_limit: w.at_limit,
        best_at_limit: b.at_limit,
        worst: QCost::from(&w),
        best: QCost::from(&b),
        gradient_projection: GpRatio { ratio: gw.value / gb.value, worst: (&gw).into(), best: (&gb).into() },
    };
    Ok((out, loops_out))
}

/// Runs Sec. VI-A and writes Figs. 6 and 7 into `dir`.
pub fn run(dir: &Path, figures: &mut Vec<PathBuf>) -> CliResult<CalibrationOut> {
    let robot = fixture("k1207i")?;
    let chain = &robot.chain;
    let start = robot.configurations["pose37"].clone();
    let task = Task::new(TaskKind::Pose, pose37());
    let trace = TraceOptions::default();
    let loops = find_loops(chain, &task, Some(&start), &trace, &LoopSearchOptions::default())?;
    let mut layouts = Vec::new();
    let mut headline = Vec::new();
    let mut feasible: Vec<[f64; 2]> = Vec::new();
    for (k, layout) in LAYOUTS.iter().enumerate() {
        let c = with_layout(chain, layout);
        let mut ratios = Vec::new();
        let mut gp_ratios = Vec::new();
        for joint in 2..=5 {
            let (r, loop_stats) = joint_result(&c, &loops, &task, &start, joint)?;
            if feasible.is_empty() {
                feasible = loop_stats;
            }
            ratios.push(r.ratio);
            gp_ratios.push(r.gradient_projection.ratio);
            if k == 0 {
                headline.push(r);
            }
        }
        layouts.push(LayoutOut {
            name: layout.name,
            description: layout.description,
            cubes: layout.cubes.to_vec(),
            ratios,
            gradient_projection_ratios: gp_ratios,
        });
    }
    // o_1 and o_7 over every traced point of every loop.
    let mut variation = [0.0; 2];
    let mut values = [0.0; 2];
    for (slot, joint) in [(0, 1), (1, 7)] {
        let cost = object_cost(chain, joint)?;
        let vals: Vec<f64> = loops
            .iter()
            .flat_map(|l| l.points.iter())
            .map(|q| Ok(cost.checked_value(&Frames::at(chain, q)?)?))
            .collect::<CliResult<_>>()?;
        let (lo, hi) =
            vals.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
        variation[slot] = (hi - lo) / hi;
        values[slot] = hi;
    }
    let out = CalibrationOut {
        joint_error: JOINT_ERROR,
        layout: LAYOUTS[0].description.to_string(),
        joints: headline,
        constant: Constant {
            o1_relative_variation: variation[0],
            o7_relative_variation: variation[1],
            o1: values[0],
            o7: values[1],
        },
        loops: feasible,
        layouts,
        start_q: start,
    };
    let solids = fixture("k1207i-solids")?;
    let path = dir.join("fig6-k1207i-joint5.svg");
    draw_fig6(&path, chain, &solids.chain, &out)?;
    figures.push(path);
    let path = dir.join("fig7-k1207i-joints2-5.svg");
    draw_fig7(&path, chain, &out)?;
    figures.push(path);
    Ok(out)
}

/// The L before (solid green, black edges) and after the error on `joint` (orange ghost).
fn l_before_after(chain: &Chain, q: &[f64], joint: usize, scene: &mut Scene) -> CliResult<()> {
    let f = Frames::at(chain, q)?;
    let mut failed = q.to_vec();
    failed[joint - 1] += JOINT_ERROR;
    let g = Frames::at(chain, &failed)?;
    scene.objects(chain, &g, [7], Look::ghost(AFTER));
    scene.objects(chain, &f, [7], Look::solid(OBJECT));
    Ok(())
}

/// The arm: every link's solid (from the solids fixture, same kinematics) at q.
pub fn arm(solids: &Chain, q: &[f64], scene: &mut Scene, look: Look) -> CliResult<Frames> {
    let f = Frames::at(solids, q)?;
    scene.objects(solids, &f, 1..=solids.dof(), look);
    scene.skeleton(&f, RGBColor(20, 20, 20), 1, false);
    Ok(f)
}

fn draw_fig6(path: &Path, chain: &Chain, solids: &Chain, out: &CalibrationOut) -> CliResult<()> {
    let j5 = &out.joints[3];
    let mut scenes = Vec::new();
    for (name, p) in [("worst", &j5.worst), ("best", &j5.best)] {
        let mut scene = Scene::new();
        let f = arm(solids, &p.q, &mut scene, Look { alpha: 0.55, ..Look::solid(RGBColor(170, 180, 200)) })?;
        l_before_after(chain, &p.q, 5, &mut scene)?;
        // Joint 5 turns about z_4 through o_4: its axis line, long enough to pass the L.
        let ax = &f.axes()[4];
        let d = ax.direction.into_inner();
        // From o_4 to beyond the point of the axis nearest the L's centroid.
        let centroid = chain.bodies[7]
            .objects
            .iter()
            .fold(nalgebra::Vector3::zeros(), |a, s| a + s.pose.translation.vector)
            / chain.bodies[7].objects.len().max(1) as f64;
        let t = (f.link_poses()[7] * nalgebra::Point3::from(centroid) - ax.point).dot(&d);
        let (t0, t1) = (t.min(0.0) - 0.15, t.max(0.0) + 0.15);
        scene.line(ax.point + d * t0, ax.point + d * t1, GUIDE, 2, true);
        scene.label(ax.point + d * (t1 + 0.02), "joint-5 axis", GUIDE);
        scene.pedestal(0.1016, 0.3);
        scenes.push((format!("{name}: o_5 = {:.3e} m²", p.cost), scene));
    }
    let bounds = shared_cube(scenes.iter().map(|(_, s)| s), 0.02);
    let caption = vec![
        "Fig. 6 (Sec. VI-A). K-1207i at hand pose (37), worst and best configurations for a 0.1 rad error in joint 5 (global, over every self-motion loop).".to_string(),
        format!(
            "Green: the L (four 0.06 m cubes, ρ = 1 m⁻³) as commanded; orange: after the error. o_5 worst {:.4e}, best {:.4e} m², ratio {:.0} (paper: 159).",
            j5.worst.cost, j5.best.cost, j5.ratio
        ),
        "Grey dashed: joint 5's axis, far from the L in the worst case and through it in the best. Links drawn as the cylinders of k1207i-solids.toml.".to_string(),
    ];
    write_svg(path, (1100, 560), &caption, |area| {
        let panes = area.split_evenly((1, 2));
        for (pane, (title, scene)) in panes.iter().zip(&scenes) {
            draw_scene(pane, title, scene, View { yaw: 0.9, pitch: 0.3 }, bounds)?;
        }
        Ok(())
    })
}

fn draw_fig7(path: &Path, chain: &Chain, out: &CalibrationOut) -> CliResult<()> {
    let mut rows = Vec::new();
    for j in &out.joints {
        let mut pair = Vec::new();
        for (name, p) in [("worst", &j.worst), ("best", &j.best)] {
            let mut scene = Scene::new();
            l_before_after(chain, &p.q, j.joint, &mut scene)?;
            pair.push((format!("joint {} {name}: o_{} = {:.3e} m²", j.joint, j.joint, p.cost), scene));
        }
        let b = shared_cube(pair.iter().map(|(_, s)| s), 0.01);
        rows.push((j.ratio, pair, b));
    }
    let ratios: Vec<String> = out.joints.iter().map(|j| format!("{:.0}", j.ratio)).collect();
    let caption = vec![
        "Fig. 7 (Sec. VI-A). The L before (green) and after (orange) a 0.1 rad error in joints 2–5, each at its own worst (left) and best (right) configuration.".to_string(),
        format!(
            "Worst/best ratio of o_i for joints 2, 3, 4, 5: {} (paper: 326, 4, 14, 159). Each row shares one scale; o_1 and o_7 are constant (variation {:.1e}, {:.1e}).",
            ratios.join(", "),
            out.constant.o1_relative_variation,
            out.constant.o7_relative_variation
        ),
    ];
    write_svg(path, (820, 1440), &caption, |area| {
        let bands = area.split_evenly((rows.len(), 1));
        for (band, (ratio, pair, bounds)) in bands.iter().zip(&rows) {
            let (label, rest) = band.split_horizontally(70);
            label.draw(&Text::new(format!("ratio {ratio:.0}"), (4, 170), ("sans-serif", 15).into_font()))?;
            let panes = rest.split_evenly((1, 2));
            for (pane, (title, scene)) in panes.iter().zip(pair) {
                draw_scene(pane, title, scene, View { yaw: 0.9, pitch: 0.3 }, *bounds)?;
            }
        }
        Ok(())
    })?;
    Ok(())
}

/// Appends Sec. VI-A's table.
pub fn table(s: &mut String, r: &CalibrationOut) -> std::fmt::Result {
    writeln!(
        s,
        "Sec. VI-A — K-1207i at pose (37): o_i(L) for a {} rad calibration error, φ Euclidean, ρ = 1 m⁻³",
        r.joint_error
    )?;
    let loops: Vec<String> =
        r.loops.iter().map(|l| format!("{:.2} rad ({:.1}% inside the limits)", l[0], 100.0 * l[1])).collect();
    writeln!(s, "  self-motion loops: {}", loops.join(", "))?;
    writeln!(
        s,
        "  {:>5} {:>12} {:>12} {:>8} {:>12} {:>12} {:>8}  paper",
        "joint", "worst", "best", "ratio", "GP worst", "GP best", "GP ratio"
    )?;
    let paper = [326, 4, 14, 159];
    for (j, p) in r.joints.iter().zip(paper) {
        let g = &j.gradient_projection;
        writeln!(
            s,
            "  {:>5} {:>12.4e} {:>12.4e} {:>8.1} {:>12.4e} {:>12.4e} {:>8.1}  {p}",
            j.joint, j.worst.cost, j.best.cost, j.ratio, g.worst.cost, g.best.cost, g.ratio
        )?;
    }
    writeln!(
        s,
        "  o_1 = {:.6e}, o_7 = {:.6e} m²: relative variation over the loops {:.1e}, {:.1e}",
        r.constant.o1, r.constant.o7, r.constant.o1_relative_variation, r.constant.o7_relative_variation
    )?;
    writeln!(s, "  other L layouts (global ratios of o_2..o_5; GP ratios):")?;
    for l in &r.layouts {
        let f = |v: &[f64]| v.iter().map(|x| format!("{x:.1}")).collect::<Vec<_>>().join(", ");
        writeln!(s, "    {:<20} {}; GP {}", l.name, f(&l.ratios), f(&l.gradient_projection_ratios))?;
    }
    writeln!(s, "  start (pose-37 configuration) {}\n", qrow(&r.start_q))
}
