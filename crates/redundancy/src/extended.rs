//! The extended Jacobian (Baillieul 1985, the paper's \[24\]), the augmented Jacobian (the
//! paper's \[22\], \[23\]) and algorithmic redundancy (the paper's Sec. VII).
//!
//! - Extended: the optimality condition h(q) = Nᵀ∇f = 0 (N a null-space basis of the task
//!   Jacobian) is appended to the task, F(q) = [e; h] = 0, and Newton steps on F track a
//!   critical point of f along a hand path. N = P [−J_a⁻¹J_b; E] for a column partition
//!   J = [J_a J_b] (J_a the m columns a column-pivoted QR picks at the first pose), smooth
//!   wherever J_a is regular; ∂h/∂q is taken by central differences of h. Where the reduced
//!   Hessian is singular so is J_e = [J; ∂h/∂q] — an algorithmic singularity, reported.
//! - Augmented: criteria values are held as extra task rows, F = [e; f_d − f(q)] = 0,
//!   J_a = [J; ∇fᵀ]; a rank drop of J_a where J keeps full rank is an artificial singularity.
//! - Algorithmic redundancy: joint rates in the null space of [J; H_f] keep the task and
//!   (to first order) the criterion at its optimum; the dimension of that null space is
//!   decided by the largest singular-value gap ([`crate::linalg::null_dimension_by_gap`]).

use faultline_kinematics::{Chain, Frames};
use nalgebra::{DMatrix, DVector, Matrix6xX};

use crate::criterion::{checked_gradient, Criterion};
use crate::error::{check_finite, RedundancyError, Result};
use crate::linalg::{null_basis, null_dimension_by_gap, singular_values};
use crate::optimum::{Optimum, StopReason};
use crate::task::Task;

/// The m task rows of J as a dense m × n matrix.
pub fn task_rows(task: &Task, frames: &Frames) -> Result<DMatrix<f64>> {
    let n = frames.dof();
    let mut jac = Matrix6xX::zeros(n);
    task.jacobian_into(frames, &mut jac)?;
    let mask = task.kind.mask();
    let rows: Vec<usize> = (0..6).filter(|&r| mask[r] != 0.0).collect();
    Ok(DMatrix::from_fn(rows.len(), n, |r, c| jac[(rows[r], c)]))
}

/// The task error restricted to the m task rows.
pub fn task_residual(task: &Task, frames: &Frames) -> DVector<f64> {
    let e = task.error(frames);
    let mask = task.kind.mask();
    DVector::from_iterator(task.rows(), (0..6).filter(|&r| mask[r] != 0.0).map(|r| e[r]))
}

/// A column partition of the task Jacobian: `dependent` (m columns with J_a regular) and
/// `free` (the r = n − m redundant ones), both 0-based.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Partition {
    /// Columns of J_a.
    pub dependent: Vec<usize>,
    /// Columns of J_b (one per degree of redundancy).
    pub free: Vec<usize>,
}

impl Partition {
    /// The partition a column-pivoted QR of J (m × n) picks: its first m pivots are J_a.
    pub fn choose(j: &DMatrix<f64>) -> Self {
        let (m, n) = j.shape();
        let qr = j.clone().col_piv_qr();
        let mut perm: Vec<usize> = (0..n).collect();
        let mut row = DMatrix::from_fn(1, n, |_, c| c as f64);
        qr.p().permute_columns(&mut row);
        for (k, p) in perm.iter_mut().enumerate() {
            *p = row[(0, k)] as usize;
        }
        let mut dependent: Vec<usize> = perm[..m.min(n)].to_vec();
        let mut free: Vec<usize> = perm[m.min(n)..].to_vec();
        dependent.sort_unstable();
        free.sort_unstable();
        Partition { dependent, free }
    }

    /// N = P [−J_a⁻¹ J_b; E] (n × r), or None where J_a is singular.
    pub fn null_basis(&self, j: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let n = j.ncols();
        let ja = j.select_columns(&self.dependent);
        let jb = j.select_columns(&self.free);
        let x = ja.lu().solve(&jb)?;
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
        let mut nb = DMatrix::zeros(n, self.free.len());
        for (c, &fc) in self.free.iter().enumerate() {
            nb[(fc, c)] = 1.0;
            for (r, &dr) in self.dependent.iter().enumerate() {
                nb[(dr, c)] = -x[(r, c)];
            }
        }
        Some(nb)
    }
}

/// The optimality residual h(q) = Nᵀ∇f (r entries) of `criterion` on `task` at q.
pub fn optimality_residual(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    partition: &Partition,
    q: &[f64],
) -> Result<DVector<f64>> {
    let frames = Frames::at(chain, q)?;
    let j = task_rows(task, &frames)?;
    let nb = partition.null_basis(&j).ok_or(RedundancyError::Singular {
        what: "partition block J_a of the task Jacobian",
        sigma_min: 0.0,
    })?;
    let mut g = vec![0.0; chain.dof()];
    checked_gradient(criterion, &frames, q, &mut g)?;
    Ok(nb.transpose() * DVector::from_vec(g))
}

/// The extended Jacobian J_e = [J; ∂h/∂q] ((m + r) × n = n × n) at q, ∂h/∂q by central
/// differences (step ε_mach^{1/3}).
pub fn extended_jacobian(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    partition: &Partition,
    q: &[f64],
) -> Result<DMatrix<f64>> {
    let n = chain.dof();
    let m = task.rows();
    let frames = Frames::at(chain, q)?;
    let j = task_rows(task, &frames)?;
    let mut je = DMatrix::zeros(n, n);
    je.view_mut((0, 0), (m, n)).copy_from(&j);
    let mut x = q.to_vec();
    for c in 0..n {
        let h = f64::EPSILON.cbrt() * q[c].abs().max(1.0);
        x[c] = q[c] + h;
        let hp = optimality_residual(chain, task, criterion, partition, &x)?;
        x[c] = q[c] - h;
        let hm = optimality_residual(chain, task, criterion, partition, &x)?;
        x[c] = q[c];
        for r in 0..n - m {
            je[(m + r, c)] = (hp[r] - hm[r]) / (2.0 * h);
        }
    }
    Ok(je)
}

/// What one Newton solve of an extended or augmented system reached.
#[derive(Debug, Clone, PartialEq)]
pub enum NewtonOutcome {
    /// ‖F‖ below tolerance.
    Solved {
        /// Newton steps.
        iterations: usize,
    },
    /// The extended Jacobian lost rank (reduced Hessian singular): an algorithmic singularity.
    AlgorithmicSingularity {
        /// σ_min / σ_max of J_e.
        relative_sigma_min: f64,
    },
    /// The augmented Jacobian lost rank while J did not: an artificial singularity.
    ArtificialSingularity {
        /// σ_min / σ_max of the augmented Jacobian.
        relative_sigma_min: f64,
    },
    /// The task Jacobian itself lost rank (kinematic singularity).
    KinematicSingularity {
        /// σ_min of J.
        sigma_min: f64,
    },
    /// A Newton step would leave the joint limits (the joint is 1..n).
    JointLimit {
        /// The joint.
        joint: usize,
    },
    /// No convergence within the budget.
    NotConverged {
        /// ‖F‖ at the end.
        residual: f64,
    },
}

/// Settings of the Newton solves of [`solve_extended`] and [`solve_augmented`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Tolerance on ‖F‖ (task rows m/rad, criterion rows in f's units).
    pub tolerance: f64,
    /// Newton budget per solve.
    pub max_iterations: usize,
    /// σ_min/σ_max of the extended/augmented Jacobian below which it counts as singular.
    pub singular_ratio: f64,
    /// σ_min of J below which the task itself is singular.
    pub kinematic_singular: f64,
    /// Largest Newton step (∞-norm, rad or m).
    pub max_step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            tolerance: 1e-10,
            max_iterations: 40,
            singular_ratio: 1e-8,
            kinematic_singular: 1e-6,
            max_step: 0.3,
        }
    }
}

fn ratio(s: &DVector<f64>) -> f64 {
    if s.is_empty() || s[0] == 0.0 {
        0.0
    } else {
        s[s.len() - 1] / s[0]
    }
}

fn inside_or_joint(chain: &Chain, q: &[f64]) -> Option<usize> {
    chain.joints.iter().zip(q).position(|(j, &v)| j.limits.is_some_and(|l| !l.contains(v))).map(|i| i + 1)
}

/// Newton on the extended system F = [e; Nᵀ∇f] = 0 from q (in place): a critical point
/// of f on the self-motion of `task` near q.
pub fn solve_extended(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    partition: &Partition,
    q: &mut [f64],
    options: &NewtonOptions,
) -> Result<NewtonOutcome> {
    check_finite("q", q, chain.dof())?;
    task.redundancy(chain)?;
    let m = task.rows();
    for it in 0..=options.max_iterations {
        let frames = Frames::at(chain, q)?;
        let e = task_residual(task, &frames);
        let h = optimality_residual(chain, task, criterion, partition, q)?;
        let res = (e.norm_squared() + h.norm_squared()).sqrt();
        if res <= options.tolerance {
            return Ok(NewtonOutcome::Solved { iterations: it });
        }
        if it == options.max_iterations {
            return Ok(NewtonOutcome::NotConverged { residual: res });
        }
        let j = task_rows(task, &frames)?;
        let sj = singular_values(&j);
        if sj[sj.len() - 1] < options.kinematic_singular {
            return Ok(NewtonOutcome::KinematicSingularity { sigma_min: sj[sj.len() - 1] });
        }
        let je = extended_jacobian(chain, task, criterion, partition, q)?;
        let se = singular_values(&je);
        if ratio(&se) < options.singular_ratio {
            return Ok(NewtonOutcome::AlgorithmicSingularity { relative_sigma_min: ratio(&se) });
        }
        let mut rhs = DVector::zeros(chain.dof());
        rhs.rows_mut(0, m).copy_from(&e);
        rhs.rows_mut(m, chain.dof() - m).copy_from(&(-&h));
        let Some(dq) = je.lu().solve(&rhs) else {
            return Ok(NewtonOutcome::AlgorithmicSingularity { relative_sigma_min: 0.0 });
        };
        let big = dq.amax();
        let s = if big > options.max_step { options.max_step / big } else { 1.0 };
        let trial: Vec<f64> = q.iter().zip(dq.iter()).map(|(a, d)| a + s * d).collect();
        if let Some(joint) = inside_or_joint(chain, &trial) {
            return Ok(NewtonOutcome::JointLimit { joint });
        }
        q.copy_from_slice(&trial);
    }
    unreachable!("the loop returns at it == max_iterations")
}

/// Newton on the augmented system F = [e; f_d − f(q)] = 0 from q (in place), holding each
/// `criteria[j]` at `desired[j]`; the minimum-norm step when rows < n.
pub fn solve_augmented(
    chain: &Chain,
    task: &Task,
    criteria: &[&dyn Criterion],
    desired: &[f64],
    q: &mut [f64],
    options: &NewtonOptions,
) -> Result<NewtonOutcome> {
    let n = chain.dof();
    check_finite("q", q, n)?;
    check_finite("desired criterion values", desired, criteria.len())?;
    let m = task.rows();
    let rows = m + criteria.len();
    if rows > n {
        return Err(RedundancyError::NoRedundancy { dof: n, rows, extra: " (task rows plus held criteria)" });
    }
    let mut g = vec![0.0; n];
    for it in 0..=options.max_iterations {
        let frames = Frames::at(chain, q)?;
        let j = task_rows(task, &frames)?;
        let mut ja = DMatrix::zeros(rows, n);
        ja.view_mut((0, 0), (m, n)).copy_from(&j);
        let mut rhs = DVector::zeros(rows);
        rhs.rows_mut(0, m).copy_from(&task_residual(task, &frames));
        for (k, c) in criteria.iter().enumerate() {
            let f = checked_gradient(*c, &frames, q, &mut g)?;
            rhs[m + k] = desired[k] - f;
            for i in 0..n {
                ja[(m + k, i)] = g[i];
            }
        }
        let res = rhs.norm();
        if res <= options.tolerance {
            return Ok(NewtonOutcome::Solved { iterations: it });
        }
        if it == options.max_iterations {
            return Ok(NewtonOutcome::NotConverged { residual: res });
        }
        let sj = singular_values(&j);
        if sj[sj.len() - 1] < options.kinematic_singular {
            return Ok(NewtonOutcome::KinematicSingularity { sigma_min: sj[sj.len() - 1] });
        }
        let sa = singular_values(&ja);
        if ratio(&sa) < options.singular_ratio {
            return Ok(NewtonOutcome::ArtificialSingularity { relative_sigma_min: ratio(&sa) });
        }
        // Minimum-norm Newton step Δq = J_aᵀ (J_a J_aᵀ)⁻¹ F.
        let a = &ja * ja.transpose();
        let Some(y) = a.cholesky().map(|c| c.solve(&rhs)) else {
            return Ok(NewtonOutcome::ArtificialSingularity { relative_sigma_min: 0.0 });
        };
        let dq = ja.transpose() * y;
        let big = dq.amax();
        let s = if big > options.max_step { options.max_step / big } else { 1.0 };
        let trial: Vec<f64> = q.iter().zip(dq.iter()).map(|(a, d)| a + s * d).collect();
        if let Some(joint) = inside_or_joint(chain, &trial) {
            return Ok(NewtonOutcome::JointLimit { joint });
        }
        q.copy_from_slice(&trial);
    }
    unreachable!("the loop returns at it == max_iterations")
}

/// The null space of [J; H_f] at q (the paper's Sec. VII, Fig. 9).
#[derive(Debug, Clone, PartialEq)]
pub struct AlgorithmicRedundancy {
    /// Its dimension (by the singular-value gap).
    pub dimension: usize,
    /// An orthonormal basis, n × dimension (joint rates, rad/s or m/s per unit).
    pub basis: DMatrix<f64>,
    /// Singular values of the stacked matrix [J; c·H] (descending), c = σ_max(J)/σ_max(H)
    /// so both blocks weigh alike (the null space does not depend on c ≠ 0).
    pub singular_values: DVector<f64>,
}

/// The null space of [J; H_f] at q: joint rates that keep the task and, to first order,
/// ∇f (so an optimum stays one). Its dimension comes from the largest singular-value gap
/// of at least `min_gap` (1e4 is a good default; see [`null_dimension_by_gap`]).
pub fn algorithmic_null_space(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    q: &[f64],
    min_gap: f64,
) -> Result<AlgorithmicRedundancy> {
    let n = chain.dof();
    check_finite("q", q, n)?;
    let m = task.rows();
    let frames = Frames::at(chain, q)?;
    let j = task_rows(task, &frames)?;
    let mut h = DMatrix::zeros(n, n);
    criterion.hessian(chain, q, &mut h)?;
    let sj = singular_values(&j);
    let sh = singular_values(&h);
    let c = if sh[0] > 0.0 { sj[0] / sh[0] } else { 1.0 };
    let mut stacked = DMatrix::zeros(m + n, n);
    stacked.view_mut((0, 0), (m, n)).copy_from(&j);
    stacked.view_mut((m, 0), (n, n)).copy_from(&(h * c));
    let s = singular_values(&stacked);
    let dimension = null_dimension_by_gap(s.as_slice(), n, min_gap);
    let basis = null_basis(&stacked, dimension);
    Ok(AlgorithmicRedundancy { dimension, basis, singular_values: s })
}

impl NewtonOutcome {
    /// A short lower-case name for output (`solved`, `algorithmic-singularity`, …).
    pub fn as_str(&self) -> &'static str {
        match self {
            NewtonOutcome::Solved { .. } => "solved",
            NewtonOutcome::AlgorithmicSingularity { .. } => "algorithmic-singularity",
            NewtonOutcome::ArtificialSingularity { .. } => "artificial-singularity",
            NewtonOutcome::KinematicSingularity { .. } => "kinematic-singularity",
            NewtonOutcome::JointLimit { .. } => "joint-limit",
            NewtonOutcome::NotConverged { .. } => "not-converged",
        }
    }
}

/// ‖(I − J⁺J)∇f‖ at q: what is left of the criterion's gradient in the self-motion
/// directions of the task (zero at a constrained critical point; f's units per rad or m).
pub fn projected_gradient_norm(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    q: &[f64],
) -> Result<f64> {
    let frames = Frames::at(chain, q)?;
    let mut g = vec![0.0; chain.dof()];
    checked_gradient(criterion, &frames, q, &mut g)?;
    let j = task_rows(task, &frames)?;
    let g = DVector::from_vec(g);
    // pseudo_inverse fails only for a negative threshold; 1e-12 is not.
    let pinv = j.clone().pseudo_inverse(1e-12).map_err(|_| RedundancyError::Singular {
        what: "task Jacobian (no pseudo-inverse)",
        sigma_min: 0.0,
    })?;
    Ok((&g - pinv * (&j * &g)).norm())
}

/// Gradient projection's optimum after the extended-Jacobian polish ([`polish_extended`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Polished {
    /// The configuration (rad or m).
    pub q: Vec<f64>,
    /// f there.
    pub value: f64,
    /// Gradient-projection steps plus the Newton steps kept.
    pub iterations: usize,
    /// Why it stopped (`Converged` when Newton's critical point was kept).
    pub stop: StopReason,
    /// ‖(I − J⁺J)∇f‖ at q.
    pub projected_gradient_norm: f64,
    /// `solved`, another [`NewtonOutcome::as_str`], or `skipped` (the optimum sat at a joint
    /// limit or a singularity, where the extended Jacobian does not apply).
    pub outcome: &'static str,
}

/// Polishes a gradient-projection optimum `opt` with the extended Jacobian (Baillieul):
/// Newton on [task; (I − J⁺J)∇f] from `opt.q` with the partition chosen there. The
/// critical point it finds is kept only if it is not on the wrong side of `opt` for its
/// direction (a saddle or the opposite extremum); otherwise `opt` stands and `outcome`
/// says why. Skipped when `opt` ended at a joint limit or a singularity.
pub fn polish_extended(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    opt: &Optimum,
    newton: &NewtonOptions,
) -> Result<Polished> {
    let mut out = Polished {
        q: opt.q.clone(),
        value: opt.value,
        iterations: opt.iterations,
        stop: opt.stop,
        projected_gradient_norm: opt.projected_gradient_norm,
        outcome: "skipped",
    };
    if !opt.active_limits.is_empty() || opt.stop == StopReason::Singular {
        return Ok(out);
    }
    let frames = Frames::at(chain, &opt.q)?;
    let partition = Partition::choose(&task_rows(task, &frames)?);
    let mut trial = opt.q.clone();
    let outcome = solve_extended(chain, task, criterion, &partition, &mut trial, newton)?;
    out.outcome = outcome.as_str();
    if let NewtonOutcome::Solved { iterations } = outcome {
        let f = criterion.value(&Frames::at(chain, &trial)?, &trial);
        if !f.is_finite() {
            return Err(RedundancyError::NonFiniteCriterion {
                name: criterion.name().into(),
                what: "value",
                value: f,
            });
        }
        let worse = opt.direction.sign() * (f - opt.value) > 1e-9 * opt.value.abs().max(f64::MIN_POSITIVE);
        if !worse {
            out.projected_gradient_norm = projected_gradient_norm(chain, task, criterion, &trial)?;
            out.q = trial;
            out.value = f;
            out.iterations += iterations;
            out.stop = StopReason::Converged;
        }
    }
    Ok(out)
}
