//! Gradient projection proper: the projected gradient (I − J⁺J)∇f saturated at the joint
//! limits, the Liégeois joint rate built on it, and the scratch it writes into.

use faultline_kinematics::{Chain, Frames};
use nalgebra::{Matrix6xX, Vector6};

use super::options::GpOptions;
use crate::criterion::{checked_gradient, Criterion};
use crate::error::{check_finite, Result};
use crate::linalg::{damped_step, project_null, RowSpace};
use crate::projection::ProjectionScratch;
use crate::task::Task;

/// Per-configuration scratch of gradient projection for one chain (no allocation per step).
#[derive(Debug, Clone)]
pub struct GpScratch {
    /// Frames at the current configuration.
    pub frames: Frames,
    /// Task Jacobian, 6 × n masked.
    pub jac: Matrix6xX<f64>,
    /// Task Jacobian with frozen columns zeroed.
    pub jac_free: Matrix6xX<f64>,
    /// ∇f.
    pub grad: Vec<f64>,
    /// ∇f with frozen entries zeroed.
    pub grad_free: Vec<f64>,
    /// (I − J⁺J)∇f.
    pub projected: Vec<f64>,
    /// Joints frozen at a limit.
    pub frozen: Vec<bool>,
    /// The decomposition of JJᵀ of the full task Jacobian (no joint frozen), from the last
    /// [`saturated_projection`].
    pub row_space: RowSpace,
    /// A scratch n-vector.
    pub tmp: Vec<f64>,
    /// Scratch of the Newton projection.
    pub projection: ProjectionScratch,
    /// The optimiser's own buffers (direction, trial point, previous iterate, frozen set).
    pub optimizer: OptimizerScratch,
}

/// The buffers [`optimize_with`](crate::optimize_with) keeps between iterations.
#[derive(Debug, Clone, Default)]
pub struct OptimizerScratch {
    /// Unit descent direction.
    pub direction: Vec<f64>,
    /// The line search's trial configuration.
    pub trial: Vec<f64>,
    /// The previous iterate (for the Barzilai–Borwein step).
    pub previous_q: Vec<f64>,
    /// The previous descent vector −sign·(I − J⁺J)∇f.
    pub previous_descent: Vec<f64>,
    /// Joints frozen at the current iterate.
    pub frozen: Vec<bool>,
}

impl GpScratch {
    /// Buffers for `chain`.
    pub fn new(chain: &Chain) -> Self {
        let n = chain.dof();
        GpScratch {
            frames: Frames::new(chain),
            jac: Matrix6xX::zeros(n),
            jac_free: Matrix6xX::zeros(n),
            grad: vec![0.0; n],
            grad_free: vec![0.0; n],
            projected: vec![0.0; n],
            frozen: vec![false; n],
            row_space: RowSpace::new(&Matrix6xX::zeros(n), &Vector6::repeat(1.0)),
            tmp: vec![0.0; n],
            projection: ProjectionScratch::new(n),
            optimizer: OptimizerScratch {
                direction: vec![0.0; n],
                trial: vec![0.0; n],
                previous_q: vec![0.0; n],
                previous_descent: vec![0.0; n],
                frozen: vec![false; n],
            },
        }
    }
}

/// Whether joint i (0-based) of q sits at a limit with `d_i` pointing out of it.
fn pushes_out(chain: &Chain, q: &[f64], i: usize, d: f64) -> bool {
    match chain.joints[i].limits {
        Some(l) => (q[i] <= l.lower && d < 0.0) || (q[i] >= l.upper && d > 0.0),
        None => false,
    }
}

/// With `ws.jac` and `ws.grad` filled at q: the saturated projected gradient into
/// `ws.projected` (frozen joints zero) and `ws.frozen`, such that the motion
/// −sign·projected keeps every joint at a limit from moving outward. Returns its norm.
pub fn saturated_projection(
    chain: &Chain,
    q: &[f64],
    mask: &Vector6<f64>,
    sign: f64,
    ws: &mut GpScratch,
) -> f64 {
    let n = q.len();
    ws.frozen.iter_mut().for_each(|f| *f = false);
    loop {
        ws.jac_free.copy_from(&ws.jac);
        for i in 0..n {
            ws.grad_free[i] = if ws.frozen[i] { 0.0 } else { ws.grad[i] };
            if ws.frozen[i] {
                ws.jac_free.column_mut(i).fill(0.0);
            }
        }
        let rs = RowSpace::new(&ws.jac_free, mask);
        if !ws.frozen.iter().any(|&f| f) {
            ws.row_space = rs;
        }
        project_null(&ws.jac_free, &rs, &ws.grad_free, &mut ws.projected);
        let mut changed = false;
        for i in 0..n {
            if ws.frozen[i] {
                ws.projected[i] = 0.0;
            } else if pushes_out(chain, q, i, -sign * ws.projected[i]) {
                ws.frozen[i] = true;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    ws.projected.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The Liégeois joint rate q̇ = J⁺_λ ẋ + (I − J⁺J)(∓k∇f) at q into `rate` (rad/s or m/s
/// per joint), ẋ the task-space rate (world frame, task rows), with the null-space term
/// saturated at the joint limits. Returns f(q). Does not allocate.
#[allow(clippy::too_many_arguments)]
pub fn gradient_projection_rate(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    q: &[f64],
    xdot: &Vector6<f64>,
    k: f64,
    options: &GpOptions,
    ws: &mut GpScratch,
    rate: &mut [f64],
) -> Result<f64> {
    let mask = task.kind.mask();
    check_finite("task rate xdot", xdot.as_slice(), 6)?;
    check_finite("gain k", &[k], 1)?;
    ws.frames.update(chain, q)?;
    task.jacobian_into(&ws.frames, &mut ws.jac)?;
    let f = checked_gradient(criterion, &ws.frames, q, &mut ws.grad)?;
    let sign = options.direction.sign();
    saturated_projection(chain, q, &mask, sign, ws);
    let rs = ws.row_space;
    damped_step(&ws.jac, &rs, &xdot.component_mul(&mask), &options.damping, rate);
    for i in 0..q.len() {
        rate[i] -= sign * k * ws.projected[i];
    }
    Ok(f)
}

/// What a trial point of the line search knows.
pub(super) struct Point {
    /// f there.
    pub(super) f: f64,
    /// ‖(I − J⁺J)∇f‖ over the free joints.
    pub(super) pnorm: f64,
    /// ‖∇f‖.
    pub(super) gnorm: f64,
}

/// Evaluates f, ∇f, J and the saturated projection at ws.frames (already at q).
pub(super) fn evaluate(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    q: &[f64],
    sign: f64,
    ws: &mut GpScratch,
) -> Result<(Point, f64)> {
    task.jacobian_into(&ws.frames, &mut ws.jac)?;
    let f = checked_gradient(criterion, &ws.frames, q, &mut ws.grad)?;
    let pnorm = saturated_projection(chain, q, &task.kind.mask(), sign, ws);
    let sigma_min = ws.row_space.sigma_min();
    let gnorm = ws.grad.iter().map(|x| x * x).sum::<f64>().sqrt();
    Ok((Point { f, pnorm, gnorm }, sigma_min))
}
