//! Newton re-projection onto the task: q ← q + J⁺_λ e until the task error is below
//! tolerance, inside the joint limits (a joint whose correction would cross a limit is
//! stopped at it and frozen for the remaining steps — never clamped afterwards).

use faultline_kinematics::{Chain, Frames};
use nalgebra::Matrix6xX;

use crate::error::{RedundancyError, Result};
use crate::linalg::{damped_step, DampingSchedule, RowSpace};
use crate::task::Task;

/// Settings of [`project_onto_task`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProjectionOptions {
    /// Task error tolerance ‖e‖ (m and rad; raised to the chain's
    /// [`faultline_kinematics::Chain::position_resolution`] for very large arms).
    pub tolerance: f64,
    /// Newton step budget.
    pub max_iterations: usize,
    /// Damping near singularities.
    pub damping: DampingSchedule,
    /// Largest joint step (∞-norm, rad or m) per Newton step.
    pub max_step: f64,
    /// Task error below which the Newton step is undamped (truncated pseudo-inverse), so
    /// that the last steps converge quadratically even near a singularity, where damped
    /// least squares alone converges only linearly (m and rad).
    pub undamped_below: f64,
}

impl Default for ProjectionOptions {
    fn default() -> Self {
        ProjectionOptions {
            tolerance: 1e-11,
            max_iterations: 60,
            damping: DampingSchedule::default(),
            max_step: 0.5,
            undamped_below: 1e-4,
        }
    }
}

/// Scratch buffers for [`project_onto_task`] (so that loops do not allocate).
#[derive(Debug, Clone)]
pub struct ProjectionScratch {
    /// Task Jacobian (6 × n, masked).
    pub jac: Matrix6xX<f64>,
    /// Step Δq.
    pub dq: Vec<f64>,
    /// Joints frozen at a limit.
    pub frozen: Vec<bool>,
}

impl ProjectionScratch {
    /// Buffers for a chain of n joints.
    pub fn new(n: usize) -> Self {
        ProjectionScratch { jac: Matrix6xX::zeros(n), dq: vec![0.0; n], frozen: vec![false; n] }
    }
}

/// The largest α ∈ [0, 1] with q + α·dq inside the limits, and the joint (0-based) that
/// stops it first (`None` when α = 1).
pub fn limit_ratio(chain: &Chain, q: &[f64], dq: &[f64]) -> (f64, Option<usize>) {
    let mut alpha = 1.0;
    let mut who = None;
    for (i, j) in chain.joints.iter().enumerate() {
        if let Some(l) = j.limits {
            let a = if dq[i] > 0.0 {
                (l.upper - q[i]) / dq[i]
            } else if dq[i] < 0.0 {
                (l.lower - q[i]) / dq[i]
            } else {
                f64::INFINITY
            };
            if a < alpha {
                alpha = a.max(0.0);
                who = Some(i);
            }
        }
    }
    (alpha, who)
}

/// Moves q along dq by α, putting a stopping joint exactly on its limit.
pub fn step_within_limits(chain: &Chain, q: &mut [f64], dq: &[f64], alpha: f64, stopper: Option<usize>) {
    for i in 0..q.len() {
        q[i] += alpha * dq[i];
    }
    if let Some(i) = stopper {
        if let Some(l) = chain.joints[i].limits {
            q[i] = if dq[i] > 0.0 { l.upper } else { l.lower };
        }
    }
    // Rounding can leave a joint an ulp outside: the step then stops at the limit itself.
    for (v, j) in q.iter_mut().zip(&chain.joints) {
        if let Some(l) = j.limits {
            *v = v.clamp(l.lower, l.upper);
        }
    }
}

/// Projects q onto `task` in place by damped Newton steps (Δq = J⁺_λ e, λ from
/// `options.damping` while ‖e‖ > `options.undamped_below`, λ = 0 after), with `frames` refreshed at the result. Joints marked in
/// `scratch.frozen` on entry do not move. Returns the Newton steps taken, or
/// [`RedundancyError::Unreachable`] when the tolerance is not met.
pub fn project_onto_task(
    chain: &Chain,
    task: &Task,
    q: &mut [f64],
    frames: &mut Frames,
    scratch: &mut ProjectionScratch,
    options: &ProjectionOptions,
) -> Result<usize> {
    let mask = task.kind.mask();
    task.check()?;
    frames.update(chain, q)?;
    let mut e = task.error(frames);
    let mut it = 0;
    // never below what f64 resolves at this arm's size
    let tolerance = options.tolerance.max(chain.position_resolution());
    while e.norm() > tolerance {
        if it >= options.max_iterations {
            return Err(RedundancyError::Unreachable { residual: e.norm(), iterations: it, tolerance });
        }
        it += 1;
        task.jacobian_into(frames, &mut scratch.jac)?;
        for (j, &fz) in scratch.frozen.iter().enumerate() {
            if fz {
                scratch.jac.column_mut(j).fill(0.0);
            }
        }
        let rs = RowSpace::new(&scratch.jac, &mask);
        let schedule = if e.norm() <= options.undamped_below {
            DampingSchedule { epsilon: 0.0, lambda_max: 0.0 }
        } else {
            options.damping
        };
        damped_step(&scratch.jac, &rs, &e, &schedule, &mut scratch.dq);
        let big = scratch.dq.iter().fold(0.0f64, |a, d| a.max(d.abs()));
        if big > options.max_step {
            let s = options.max_step / big;
            scratch.dq.iter_mut().for_each(|d| *d *= s);
        }
        let (alpha, stopper) = limit_ratio(chain, q, &scratch.dq);
        step_within_limits(chain, q, &scratch.dq, alpha, stopper);
        if let Some(i) = stopper {
            scratch.frozen[i] = true;
        }
        frames.update(chain, q)?;
        e = task.error(frames);
        if !e.norm().is_finite() {
            return Err(RedundancyError::Unreachable { residual: e.norm(), iterations: it, tolerance });
        }
    }
    Ok(it)
}
