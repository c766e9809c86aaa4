//! Paper Sec. VI-B, Fig. 8: the RRC K-1207i holds hand pose (37) while its self-motion
//! takes δ̂_1, the multi-object measure (22) of a free-swinging failure of joint 1 over
//! every link's solid, to its worst and best. Path length φ = q̃² (2), healthy joints
//! stationary; ρ = 1 m⁻³ over the solids. The paper reports δ̂_1 = 0.384 worst and 0.038
//! best with its CAD models; here the solids are cylinders and the base is wall-mounted
//! (gravity along −x_0: with a vertical joint 1 a free swing never moves) — see the header
//! of fixtures/robots/k1207i-solids.toml.
//!
//! ```text
//! cargo run --release --example sec6b_free_swinging [-- --quick]
//! ```
//!
//! Prints `name = value` lines: the start value, gradient projection's worst and best
//! from `home`, the global worst and best over every self-motion loop, their ratio.

use std::error::Error;
use std::path::Path;

use faultline_failures::FreeSwinging;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    find_loops, optimize, self_motion_extrema, CostMeasure, Direction, ExtremaOptions, FailureCost,
    GpOptions, LoopSearchOptions, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};

/// The hand pose (37): approach axis z_7 along −x_0, hand at (−0.25, −0.60, 0) m.
fn pose37() -> Isometry3<f64> {
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Isometry3::from_parts(Translation3::new(-0.25, -0.60, 0.0), rotation)
}

fn main() -> Result<(), Box<dyn Error>> {
    let quick = std::env::args().skip(1).any(|a| a == "--quick");

    // Table I-III (D-H, limits, masses and centres of mass) with cylinder link solids.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/k1207i-solids.toml");
    let robot = Robot::load(Path::new(path), &LoadOptions::default())?;
    let chain = &robot.chain;
    let home = robot.configurations.get("home").ok_or("k1207i-solids.toml names no home")?;

    // Two different weightings of the same links: the interest objects (the solids,
    // ρ = 1 m⁻³) for the measure, and the physical inertials (ρ = mass density) inside the
    // failure model, which locates the outboard centre of mass that gravity settles.
    let (solids, _notices) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let model = FreeSwinging::from_robot(&robot)?.only(0)?; // joint 1 fails, the rest hold

    // f = δ̂_1: every link's object (links 1..7) under joint 1's q̃_1(q).
    let cost = FailureCost::single(Box::new(model), PhiKind::PathLength, solids, CostMeasure::AllLinks, 0)?;
    let task = Task::new(TaskKind::Pose, pose37());
    let start = cost.checked_value(&Frames::at(chain, home)?)?;

    // Local extrema by gradient projection from home (the paper's method).
    let gp =
        |direction| optimize(chain, &task, &cost, home, &GpOptions { direction, ..GpOptions::default() });
    let (gp_worst, gp_best) = (gp(Direction::Worst)?, gp(Direction::Best)?);

    // Global extrema over every self-motion loop of (37), inside the limits.
    let search = LoopSearchOptions { starts: if quick { 4 } else { 32 }, ..LoopSearchOptions::default() };
    let loops = find_loops(chain, &task, Some(home), &TraceOptions::default(), &search)?;
    let n_loops = loops.len();
    let extrema = self_motion_extrema(chain, loops, &cost, &ExtremaOptions::default())?;
    let worst = extrema.worst.ok_or("no loop configuration inside the limits")?;
    let best = extrema.best.ok_or("no loop configuration inside the limits")?;

    println!("loops = {n_loops}");
    println!("start = {start:e}");
    println!("gp_worst = {:e}", gp_worst.value);
    println!("gp_worst_stop = {}", gp_worst.stop.as_str());
    println!("gp_best = {:e}", gp_best.value);
    println!("gp_best_stop = {}", gp_best.stop.as_str());
    println!("worst = {:e}", worst.value);
    println!("best = {:e}", best.value);
    println!("ratio = {:e}", worst.value / best.value);
    // δ̂ (m², ρ = 1 m⁻³) is a 1 m³ cube's mean squared displacement: √δ̂ m is that cube's equivalent
    // translation (the paper: 0.384 ↔ 62 cm, 0.038 ↔ 19 cm).
    println!("worst_cube_translation = {:e}", worst.value.sqrt());
    println!("best_cube_translation = {:e}", best.value.sqrt());
    Ok(())
}
