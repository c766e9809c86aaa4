//! Sec. VII: the 12-link arm of Table IV at hand pose (39), a 0.1 rad calibration error on
//! joint 6, the L on link 12, φ of (3). Minimise o_6 (gradient projection with the
//! reduced-Newton polish), compare with the closed form φ·λ_min(I − (1/m)HᵀH) of (38),
//! find the null space of [J; H_6] (algorithmic redundancy: dimension 2), and slide joint
//! 6's origin along the predicted line through that null space to give three globally
//! minimising configurations. Fig. 9.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use faultline_failures::Calibration;
use faultline_kinematics::{solve_ik_restarts, Chain, Frames, IkOptions};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    algorithmic_null_space, optimize, project_onto_task, CostMeasure, FailureCost, GpOptions, Optimum,
    ProjectionOptions, ProjectionScratch, Task, TaskKind,
};
use nalgebra::{Matrix3, Point3, Vector3};
use plotters::prelude::*;
use serde::Serialize;

use super::figure::{draw_scene, shared_cube, write_svg, Look, Scene, View, AFTER, BEFORE, GUIDE, OBJECT};
use super::shared::{fixture, pose, qrow};
use crate::cli::common::CliResult;

/// The calibration error on joint 6 (rad).
pub const JOINT_ERROR: f64 = 0.1;
/// How far joint 6's origin slides along the line each way for the outer configurations (m).
pub const SLIDE: f64 = 0.3;

/// The line of global minima (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct LineOut {
    /// The L's centroid (1/m)h in the base frame (m).
    pub point: [f64; 3],
    /// The least-inertia direction v_3 of the L in the base frame (unit).
    pub direction: [f64; 3],
}

/// Sec. VII's numbers (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct Link12Out {
    /// The calibration error (rad).
    pub joint_error: f64,
    /// The smallest o_6 found (m²).
    pub o6_min: f64,
    /// φ·λ_min of (38) (m²).
    pub closed_form: f64,
    /// (o6_min − closed_form) / closed_form.
    pub relative_gap: f64,
    /// Dimension of the null space of [J; H_6] at the minimum.
    pub nullity: usize,
    /// Singular values of [J; c·H_6] there (descending).
    pub singular_values: Vec<f64>,
    /// The line the joint-6 axis lies on at every global minimum.
    pub line: LineOut,
    /// Three globally minimising configurations along the line (rad): slid by −SLIDE, 0, +SLIDE.
    pub configurations: Vec<Vec<f64>>,
    /// o_6 at each of the three (m²).
    pub configuration_o6: Vec<f64>,
    /// Where joint 6's origin lies along the line at each, from the L's centroid (m).
    pub positions_along_line: Vec<f64>,
    /// Distance of the joint-6 axis from the L's centroid at each (m) and 1 − |cos| of its angle to v_3.
    pub axis_errors: Vec<[f64; 2]>,
    /// Gradient-projection iterations and stop reason of the best minimisation.
    pub iterations: usize,
    /// Reduced-Newton polish steps after the first-order iterations.
    pub polish_steps: usize,
    /// See `iterations`.
    pub stop: &'static str,
    /// The IK start it came from (rad).
    pub start_q: Vec<f64>,
}

/// The paper's hand pose (39).
pub fn pose39() -> nalgebra::Isometry3<f64> {
    pose([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]], [-1.10, -0.60, 0.40])
}

/// The L's centroid and least-inertia direction in link frame 12, and λ_min (m², ρ-units).
fn principal(chain: &Chain) -> CliResult<(Vector3<f64>, Vector3<f64>, f64)> {
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let m = &moments[12];
    let c = m.h / m.m;
    // I − (1/m)HᵀH, H the cross-product matrix of h: the inertia about the centroid.
    let central = m.inertia - (Matrix3::identity() * m.h.norm_squared() - m.h * m.h.transpose()) / m.m;
    let eig = central.symmetric_eigen();
    let k = (0..3).min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b])).unwrap_or(0);
    Ok((c, eig.eigenvectors.column(k).into_owned(), eig.eigenvalues[k]))
}

/// The distance from the centroid to the joint-6 axis, 1 − |cos| to v_3, and joint 6's
/// origin's position along the line, at `frames`.
fn axis_errors(
    frames: &Frames,
    c: &Vector3<f64>,
    v3: &Vector3<f64>,
) -> ([f64; 2], f64, Point3<f64>, Vector3<f64>) {
    let t = frames.link_poses()[12];
    let centroid = t * Point3::from(*c);
    let v = t.rotation * v3;
    let ax = &frames.axes()[5];
    let z = ax.direction.into_inner();
    let d = (centroid - ax.point).cross(&z).norm();
    ([d, 1.0 - z.dot(&v).abs()], (ax.point - centroid).dot(&v), centroid, v)
}

fn minimise(
    chain: &Chain,
    task: &Task,
    cost: &FailureCost,
    q: &[f64],
    iterations: usize,
) -> CliResult<Optimum> {
    let opts = GpOptions { max_iterations: iterations, newton_polish: 50, ..GpOptions::default() };
    Ok(optimize(chain, task, cost, q, &opts)?)
}

/// Slides joint 6's origin by `distance` along the line through the null space of [J; H_6],
/// re-projecting onto the task and re-minimising after every step.
fn slide(
    chain: &Chain,
    task: &Task,
    cost: &FailureCost,
    q0: &[f64],
    c: &Vector3<f64>,
    v3: &Vector3<f64>,
    distance: f64,
) -> CliResult<Vec<f64>> {
    let steps = 15;
    let mut q = q0.to_vec();
    let f0 = Frames::at(chain, q0)?;
    let (_, s0, _, dir0) = axis_errors(&f0, c, v3);
    let mut frames = Frames::new(chain);
    let mut scratch = ProjectionScratch::new(chain.dof());
    for step in 1..=steps {
        let f = Frames::at(chain, &q)?;
        let (_, s, _, dir) = axis_errors(&f, c, v3);
        let dir = if dir.dot(&dir0) < 0.0 { -dir } else { dir };
        let want = s0 * dir.dot(&dir0).signum() + distance * step as f64 / steps as f64 - s;
        let alg = algorithmic_null_space(chain, task, cost, &q, 1e4)?;
        // How joint 6's origin moves along the line per unit of each null-space column.
        let eps = 1e-6;
        let mut a = Vec::with_capacity(alg.dimension);
        for col in 0..alg.dimension {
            let shifted = |sign: f64| -> CliResult<Point3<f64>> {
                let qs: Vec<f64> =
                    q.iter().enumerate().map(|(i, v)| v + sign * eps * alg.basis[(i, col)]).collect();
                Ok(Frames::at(chain, &qs)?.axes()[5].point)
            };
            a.push((shifted(1.0)? - shifted(-1.0)?).dot(&dir) / (2.0 * eps));
        }
        let norm2: f64 = a.iter().map(|x| x * x).sum();
        if norm2 < 1e-12 {
            break;
        }
        for (col, ac) in a.iter().enumerate() {
            for i in 0..q.len() {
                q[i] += want * ac / norm2 * alg.basis[(i, col)];
            }
        }
        project_onto_task(chain, task, &mut q, &mut frames, &mut scratch, &ProjectionOptions::default())?;
        q = minimise(chain, task, cost, &q, 200)?.q;
    }
    Ok(q)
}

/// Runs Sec. VII and writes Fig. 9 into `dir`.
pub fn run(dir: &Path, figures: &mut Vec<PathBuf>) -> CliResult<Link12Out> {
    let robot = fixture("link12")?;
    let chain = &robot.chain;
    let target = pose39();
    let task = Task::new(TaskKind::Pose, target);
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let model = Calibration::uniform(chain.dof(), JOINT_ERROR)?;
    let cost = FailureCost::single(
        Box::new(model),
        PhiKind::Euclidean,
        moments,
        CostMeasure::Object { link: 12 },
        5,
    )?;
    let (c, v3, lambda) = principal(chain)?;
    let closed_form = 2.0 * (1.0 - JOINT_ERROR.cos()) * lambda;
    // Gradient projection from a few IK solutions of (39); the smallest o_6 is kept.
    let home = &robot.configurations["home"];
    let mut best: Option<Optimum> = None;
    let mut ik_error = None;
    for seed in 0..4u64 {
        let sol = match solve_ik_restarts(chain, &target, home, &IkOptions::default(), 20, seed) {
            Ok(sol) => sol,
            Err(e) => {
                ik_error = Some(e);
                continue;
            }
        };
        let opt = minimise(chain, &task, &cost, &sol.q, 2000)?;
        if best.as_ref().is_none_or(|b| opt.value < b.value) {
            best = Some(opt);
        }
    }
    let best = match (best, ik_error) {
        (Some(b), _) => b,
        (None, Some(e)) => return Err(e.into()),
        (None, None) => unreachable!("four seeds were tried"),
    };
    let alg = algorithmic_null_space(chain, &task, &cost, &best.q, 1e4)?;
    let f = Frames::at(chain, &best.q)?;
    let (_, _, centroid, line_dir) = axis_errors(&f, &c, &v3);
    let configurations = vec![
        slide(chain, &task, &cost, &best.q, &c, &v3, -SLIDE)?,
        best.q.clone(),
        slide(chain, &task, &cost, &best.q, &c, &v3, SLIDE)?,
    ];
    let mut configuration_o6 = Vec::new();
    let mut positions = Vec::new();
    let mut errors = Vec::new();
    for q in &configurations {
        let f = Frames::at(chain, q)?;
        configuration_o6.push(cost.checked_value(&f)?);
        let (e, s, _, _) = axis_errors(&f, &c, &v3);
        positions.push(s);
        errors.push(e);
    }
    let out = Link12Out {
        joint_error: JOINT_ERROR,
        o6_min: best.value,
        closed_form,
        relative_gap: (best.value - closed_form) / closed_form,
        nullity: alg.dimension,
        singular_values: alg.singular_values.iter().copied().collect(),
        line: LineOut {
            point: [centroid.x, centroid.y, centroid.z],
            direction: [line_dir.x, line_dir.y, line_dir.z],
        },
        configurations,
        configuration_o6,
        positions_along_line: positions,
        axis_errors: errors,
        iterations: best.iterations,
        polish_steps: best.polish_steps,
        stop: best.stop.as_str(),
        start_q: best.start_q.clone(),
    };
    let path = dir.join("fig9-link12.svg");
    draw_fig9(&path, chain, &out)?;
    figures.push(path);
    Ok(out)
}

fn draw_fig9(path: &Path, chain: &Chain, out: &Link12Out) -> CliResult<()> {
    let p = Point3::from(out.line.point);
    let d = Vector3::from(out.line.direction);
    let colors = [BEFORE, RGBColor(120, 60, 160), AFTER];
    let mut scenes = Vec::new();
    for (k, q) in out.configurations.iter().enumerate() {
        let f = Frames::at(chain, q)?;
        let mut scene = Scene::new();
        let far = out.positions_along_line.iter().fold(0.0f64, |a, &s| a.max(s.abs())) + 0.3;
        scene.line(p - d * 0.3, p + d * far, GUIDE, 2, true);
        scene.label(p - d * 0.35, "line of minima", GUIDE);
        scene.pedestal(0.06, 0.25);
        scene.skeleton(&f, colors[k], 4, false);
        for t in f.link_poses() {
            scene.cuboid(t, &Vector3::repeat(0.05), Look::solid(RGBColor(200, 200, 200)));
        }
        // Joint 6 (axis z_5 through o_5) highlighted.
        let ax = &f.axes()[5];
        scene.cuboid(&f.link_poses()[5], &Vector3::repeat(0.09), Look::solid(RGBColor(240, 200, 40)));
        scene.label(ax.point + Vector3::new(0.0, 0.0, 0.08), "joint 6", BLACK);
        scene.objects(chain, &f, [12], Look::solid(OBJECT));
        scenes.push((
            format!(
                "o_6 = {:.6e} m², joint 6 at {:+.2} m",
                out.configuration_o6[k], out.positions_along_line[k]
            ),
            scene,
        ));
    }
    let bounds = shared_cube(scenes.iter().map(|(_, s)| s), 0.02);
    let caption = vec![
        "Fig. 9 (Sec. VII). The 12-link arm at hand pose (39) in three configurations that globally minimise o_6 (0.1 rad error on joint 6, the L on link 12).".to_string(),
        format!(
            "o_6 = {:.6e} m² = φ·λ_min of (38) ({:.6e}) to {:.1e}; the null space of [J; H_6] has dimension {}: joint 6's axis stays on the dashed line through the L's centroid.",
            out.o6_min, out.closed_form, out.relative_gap, out.nullity
        ),
        format!(
            "Joint 6 (yellow) slid along the line by {} m each way through that null space; o_6 there {:.6e}, {:.6e}.",
            SLIDE, out.configuration_o6[0], out.configuration_o6[2]
        ),
    ];
    write_svg(path, (1350, 480), &caption, |area| {
        let panes = area.split_evenly((1, 3));
        for (pane, (title, scene)) in panes.iter().zip(&scenes) {
            draw_scene(pane, title, scene, View { yaw: 0.8, pitch: 0.35 }, bounds)?;
        }
        Ok(())
    })
}

/// Appends Sec. VII's table.
pub fn table(s: &mut String, r: &Link12Out) -> std::fmt::Result {
    writeln!(
        s,
        "Sec. VII — 12-link arm at pose (39): o_6(L) for a {} rad error on joint 6, φ Euclidean",
        r.joint_error
    )?;
    writeln!(
        s,
        "  o_6 min {:.12e} m² ({} after {} first-order iterations and {} Newton steps); φ·λ_min (38) {:.12e}; relative gap {:.1e}",
        r.o6_min, r.stop, r.iterations, r.polish_steps, r.closed_form, r.relative_gap
    )?;
    let sv: Vec<String> = r.singular_values.iter().map(|v| format!("{v:.2e}")).collect();
    writeln!(s, "  null space of [J; H_6]: dimension {} (singular values {})", r.nullity, sv.join(", "))?;
    writeln!(
        s,
        "  line: point ({:.4}, {:.4}, {:.4}) m, direction ({:.4}, {:.4}, {:.4})",
        r.line.point[0],
        r.line.point[1],
        r.line.point[2],
        r.line.direction[0],
        r.line.direction[1],
        r.line.direction[2]
    )?;
    for (k, q) in r.configurations.iter().enumerate() {
        writeln!(
            s,
            "  along the line {:+.3} m: o_6 {:.9e}, axis off the line {:.1e} m  {}",
            r.positions_along_line[k],
            r.configuration_o6[k],
            r.axis_errors[k][0],
            qrow(q)
        )?;
    }
    writeln!(s)
}
