//! The step length of one gradient-projection iteration: the Barzilai–Borwein first trial,
//! then an Armijo backtracking search along the descent direction, each trial cut at the
//! first joint limit it would cross and re-projected onto the task.

use faultline_kinematics::Chain;

use super::options::GpOptions;
use super::saturation::{evaluate, GpScratch, Point};
use crate::criterion::Criterion;
use crate::error::Result;
use crate::projection::{limit_ratio, project_onto_task, step_within_limits, ProjectionOptions};
use crate::task::Task;

/// The Barzilai–Borwein first trial length after an accepted step:
/// α = ‖Δq‖² / ⟨Δq, Δ(sign·P∇f)⟩, step = α ‖P∇f‖ within [`GpOptions::min_step`,
/// `max_step`]; where the curvature along the last step is not positive, twice the last
/// step (at most `max_step`). `d` is the unit descent direction at `q`, `pnorm` its
/// ‖P∇f‖, `previous_descent` the descent vector at `previous_q`.
pub(super) fn barzilai_borwein(
    q: &[f64],
    previous_q: &[f64],
    d: &[f64],
    previous_descent: &[f64],
    pnorm: f64,
    step: f64,
    options: &GpOptions,
) -> f64 {
    let (mut ss, mut sy) = (0.0, 0.0);
    for i in 0..q.len() {
        let s = q[i] - previous_q[i];
        let y = -(d[i] * pnorm) + previous_descent[i];
        ss += s * s;
        sy += s * y;
    }
    if sy > 0.0 {
        (ss / sy * pnorm).clamp(options.min_step, options.max_step)
    } else {
        (2.0 * step).min(options.max_step)
    }
}

/// Backtracks from `step` along the unit direction `d` at `q` (point `cur`) until a trial,
/// cut at the first limit it crosses and re-projected onto the task, satisfies Armijo's
/// condition (or lowers ‖P∇f‖ where f's change is within rounding). A trial whose
/// re-projection fails is shortened fourfold; a rejected one by quadratic interpolation of
/// sign·f, kept within [0.1, 0.5] of the step. Returns the accepted point in `trial` with
/// its σ_min, or None once the step falls below `min_step`; `step` is left at the length
/// tried last. `frozen_before` are the joints frozen at `q`.
#[allow(clippy::too_many_arguments)]
pub(super) fn line_search(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    options: &GpOptions,
    popt: &ProjectionOptions,
    ws: &mut GpScratch,
    q: &[f64],
    d: &[f64],
    trial: &mut [f64],
    frozen_before: &[bool],
    cur: &Point,
    step: &mut f64,
) -> Result<Option<(Point, f64)>> {
    let sign = options.direction.sign();
    loop {
        if *step < options.min_step {
            return Ok(None);
        }
        for i in 0..q.len() {
            ws.tmp[i] = *step * d[i];
        }
        let (alpha, stopper) = limit_ratio(chain, q, &ws.tmp);
        trial.copy_from_slice(q);
        step_within_limits(chain, trial, &ws.tmp, alpha, stopper);
        ws.projection.frozen.copy_from_slice(frozen_before);
        if let Some(i) = stopper {
            ws.projection.frozen[i] = true;
        }
        let taken = alpha * *step;
        if project_onto_task(chain, task, trial, &mut ws.frames, &mut ws.projection, popt).is_err() {
            *step *= 0.25;
            continue;
        }
        let (pt, smin) = evaluate(chain, task, criterion, trial, sign, ws)?;
        let decrease = sign * (pt.f - cur.f);
        let armijo = decrease <= -options.armijo * taken * cur.pnorm;
        let rounding = decrease.abs() <= 8.0 * f64::EPSILON * cur.f.abs().max(1e-300) && pt.pnorm < cur.pnorm;
        if (armijo || rounding) && taken > 0.0 {
            return Ok(Some((pt, smin)));
        }
        let denom = 2.0 * (decrease + cur.pnorm * taken);
        let s_new = if denom > 0.0 { cur.pnorm * taken * taken / denom } else { 0.5 * taken };
        *step = s_new.clamp(0.1 * *step, 0.5 * *step);
    }
}
