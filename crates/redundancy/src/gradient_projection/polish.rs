//! The reduced-Newton polish that may follow the first-order iterations.

use faultline_kinematics::Chain;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

use super::options::GpOptions;
use super::saturation::GpScratch;
use crate::criterion::{checked_gradient, Criterion};
use crate::error::Result;
use crate::extended::task_rows;
use crate::linalg::null_basis;
use crate::projection::{project_onto_task, ProjectionOptions};
use crate::task::Task;

/// Reduced-Newton refinement at a fixed task (see [`GpOptions::newton_polish`]): with N an
/// orthonormal null-space basis of J, g_r = Nᵀ∇f, H_r = NᵀHN = Σ μ_k v_k v_kᵀ, the step is
/// Δq = −sign · N Σ_{|μ_k| > 1e-8 max|μ|} (v_k·g_r / |μ_k|) v_k, halved until sign·f does not
/// rise (beyond rounding) and stays within the limits, then re-projected onto the task. The
/// polish ends when 12 halvings find no such step, or after [`GpOptions::newton_polish`]
/// steps. Returns f and ‖N g_r‖ at the final q, and the steps accepted.
#[allow(clippy::too_many_arguments)]
pub(super) fn newton_polish(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    options: &GpOptions,
    popt: &ProjectionOptions,
    ws: &mut GpScratch,
    q: &mut Vec<f64>,
    f_start: f64,
) -> Result<(f64, f64, usize)> {
    let n = chain.dof();
    let r = n - task.rows();
    let sign = options.direction.sign();
    let mut f = f_start;
    let mut hess = DMatrix::zeros(n, n);
    let mut steps = 0;
    for _ in 0..options.newton_polish {
        ws.frames.update(chain, q)?;
        let j = task_rows(task, &ws.frames)?;
        let nb = null_basis(&j, r);
        checked_gradient(criterion, &ws.frames, q, &mut ws.grad)?;
        let gr = nb.transpose() * DVector::from_column_slice(&ws.grad);
        criterion.hessian(chain, q, &mut hess)?;
        let hr = nb.transpose() * &hess * &nb;
        let eig = SymmetricEigen::new(hr);
        let mu_max = eig.eigenvalues.amax();
        let mut step_r = DVector::zeros(r);
        for k in 0..r {
            let mu = eig.eigenvalues[k];
            if mu.abs() > 1e-8 * mu_max {
                let v = eig.eigenvectors.column(k);
                step_r -= v * (sign * v.dot(&gr) / mu.abs());
            }
        }
        let dq = &nb * step_r;
        let mut scale = 1.0;
        let mut accepted = false;
        for _ in 0..12 {
            let mut trial: Vec<f64> = q.iter().zip(dq.iter()).map(|(a, d)| a + scale * d).collect();
            if !chain.within_limits(&trial) {
                scale *= 0.5;
                continue;
            }
            ws.projection.frozen.iter_mut().for_each(|z| *z = false);
            if project_onto_task(chain, task, &mut trial, &mut ws.frames, &mut ws.projection, popt).is_ok()
                && chain.within_limits(&trial)
            {
                let ft = criterion.value(&ws.frames, &trial);
                if ft.is_finite() && sign * (ft - f) <= 8.0 * f64::EPSILON * f.abs() {
                    *q = trial;
                    f = ft;
                    accepted = true;
                    steps += 1;
                    break;
                }
            }
            scale *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    ws.frames.update(chain, q)?;
    let j = task_rows(task, &ws.frames)?;
    let nb = null_basis(&j, r);
    let fv = checked_gradient(criterion, &ws.frames, q, &mut ws.grad)?;
    let gr = nb.transpose() * DVector::from_column_slice(&ws.grad);
    Ok((fv, gr.norm(), steps))
}
