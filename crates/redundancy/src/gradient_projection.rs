//! Gradient projection (Liégeois 1977, the paper's [25], [26]):
//! q̇ = J⁺ẋ + (I − J⁺J)(∓k∇f), descending f for the best case and ascending for the worst,
//! and configuration optimisation at a fixed task built on it: each step moves along the
//! projected gradient, is re-projected onto the task by Newton steps (task error below
//! tolerance), and is accepted by an Armijo line search whose first trial length is the
//! Barzilai–Borwein step. Joint limits saturate in the null space: a joint at a limit whose
//! projected motion points outward is frozen (its column removed from J and its entry from
//! ∇f, then projected again — the saturation of Flacco, De Luca & Khatib's SNS), so no
//! iterate ever leaves the limits and nothing is clamped after the fact.

use faultline_kinematics::{Chain, Frames};
use nalgebra::{Matrix6xX, Vector6};

use crate::criterion::{checked_gradient, Criterion};
use crate::error::{check_finite, RedundancyError, Result};
use crate::linalg::{damped_step, project_null, DampingSchedule, RowSpace};
use crate::projection::{
    limit_ratio, project_onto_task, step_within_limits, ProjectionOptions, ProjectionScratch,
};
use crate::task::Task;

/// Which extreme to seek: the best case descends f (−∇f), the worst case ascends (+∇f).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Minimise f (the paper's best case).
    Best,
    /// Maximise f (the paper's worst case).
    Worst,
}

impl Direction {
    /// +1 for Best (minimise f), −1 for Worst: the optimiser minimises sign · f.
    pub fn sign(self) -> f64 {
        match self {
            Direction::Best => 1.0,
            Direction::Worst => -1.0,
        }
    }

    /// `best` or `worst`.
    pub fn as_str(self) -> &'static str {
        match self {
            Direction::Best => "best",
            Direction::Worst => "worst",
        }
    }
}

/// Why an optimisation stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The projected gradient fell below tolerance with no joint at a limit.
    Converged,
    /// The projected gradient of the free joints fell below tolerance with at least one
    /// joint saturated at a limit (a constrained optimum).
    JointLimit,
    /// The task Jacobian's smallest singular value fell below `singular_tolerance`.
    Singular,
    /// The iteration budget ran out.
    MaxIterations,
    /// The line search could not improve f any more (step below `min_step`).
    Stalled,
}

impl StopReason {
    /// The kebab-case name used in output (`converged`, `joint-limit`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            StopReason::Converged => "converged",
            StopReason::JointLimit => "joint-limit",
            StopReason::Singular => "singular",
            StopReason::MaxIterations => "max-iterations",
            StopReason::Stalled => "stalled",
        }
    }
}

/// Settings of [`optimize`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GpOptions {
    /// Best (minimise) or worst (maximise).
    pub direction: Direction,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Absolute tolerance on the projected gradient ‖(I − J⁺J)∇f‖ (f per rad), times
    /// min(1, |f(start)|): a cost far below 1 (a millimetre arm's δ̂ ≈ 10⁻¹⁰) is not
    /// "converged" at its start.
    pub gradient_tolerance: f64,
    /// Relative tolerance on the projected gradient, times ‖∇f‖; converged below the larger.
    pub relative_gradient_tolerance: f64,
    /// Task error kept after every step (m and rad).
    pub task_tolerance: f64,
    /// First step length ‖Δq‖ (rad or m).
    pub initial_step: f64,
    /// Largest step length ‖Δq‖ (rad or m).
    pub max_step: f64,
    /// Smallest step length before `Stalled`.
    pub min_step: f64,
    /// Armijo constant c: a step must reduce sign·f by c · step · ‖projected gradient‖.
    pub armijo: f64,
    /// `Singular` when σ_min of the task Jacobian falls below this (m/rad or 1), times the
    /// chain's [`faultline_kinematics::Chain::length_scale`] in m for arms smaller than 1 m
    /// (so a millimetre arm is not called singular for being small).
    pub singular_tolerance: f64,
    /// Damping of the Newton re-projection and of J⁺ẋ.
    pub damping: DampingSchedule,
    /// Reduced-Newton steps after the first-order iterations end without a saturated joint
    /// (0: none). Each uses the criterion's Hessian (n gradient evaluations by default) and
    /// pseudo-inverts the reduced Hessian NᵀHN over its well-conditioned eigen-directions
    /// (|μ| > 1e-8 max|μ|), so it also converges onto degenerate optima such as the
    /// paper's Sec. VII, where first-order steps crawl.
    pub newton_polish: usize,
}

impl Default for GpOptions {
    fn default() -> Self {
        GpOptions {
            direction: Direction::Best,
            max_iterations: 2000,
            gradient_tolerance: 1e-10,
            relative_gradient_tolerance: 1e-8,
            task_tolerance: 1e-11,
            initial_step: 0.05,
            max_step: 0.5,
            min_step: 1e-13,
            armijo: 1e-4,
            singular_tolerance: 1e-6,
            damping: DampingSchedule::default(),
            newton_polish: 0,
        }
    }
}

impl GpOptions {
    fn check(&self) -> Result<()> {
        let positive = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(RedundancyError::InvalidOption { name, value: v, reason: "must be finite and positive" })
            }
        };
        positive("task_tolerance", self.task_tolerance)?;
        positive("initial_step", self.initial_step)?;
        positive("max_step", self.max_step)?;
        positive("min_step", self.min_step)?;
        for (name, v) in [
            ("gradient_tolerance", self.gradient_tolerance),
            ("relative_gradient_tolerance", self.relative_gradient_tolerance),
            ("armijo", self.armijo),
            ("singular_tolerance", self.singular_tolerance),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(RedundancyError::InvalidOption {
                    name,
                    value: v,
                    reason: "must be finite and non-negative",
                });
            }
        }
        Ok(())
    }
}

/// The result of [`optimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// Best or worst.
    pub direction: Direction,
    /// The start configuration (rad or m).
    pub start_q: Vec<f64>,
    /// The final configuration, inside the limits, on the task.
    pub q: Vec<f64>,
    /// f at the start (after projecting it onto the task).
    pub start_value: f64,
    /// f at the end.
    pub value: f64,
    /// Final task error ‖e‖ (m and rad).
    pub task_error: f64,
    /// Final ‖(I − J⁺J)∇f‖ over the free joints (f per rad).
    pub projected_gradient_norm: f64,
    /// First-order iterations taken (at most `max_iterations`).
    pub iterations: usize,
    /// Reduced-Newton polish steps accepted after them (0 without [`GpOptions::newton_polish`]).
    pub polish_steps: usize,
    /// Why it stopped (after the polish, if any: `Converged` when the polish met the tolerance).
    pub stop: StopReason,
    /// Joints (1..n) saturated at a limit at the end.
    pub active_limits: Vec<usize>,
}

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

/// The buffers [`optimize_with`] keeps between iterations.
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
struct Point {
    f: f64,
    pnorm: f64,
    gnorm: f64,
}

/// Evaluates f, ∇f, J and the saturated projection at ws.frames (already at q).
fn evaluate(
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
        // Barzilai–Borwein: α = ‖Δq‖² / ⟨Δq, Δ(sign·P∇f)⟩, step = α ‖P∇f‖.
        if has_previous {
            let (mut ss, mut sy) = (0.0, 0.0);
            for i in 0..n {
                let s = q[i] - previous_q[i];
                let y = -(d[i] * cur.pnorm) + previous_descent[i];
                ss += s * s;
                sy += s * y;
            }
            if sy > 0.0 {
                step = (ss / sy * cur.pnorm).clamp(options.min_step, options.max_step);
            } else {
                step = (2.0 * step).min(options.max_step);
            }
        }
        frozen_before.copy_from_slice(&ws.frozen);
        let accepted = loop {
            if step < options.min_step {
                break None;
            }
            for i in 0..n {
                ws.tmp[i] = step * d[i];
            }
            let (alpha, stopper) = limit_ratio(chain, &q, &ws.tmp);
            trial.copy_from_slice(&q);
            step_within_limits(chain, trial, &ws.tmp, alpha, stopper);
            ws.projection.frozen.copy_from_slice(frozen_before);
            if let Some(i) = stopper {
                ws.projection.frozen[i] = true;
            }
            let taken = alpha * step;
            if project_onto_task(chain, task, trial, &mut ws.frames, &mut ws.projection, popt).is_err() {
                step *= 0.25;
                continue;
            }
            let (pt, smin) = evaluate(chain, task, criterion, trial, sign, ws)?;
            let decrease = sign * (pt.f - cur.f);
            let armijo = decrease <= -options.armijo * taken * cur.pnorm;
            let rounding =
                decrease.abs() <= 8.0 * f64::EPSILON * cur.f.abs().max(1e-300) && pt.pnorm < cur.pnorm;
            if (armijo || rounding) && taken > 0.0 {
                break Some((pt, smin));
            }
            // Quadratic interpolation of sign·f along the step, kept within [0.1, 0.5] of it.
            let denom = 2.0 * (decrease + cur.pnorm * taken);
            let s_new = if denom > 0.0 { cur.pnorm * taken * taken / denom } else { 0.5 * taken };
            step = s_new.clamp(0.1 * step, 0.5 * step);
        };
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
    })
}

/// Reduced-Newton refinement at a fixed task (see [`GpOptions::newton_polish`]): with N an
/// orthonormal null-space basis of J, g_r = Nᵀ∇f, H_r = NᵀHN = Σ μ_k v_k v_kᵀ, the step is
/// Δq = −sign · N Σ_{|μ_k| > 1e-8 max|μ|} (v_k·g_r / |μ_k|) v_k, halved until sign·f does not
/// rise (beyond rounding) and stays within the limits, then re-projected onto the task. The
/// polish ends when 12 halvings find no such step, or after [`GpOptions::newton_polish`]
/// steps. Returns f and ‖N g_r‖ at the final q, and the steps accepted.
#[allow(clippy::too_many_arguments)]
fn newton_polish(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    options: &GpOptions,
    popt: &ProjectionOptions,
    ws: &mut GpScratch,
    q: &mut Vec<f64>,
    f_start: f64,
) -> Result<(f64, f64, usize)> {
    use crate::extended::task_rows;
    use crate::linalg::null_basis;
    use nalgebra::{DMatrix, DVector, SymmetricEigen};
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
