//! Redundancy resolution for faultline: use a redundant arm's self-motion to make a
//! criterion f(q) (a failure cost, joint-limit distance, manipulability, …) small (best
//! case) or large (worst case) while the hand keeps its task.
//!
//! - [`criterion`]: the [`Criterion`] trait (f, ∇f, Hessian) and the joint-limit,
//!   manipulability and closure criteria.
//! - [`failure_cost`]: the paper's costs as criteria — Σ w_i δ̂_i, one δ̂_I, o_i(Ω_K) — under
//!   any failure model and φ, with analytic gradients ([`FailureCost`]).
//! - [`task`]: tasks — tool pose (6 rows), position (3), base-plane position (2) — with targets.
//! - [`linalg`]: damped least squares with its damping schedule, null-space projection,
//!   cofactor null vectors, the singular-value gap.
//! - [`projection`]: Newton re-projection onto the task inside the joint limits.
//! - [`optimum`]: what an optimisation at a fixed task seeks and ends with — [`Direction`],
//!   [`StopReason`], [`Optimum`] — read by gradient projection, the extended-Jacobian polish and
//!   path tracking.
//! - [`gradient_projection`]: Liégeois's q̇ = J⁺ẋ + (I − J⁺J)(∓k∇f) and configuration
//!   optimisation at a fixed task (saturation at the limits, line search, Newton polish).
//! - [`self_motion`]: self-motion loops (one degree of redundancy), their arcs inside the
//!   limits and the global extrema of a criterion over them.
//! - [`extended`]: the extended Jacobian (Baillieul), the augmented Jacobian and the
//!   algorithmic-redundancy null space of [J; H_f] (Sec. VII).
//! - [`path`]: tracking a sequence of hand poses with any of the three methods.
//!
//! ```
//! use faultline_kinematics::{dh_chain, DhLink};
//! use faultline_redundancy::{optimize, Direction, GpOptions, Manipulability, Task, TaskKind};
//! // The paper's Sec. V arm, its end point held, manipulability maximised by self-motion.
//! let chain = dh_chain("planar3", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
//! let start = [-0.9, -1.0, 1.7];
//! let task = Task::at(TaskKind::Plane, &chain, &start).unwrap();
//! let opts = GpOptions { direction: Direction::Worst, ..GpOptions::default() };
//! let r = optimize(&chain, &task, &Manipulability::new(TaskKind::Plane), &start, &opts).unwrap();
//! assert!(r.value >= r.start_value && r.task_error < 1e-10);
//! ```
//!
//! Its main use, the paper's: the best configuration for a failure cost. The same arm with
//! 1 kg at each link's end, a 0.1 rad calibration error anticipated at every joint,
//! f = Σ_i δ̂_i (Euclidean φ) made small by gradient projection:
//!
//! ```
//! use faultline_failures::Calibration;
//! use faultline_kinematics::{dh_chain, DhLink};
//! use faultline_measures::PhiKind;
//! use faultline_moments::Moments;
//! use faultline_redundancy::{optimize, CostMeasure, FailureCost, GpOptions, Task, TaskKind};
//! let chain = dh_chain("planar3", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
//! let mut moments = vec![Moments::point(1.0, nalgebra::Vector3::zeros()); 4];
//! moments[0] = Moments::zero(); // the base is never moved
//! let model = Box::new(Calibration::uniform(3, 0.1).unwrap());
//! let cost = FailureCost::sum(model, PhiKind::Euclidean, moments, CostMeasure::AllLinks).unwrap();
//! let start = [-0.9, -1.0, 1.7];
//! let task = Task::at(TaskKind::Plane, &chain, &start).unwrap();
//! let r = optimize(&chain, &task, &cost, &start, &GpOptions::default()).unwrap();
//! assert!(r.value < r.start_value && r.task_error < 1e-10);
//! ```
//!
//! The paper's equations here: none numbered — it uses gradient projection (its references 25
//! and 26) on the failure costs f = Σ_i w_i δ̂_i of Sec. V, and characterises the global
//! minima of Sec. VII (Fig. 9) by the null space of [J; H_f] computed here.
//!
//! Features: none; the crate depends on the layers below without their file loaders.
//!
//! Joints are numbered 1..n in docs and messages; slices are 0-based (joint i at `[i-1]`).
//! Units SI (m, rad); every vector is in the world (base) frame.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod clearance_cost;
pub mod criterion;
pub mod error;
pub mod extended;
pub mod failure_cost;
pub mod gradient_projection;
pub mod linalg;
pub mod optimum;
pub mod path;
pub mod projection;
pub mod self_motion;
pub mod task;

pub use clearance_cost::ClearanceCost;
pub use criterion::{checked_gradient, ClosureCriterion, Criterion, JointLimitCriterion, Manipulability};
pub use error::{RedundancyError, Result};
pub use extended::{
    algorithmic_null_space, extended_jacobian, optimality_residual, polish_extended, projected_gradient_norm,
    solve_augmented, solve_extended, AlgorithmicRedundancy, NewtonOptions, NewtonOutcome, Partition,
    Polished,
};
pub use failure_cost::{CostMeasure, FailureCost};
pub use gradient_projection::{
    gradient_projection_rate, optimize, optimize_with, Direction, GpOptions, GpScratch, OptimizerScratch,
    Optimum, StopReason,
};
pub use linalg::DampingSchedule;
pub use path::{track, TrackMethod, TrackOptions, TrackStop, Trajectory};
pub use projection::{project_onto_task, ProjectionOptions, ProjectionScratch};
pub use self_motion::{
    analyze_loop, distance_to_loop, feasible, find_loops, loops_from, self_motion_extrema, trace_loop,
    wrap_into_limits, ExtremaOptions, FeasibleArc, LoopAnalysis, LoopPoint, LoopSearchOptions,
    SelfMotionExtrema, SelfMotionLoop, TraceOptions,
};
pub use task::{Task, TaskKind};
