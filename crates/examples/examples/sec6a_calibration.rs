//! Paper Sec. VI-A, Figs. 6-7: the RRC K-1207i holds hand pose (37) and a 0.1 rad
//! calibration error on one joint moves the L-shaped object on link 7. For each of joints
//! 2-5 the self-motion takes the single-object measure o_i(Ω_7) (7), (14) to its worst and
//! best; the paper reports worst/best ratios of 326, 4, 14 and 159. o_1 and o_7 cannot
//! change once the hand is fixed (the axis and the object move together).
//!
//! ```text
//! cargo run --release --example sec6a_calibration [-- --quick]
//! ```
//!
//! Prints `name = value` lines, per joint i: `oI_gp_worst`, `oI_gp_best` (gradient
//! projection from `home`), `oI_worst`, `oI_best`, `oI_ratio` (global, over every
//! self-motion loop inside the limits); then `o1_variation`, `o7_variation`: the relative
//! spread (max − min)/max of o_1, o_7 over every traced loop point.

use std::error::Error;
use std::path::Path;

use faultline_failures::Calibration;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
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

/// o_j(Ω_7) alone as a criterion: a fixed bound q̃ = 0.1 rad on every joint (the
/// calibration model has zero ∇q̃), Euclidean φ (3), weight 1 on joint j (1..=7).
fn object_error(moments: &[Moments], j: usize) -> Result<FailureCost, Box<dyn Error>> {
    let model = Calibration::uniform(7, 0.1)?;
    let measure = CostMeasure::Object { link: 7 };
    Ok(FailureCost::single(Box::new(model), PhiKind::Euclidean, moments.to_vec(), measure, j - 1)?)
}

fn main() -> Result<(), Box<dyn Error>> {
    let quick = std::env::args().skip(1).any(|a| a == "--quick");

    // D-H of Table I, limits of Table II; link 7 carries the L of four 0.06 m cubes, ρ = 1 m⁻³.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/k1207i.toml");
    let robot = Robot::load(Path::new(path), &LoadOptions::default())?;
    let chain = &robot.chain;
    let home = robot.configurations.get("home").ok_or("k1207i.toml names no home")?;
    let (moments, _notices) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;

    // The full hand pose is held: 6 rows, 7 joints, one degree of redundancy.
    let task = Task::new(TaskKind::Pose, pose37());

    // Every self-motion loop of (37) (the one through `home` first), traced once and
    // shared by every criterion below. With --quick only a few IK seeds look for more.
    let search = LoopSearchOptions { starts: if quick { 4 } else { 32 }, ..LoopSearchOptions::default() };
    let loops = find_loops(chain, &task, Some(home), &TraceOptions::default(), &search)?;
    println!("loops = {}", loops.len());

    for j in 2..=5 {
        let cost = object_error(&moments, j)?;
        // Local: gradient projection from home (the paper's method).
        let gp =
            |direction| optimize(chain, &task, &cost, home, &GpOptions { direction, ..GpOptions::default() });
        let (gp_worst, gp_best) = (gp(Direction::Worst)?, gp(Direction::Best)?);
        // Global: every interior extremum and limit end of every loop's feasible arcs.
        let extrema = self_motion_extrema(chain, loops.clone(), &cost, &ExtremaOptions::default())?;
        let worst = extrema.worst.ok_or("no loop configuration inside the limits")?;
        let best = extrema.best.ok_or("no loop configuration inside the limits")?;
        println!("o{j}_gp_worst = {:e}", gp_worst.value);
        println!("o{j}_gp_best = {:e}", gp_best.value);
        println!("o{j}_worst = {:e}", worst.value);
        println!("o{j}_best = {:e}", best.value);
        println!("o{j}_ratio = {:e}", worst.value / best.value);
    }

    // o_1 and o_7 along the loops: joint 1's axis is fixed in the base and the object in
    // the hand, joint 7's axis and the object both move with the hand — neither changes.
    for j in [1, 7] {
        let cost = object_error(&moments, j)?;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for q in loops.iter().flat_map(|l| &l.points) {
            let v = cost.checked_value(&Frames::at(chain, q)?)?;
            (lo, hi) = (lo.min(v), hi.max(v));
        }
        println!("o{j} = {hi:e}");
        println!("o{j}_variation = {:e}", (hi - lo) / hi);
    }
    Ok(())
}
