//! Configuration optimisation at a fixed task: the start checked and projected onto the
//! task, then first-order iterations (direction, step length, line search) until a stop
//! reason holds, then the optional reduced-Newton polish.

use faultline_kinematics::Chain;

use super::line_search::{barzilai_borwein, line_search};
use super::options::GpOptions;
use super::polish::newton_polish;
use super::saturation::{evaluate, GpScratch, OptimizerScratch, Point};
use crate::criterion::Criterion;
use crate::error::{check_finite, RedundancyError, Result};
use crate::optimum::{Optimum, StopReason};
use crate::projection::{project_onto_task, ProjectionOptions};
use crate::task::Task;

/// Checks the start: finite, right length, inside the limits, redundant task.
pub fn check_start(chain: &Chain, task: &Task, start: &[f64]) -> Result<()> {
    check_finite("start q", start, chain.dof())?;
    task.redundancy(chain)?;
    for (i, (j, &v)) in chain.joints.iter().zip(start).enumerate() {
        if let Some(l) = j.limits {
            if !l.contains(v) {
                return Err(RedundancyError::OutsideLimits {
                    joint: i + 1,
                    value: v,
                    lower: l.lower,
                    upper: l.upper,
                });
            }
        }
    }
    Ok(())
}

/// Optimises f over the self-motion of `task` from `start` (inside the limits): the best
/// (min f) or worst (max f) configuration that gradient projection reaches, with the task
/// error below `options.task_tolerance` at every iterate. The start is first projected
/// onto the task. Errors: no redundancy, a start outside the limits or not finite, an
/// unreachable target, a criterion whose gradient is exactly zero at the start
/// ([`RedundancyError::ConstantCriterion`]) or that is not finite.
pub fn optimize(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    start: &[f64],
    options: &GpOptions,
) -> Result<Optimum> {
    options.check()?;
    check_start(chain, task, start)?;
    let mut ws = GpScratch::new(chain);
    optimize_with(chain, task, criterion, start, options, &mut ws)
}

/// [`optimize`] with caller-provided scratch.
pub fn optimize_with(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    start: &[f64],
    options: &GpOptions,
    ws: &mut GpScratch,
) -> Result<Optimum> {
    let sign = options.direction.sign();
    let popt = ProjectionOptions {
        tolerance: options.task_tolerance,
        damping: options.damping,
        ..ProjectionOptions::default()
    };
    let mut q = start.to_vec();
    ws.projection.frozen.iter_mut().for_each(|f| *f = false);
    project_onto_task(chain, task, &mut q, &mut ws.frames, &mut ws.projection, &popt)?;
    let (cur, sigma_min) = evaluate(chain, task, criterion, &q, sign, ws)?;
    if ws.grad.iter().all(|&g| g == 0.0) {
        return Err(RedundancyError::ConstantCriterion {
            name: criterion.name().into(),
            reason: "its gradient is exactly zero at the start".into(),
        });
    }
    let start_value = cur.f;
    let mut scratch = std::mem::take(&mut ws.optimizer);
    let result = iterate(
        chain,
        task,
        criterion,
        options,
        &popt,
        ws,
        &mut scratch,
        q,
        cur,
        sigma_min,
        start_value,
        start,
    );
    ws.optimizer = scratch;
    result
}

/// The iterations of [`optimize_with`] from a start already on the task.
#[allow(clippy::too_many_arguments)]
fn iterate(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    options: &GpOptions,
    popt: &ProjectionOptions,
    ws: &mut GpScratch,
    scratch: &mut OptimizerScratch,
    mut q: Vec<f64>,
    mut cur: Point,
    mut sigma_min: f64,
    start_value: f64,
    start: &[f64],
) -> Result<Optimum> {
    let n = chain.dof();
    let sign = options.direction.sign();
    let OptimizerScratch { direction: d, trial, previous_q, previous_descent, frozen: frozen_before } =
        scratch;
    let mut has_previous = false;
    let mut step = options.initial_step;
    let mut iterations = 0;
    let mut history = Vec::with_capacity(options.max_iterations.min(4096) + 1);
    history.push(cur.f);
    // a cost far below 1 (a millimetre arm's δ̂ is ~10⁻¹⁰) scales the absolute tolerance down with it
    let absolute_tolerance = options.gradient_tolerance * start_value.abs().min(1.0);
    // σ of the position rows scales with the arm's size: below 1 m, so does the threshold
    let singular_tolerance = options.singular_tolerance * chain.length_scale().min(1.0);
    let stop = loop {
        if sigma_min < singular_tolerance {
            break StopReason::Singular;
        }
        let tol = absolute_tolerance.max(options.relative_gradient_tolerance * cur.gnorm);
        if cur.pnorm <= tol {
            break if ws.frozen.iter().any(|&f| f) { StopReason::JointLimit } else { StopReason::Converged };
        }
        if iterations >= options.max_iterations {
            break StopReason::MaxIterations;
        }
        iterations += 1;
        for i in 0..n {
            d[i] = -sign * ws.projected[i] / cur.pnorm;
        }
        if has_previous {
            step = barzilai_borwein(q.as_slice(), previous_q, d, previous_descent, cur.pnorm, step, options);
        }
        frozen_before.copy_from_slice(&ws.frozen);
        let accepted = line_search(
            chain,
            task,
            criterion,
            options,
            popt,
            ws,
            &q,
            d,
            trial,
            frozen_before,
            &cur,
            &mut step,
        )?;
        match accepted {
            Some((pt, smin)) => {
                for i in 0..n {
                    previous_descent[i] = d[i] * cur.pnorm;
                }
                previous_q.copy_from_slice(&q);
                has_previous = true;
                q.copy_from_slice(trial);
                cur = pt;
                sigma_min = smin;
                history.push(cur.f);
            }
            None => {
                ws.frames.update(chain, &q)?;
                cur = evaluate(chain, task, criterion, &q, sign, ws)?.0;
                break StopReason::Stalled;
            }
        }
    };
    let mut stop = stop;
    let mut polish_steps = 0;
    if options.newton_polish > 0 && !ws.frozen.iter().any(|&f| f) && stop != StopReason::Singular {
        let (f, pnorm, steps) = newton_polish(chain, task, criterion, options, popt, ws, &mut q, cur.f)?;
        polish_steps = steps;
        if steps > 0 {
            history.push(f);
        }
        cur.f = f;
        cur.pnorm = pnorm;
        let tol = absolute_tolerance.max(options.relative_gradient_tolerance * cur.gnorm);
        if pnorm <= tol {
            stop = StopReason::Converged;
        }
    }
    ws.frames.update(chain, &q)?;
    let task_error = task.error_norm(&ws.frames);
    let active_limits = (0..n).filter(|&i| ws.frozen[i]).map(|i| i + 1).collect();
    Ok(Optimum {
        direction: options.direction,
        start_q: start.to_vec(),
        q,
        start_value,
        value: cur.f,
        task_error,
        projected_gradient_norm: cur.pnorm,
        iterations,
        polish_steps,
        stop,
        active_limits,
        history,
    })
}
