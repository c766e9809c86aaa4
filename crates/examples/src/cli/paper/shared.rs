//! What the paper's examples share: the fixtures they run on, the hand poses, and the
//! worst/best gradient-projection pair each reports (JSON shapes: contracts, add fields,
//! never rename).

use std::path::PathBuf;

use faultline_kinematics::{parse_dh_robot, Frames, Robot};
use faultline_redundancy::{optimize, Criterion, Direction, GpOptions, LoopPoint, Optimum, Task};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};
use serde::Serialize;

use super::super::common::CliResult;

/// A configuration and its cost (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct QCost {
    /// The configuration (rad).
    pub q: Vec<f64>,
    /// The cost there (m²: ρ carries the object unit, 1 m⁻¹ on segments, 1 m⁻³ on solids).
    pub cost: f64,
}

impl From<&LoopPoint> for QCost {
    fn from(p: &LoopPoint) -> Self {
        QCost { q: p.q.clone(), cost: p.value }
    }
}

/// A gradient-projection result (a contract: add fields, never rename).
#[derive(Debug, Clone, Serialize)]
pub struct GpOut {
    /// Where it started (rad), on the task.
    pub start_q: Vec<f64>,
    /// Where it stopped (rad).
    pub q: Vec<f64>,
    /// The cost there.
    pub cost: f64,
    /// The cost at the start.
    pub start_cost: f64,
    /// First-order iterations taken.
    pub iterations: usize,
    /// Reduced-Newton polish steps after them.
    pub polish_steps: usize,
    /// Why it stopped (`converged`, `joint-limit`, …).
    pub stop: &'static str,
}

impl From<&Optimum> for GpOut {
    fn from(o: &Optimum) -> Self {
        GpOut {
            start_q: o.start_q.clone(),
            q: o.q.clone(),
            cost: o.value,
            start_cost: o.start_value,
            iterations: o.iterations,
            polish_steps: o.polish_steps,
            stop: o.stop.as_str(),
        }
    }
}

/// Gradient projection's worst and best from one start (a contract).
#[derive(Debug, Clone, Serialize)]
pub struct GpPair {
    /// Ascent (the paper's "negative of the gradient" for the worst case).
    pub worst: GpOut,
    /// Descent.
    pub best: GpOut,
}

/// A robot of the repository's fixtures, compiled in.
pub fn fixture(name: &str) -> CliResult<Robot> {
    let text = match name {
        "planar3" => include_str!("../../../../../fixtures/robots/planar3.toml"),
        "k1207i" => include_str!("../../../../../fixtures/robots/k1207i.toml"),
        "k1207i-solids" => include_str!("../../../../../fixtures/robots/k1207i-solids.toml"),
        "link12" => include_str!("../../../../../fixtures/robots/link12.toml"),
        _ => unreachable!("no fixture {name}"),
    };
    let path = PathBuf::from(format!("fixtures/robots/{name}.toml"));
    Ok(Robot::from_description(parse_dh_robot(text, &path)?, &path))
}

/// A hand pose given by its rotation rows and position (m, base frame), as (37) and (39) print it.
pub fn pose(rows: [[f64; 3]; 3], p: [f64; 3]) -> Isometry3<f64> {
    let r = Matrix3::from_fn(|i, j| rows[i][j]);
    Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

/// The paper's hand pose (37) for the K-1207i.
pub fn pose37() -> Isometry3<f64> {
    pose([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]], [-0.25, -0.60, 0.0])
}

/// Gradient projection's worst and best from `start` on `task`.
pub fn gp_pair(
    chain: &faultline_kinematics::Chain,
    task: &Task,
    cost: &dyn Criterion,
    start: &[f64],
    options: &GpOptions,
) -> CliResult<(Optimum, Optimum)> {
    let worst = optimize(chain, task, cost, start, &GpOptions { direction: Direction::Worst, ..*options })?;
    let best = optimize(chain, task, cost, start, &GpOptions { direction: Direction::Best, ..*options })?;
    Ok((worst, best))
}

/// The cost at `q`, a typed error if it cannot be evaluated.
pub fn cost_from_q(robot: &Robot, cost: &faultline_redundancy::FailureCost, q: &[f64]) -> CliResult<f64> {
    Ok(cost.checked_value(&Frames::at(&robot.chain, q)?)?)
}

pub use crate::cli::optimize::qrow;
