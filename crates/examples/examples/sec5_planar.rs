//! Paper Sec. V, Fig. 5: the three-link planar arm holding its end point at (0.61, −1.92)
//! while its self-motion moves f = Σ_i δ̂_i, the multi-object measure (22) summed over a
//! free-swinging failure of any joint, to its worst and best configurations.
//!
//! Only the library crates' public API is used, as in a robot stack of your own:
//! kinematics (robot file, frames) → moments (each link's segment, eqs. 8-10) → failures
//! (free swinging: q̃_i(q) from gravity) → redundancy (the cost as a criterion, gradient
//! projection, self-motion loops).
//!
//! ```text
//! cargo run --release --example sec5_planar [-- --quick]
//! ```
//!
//! Prints `name = value` lines: the cost at the start, gradient projection's best and
//! worst from there, the global worst and best over every self-motion loop, and their
//! ratio (the paper: "improved by more than a factor of five").

use std::error::Error;
use std::path::Path;

use faultline_failures::FreeSwinging;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    find_loops, optimize, project_onto_task, self_motion_extrema, CostMeasure, Direction, ExtremaOptions,
    FailureCost, GpOptions, LoopSearchOptions, ProjectionOptions, ProjectionScratch, Task, TaskKind,
    TraceOptions,
};
use nalgebra::Isometry3;

fn main() -> Result<(), Box<dyn Error>> {
    // `--quick`: fewer multi-start IK seeds for the loop search (the loop through the start
    // is always traced first, so the global extrema still cover gradient projection's).
    let quick = std::env::args().skip(1).any(|a| a == "--quick");

    // Unit links, unit point masses at the link centres, gravity along −y of the base
    // (the vertical plane); each link's interest object is its segment, ρ = 1 m⁻¹.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
    let robot = Robot::load(Path::new(path), &LoadOptions::default())?;
    let chain = &robot.chain;

    // The objects' moments m, h, I, once, each in its own link frame (n + 1 entries, the
    // base's at [0]).
    let (moments, _notices) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;

    // A free-swinging failure anticipated in every joint: gravity settles the outboard
    // centre of mass at its lowest point, so q̃_i depends on q (the model's ∇q̃ enters ∇f).
    let model = FreeSwinging::from_robot(&robot)?;

    // f = Σ_i δ̂_i with Euclidean distance, φ = 2(1 − cos q̃) (3).
    let cost = FailureCost::sum(Box::new(model), PhiKind::Euclidean, moments, CostMeasure::AllLinks)?;

    // End-point positioning in the x-y plane: 2 task rows, 3 joints, one degree of redundancy.
    let task = Task::new(TaskKind::Plane, Isometry3::translation(0.61, -1.92, 0.0));

    // Start: the file's `home` configuration, projected onto the task by damped Newton.
    let mut start = robot.configurations.get("home").ok_or("planar3.toml names no home")?.clone();
    let mut frames = Frames::new(chain);
    let mut scratch = ProjectionScratch::new(chain.dof());
    project_onto_task(chain, &task, &mut start, &mut frames, &mut scratch, &ProjectionOptions::default())?;
    let start_value = cost.checked_value(&frames)?;

    // Gradient projection (Liégeois, the paper's [25], [26]): q̇ = (I − J⁺J)(∓∇f), each step
    // re-projected onto the task; descending for the best case, ascending for the worst.
    let gp =
        |direction| optimize(chain, &task, &cost, &start, &GpOptions { direction, ..GpOptions::default() });
    let gp_best = gp(Direction::Best)?;
    let gp_worst = gp(Direction::Worst)?;

    // The global extrema: every self-motion loop of this end point (multi-start IK, the
    // loop through `start` first), each traced and searched for every interior extremum.
    // Gradient projection only finds the local extremum uphill/downhill of the start; f(q₁)
    // has several local minima (Fig. 5, right).
    let search = LoopSearchOptions { starts: if quick { 4 } else { 32 }, ..LoopSearchOptions::default() };
    let loops = find_loops(chain, &task, Some(&start), &TraceOptions::default(), &search)?;
    let n_loops = loops.len();
    let extrema = self_motion_extrema(chain, loops, &cost, &ExtremaOptions::default())?;
    let worst = extrema.worst.ok_or("no loop configuration inside the limits")?;
    let best = extrema.best.ok_or("no loop configuration inside the limits")?;
    let n_minima: usize = extrema.loops.iter().map(|a| a.local_minima.len()).sum();

    println!("loops = {n_loops}");
    println!("local_minima = {n_minima}");
    println!("start = {start_value:e}");
    println!("gp_best = {:e}", gp_best.value);
    println!("gp_best_stop = {}", gp_best.stop.as_str());
    println!("gp_worst = {:e}", gp_worst.value);
    println!("gp_worst_stop = {}", gp_worst.stop.as_str());
    println!("worst = {:e}", worst.value);
    println!("best = {:e}", best.value);
    println!("ratio = {:e}", worst.value / best.value);
    println!("worst_q = {:?}", worst.q);
    println!("best_q = {:?}", best.q);
    Ok(())
}
