//! Path tracking: follow a sequence of tool poses (world frame) while optimising a
//! criterion with gradient projection, tracking its critical point with the extended
//! Jacobian, or holding its value with the augmented Jacobian; returns the joint
//! trajectory, f and the task error at every pose.

use faultline_kinematics::{Chain, Frames};
use nalgebra::Isometry3;

use crate::criterion::Criterion;
use crate::error::{RedundancyError, Result};
use crate::extended::{solve_augmented, solve_extended, task_rows, NewtonOptions, NewtonOutcome, Partition};
use crate::gradient_projection::{check_start, optimize_with, GpOptions, GpScratch, StopReason};
use crate::task::{Task, TaskKind};

/// How the redundancy is resolved along the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrackMethod {
    /// Gradient projection: at each pose, Newton onto the new target then at most
    /// `steps_per_pose` optimisation iterations.
    GradientProjection {
        /// Optimisation iterations per pose.
        steps_per_pose: usize,
    },
    /// Extended Jacobian: Newton on [e; Nᵀ∇f] = 0 at each pose (the start is first brought
    /// to a critical point by a gradient-projection optimisation at the first pose).
    Extended,
    /// Augmented Jacobian: Newton on [e; f_d − f] = 0 at each pose, f_d = f at the start.
    Augmented,
}

/// Settings of [`track`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackOptions {
    /// The resolution method.
    pub method: TrackMethod,
    /// Gradient-projection settings (GP steps, and the extended method's first optimisation).
    pub gp: GpOptions,
    /// Newton settings of the extended and augmented methods.
    pub newton: NewtonOptions,
}

impl Default for TrackOptions {
    fn default() -> Self {
        TrackOptions {
            method: TrackMethod::GradientProjection { steps_per_pose: 10 },
            gp: GpOptions::default(),
            newton: NewtonOptions::default(),
        }
    }
}

/// Why tracking stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum TrackStop {
    /// Every pose was reached.
    Completed,
    /// A method-specific failure at pose `index` (0-based); the trajectory holds the poses before.
    Failed {
        /// The pose where it stopped.
        index: usize,
        /// What happened there.
        outcome: NewtonOutcome,
    },
    /// Gradient projection stopped at a kinematic singularity at pose `index`.
    Singular {
        /// The pose.
        index: usize,
    },
}

/// A tracked trajectory: one entry per pose reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Joint values at each pose (rad or m), inside the limits.
    pub q: Vec<Vec<f64>>,
    /// f at each pose.
    pub value: Vec<f64>,
    /// Task error ‖e‖ at each pose (m and rad).
    pub task_error: Vec<f64>,
    /// Why it stopped.
    pub stop: TrackStop,
}

/// Tracks `poses` (world frame) with a task of `kind`, from `start`, resolving the
/// redundancy with `options.method` for `criterion` (minimised by GP when `gp.direction` is Best).
pub fn track(
    chain: &Chain,
    kind: TaskKind,
    poses: &[Isometry3<f64>],
    criterion: &dyn Criterion,
    start: &[f64],
    options: &TrackOptions,
) -> Result<Trajectory> {
    let (method, gp, newton) = (options.method, &options.gp, &options.newton);
    let Some(first) = poses.first() else {
        return Err(RedundancyError::WrongLength { what: "path", expected: 1, got: 0 });
    };
    let mut task = Task::new(kind, *first);
    check_start(chain, &task, start)?;
    let mut ws = GpScratch::new(chain);
    let mut traj = Trajectory { q: vec![], value: vec![], task_error: vec![], stop: TrackStop::Completed };
    let mut q = start.to_vec();
    let mut partition: Option<Partition> = None;
    let mut desired: Option<f64> = None;
    for (index, pose) in poses.iter().enumerate() {
        task = task.with_target(*pose);
        match method {
            TrackMethod::GradientProjection { steps_per_pose } => {
                let opts = GpOptions { max_iterations: steps_per_pose, ..*gp };
                let r = optimize_with(chain, &task, criterion, &q, &opts, &mut ws)?;
                if r.stop == StopReason::Singular {
                    traj.stop = TrackStop::Singular { index };
                    break;
                }
                q = r.q;
            }
            TrackMethod::Extended => {
                if partition.is_none() {
                    let r = optimize_with(chain, &task, criterion, &q, gp, &mut ws)?;
                    q = r.q;
                    let f = Frames::at(chain, &q)?;
                    partition = Some(Partition::choose(&task_rows(&task, &f)?));
                }
                let p = partition.as_ref().expect("set above");
                let mut trial = q.clone();
                match solve_extended(chain, &task, criterion, p, &mut trial, newton)? {
                    NewtonOutcome::Solved { .. } => q = trial,
                    outcome => {
                        traj.stop = TrackStop::Failed { index, outcome };
                        break;
                    }
                }
            }
            TrackMethod::Augmented => {
                if desired.is_none() {
                    let f = Frames::at(chain, &q)?;
                    desired = Some(criterion.value(&f, &q));
                }
                let d = [desired.expect("set above")];
                let mut trial = q.clone();
                match solve_augmented(chain, &task, &[criterion], &d, &mut trial, newton)? {
                    NewtonOutcome::Solved { .. } => q = trial,
                    outcome => {
                        traj.stop = TrackStop::Failed { index, outcome };
                        break;
                    }
                }
            }
        }
        let f = Frames::at(chain, &q)?;
        traj.value.push(criterion.value(&f, &q));
        traj.task_error.push(task.error_norm(&f));
        traj.q.push(q.clone());
    }
    Ok(traj)
}
