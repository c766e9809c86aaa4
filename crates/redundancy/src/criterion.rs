//! Criteria: a scalar f(q) of the configuration with its gradient ∇f (and a Hessian where
//! a method needs one) — what the self-motion minimises (best case) or maximises (worst
//! case). The failure-cost criteria (Σ_i w_i δ̂_i, o_i(Ω_K), …) implement this trait in a
//! crate above; this module holds the joint-limit criterion, manipulability and closures.

use faultline_kinematics::{Chain, Frames, JointKind};
use nalgebra::{DMatrix, Matrix6, Vector3, Vector6};

use crate::error::{check_finite, RedundancyError, Result};
use crate::linalg::RowSpace;
use crate::task::TaskKind;

/// A scalar criterion f(q) with its gradient. `frames` are the chain's frames at `q`
/// (so that criteria that need positions or axes do not recompute them).
pub trait Criterion {
    /// A short name for messages and output.
    fn name(&self) -> &str;

    /// f(q), in the criterion's own unit.
    fn value(&self, frames: &Frames, q: &[f64]) -> f64;

    /// f(q), with ∇f (∂f/∂q_i per rad or m, `grad[i-1]` for joint i) written into `grad`.
    fn gradient(&self, frames: &Frames, q: &[f64], grad: &mut [f64]) -> f64;

    /// The Hessian-vector product H(q) v into `out`. Default: the central difference of
    /// the analytic gradient along v, (∇f(q + hv̂) − ∇f(q − hv̂)) ‖v‖ / 2h with
    /// h = ε_mach^{1/3} max(1, ‖q‖∞) (truncation and rounding errors balanced, ~1e-10 relative).
    fn hessian_vector(&self, chain: &Chain, q: &[f64], v: &[f64], out: &mut [f64]) -> Result<()> {
        let n = chain.dof();
        check_finite("q", q, n)?;
        check_finite("v", v, n)?;
        let vn = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if vn == 0.0 {
            out.iter_mut().for_each(|o| *o = 0.0);
            return Ok(());
        }
        let h = f64::EPSILON.cbrt() * q.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        let mut frames = Frames::new(chain);
        let mut qp = q.to_vec();
        let mut gp = vec![0.0; n];
        let mut gm = vec![0.0; n];
        for (s, g) in [(h, &mut gp), (-h, &mut gm)] {
            for i in 0..n {
                qp[i] = q[i] + s * v[i] / vn;
            }
            frames.update(chain, &qp)?;
            self.gradient(&frames, &qp, g);
        }
        for i in 0..n {
            out[i] = (gp[i] - gm[i]) * vn / (2.0 * h);
        }
        Ok(())
    }

    /// The Hessian H(q) (n × n, symmetrised) into `hess`. Default: one
    /// [`Criterion::hessian_vector`] per unit vector.
    fn hessian(&self, chain: &Chain, q: &[f64], hess: &mut DMatrix<f64>) -> Result<()> {
        let n = chain.dof();
        if hess.nrows() != n || hess.ncols() != n {
            return Err(RedundancyError::WrongLength { what: "Hessian", expected: n, got: hess.nrows() });
        }
        let mut e = vec![0.0; n];
        let mut col = vec![0.0; n];
        for j in 0..n {
            e[j] = 1.0;
            self.hessian_vector(chain, q, &e, &mut col)?;
            e[j] = 0.0;
            for i in 0..n {
                hess[(i, j)] = col[i];
            }
        }
        let t = hess.transpose();
        *hess += t;
        *hess *= 0.5;
        Ok(())
    }
}

/// The joint-limit criterion f = Σ_i ((q_i − mid_i)/range_i)² over the joints with limits
/// (mid = (lower + upper)/2, range = upper − lower); dimensionless, 0 at the middle of
/// every range, 1/4 per joint at a limit. Minimising it keeps away from the limits.
#[derive(Debug, Clone, PartialEq)]
pub struct JointLimitCriterion {
    /// Middle of each joint's range (0 for a joint without limits).
    pub mid: Vec<f64>,
    /// 1/range² of each joint (0 for a joint without limits or a zero range).
    pub inv_range2: Vec<f64>,
}

impl JointLimitCriterion {
    /// The criterion of `chain`'s limits; [`RedundancyError::ConstantCriterion`] when no
    /// joint has a non-empty range.
    pub fn new(chain: &Chain) -> Result<Self> {
        let mut mid = Vec::with_capacity(chain.dof());
        let mut inv_range2 = Vec::with_capacity(chain.dof());
        for j in &chain.joints {
            match j.limits {
                Some(l) if l.upper > l.lower => {
                    mid.push(0.5 * (l.lower + l.upper));
                    inv_range2.push(1.0 / ((l.upper - l.lower) * (l.upper - l.lower)));
                }
                _ => {
                    mid.push(0.0);
                    inv_range2.push(0.0);
                }
            }
        }
        if inv_range2.iter().all(|&w| w == 0.0) {
            return Err(RedundancyError::ConstantCriterion {
                name: "joint-limits".into(),
                reason: "no joint has a non-empty range of limits".into(),
            });
        }
        Ok(JointLimitCriterion { mid, inv_range2 })
    }
}

impl Criterion for JointLimitCriterion {
    fn name(&self) -> &str {
        "joint-limits"
    }

    fn value(&self, _frames: &Frames, q: &[f64]) -> f64 {
        q.iter().zip(&self.mid).zip(&self.inv_range2).map(|((&x, &m), &w)| w * (x - m) * (x - m)).sum()
    }

    fn gradient(&self, _frames: &Frames, q: &[f64], grad: &mut [f64]) -> f64 {
        let mut f = 0.0;
        for i in 0..q.len() {
            let d = q[i] - self.mid[i];
            f += self.inv_range2[i] * d * d;
            grad[i] = 2.0 * self.inv_range2[i] * d;
        }
        f
    }

    fn hessian_vector(&self, _chain: &Chain, _q: &[f64], v: &[f64], out: &mut [f64]) -> Result<()> {
        for i in 0..v.len() {
            out[i] = 2.0 * self.inv_range2[i] * v[i];
        }
        Ok(())
    }
}

/// Yoshikawa's manipulability w = √det(J Jᵀ) of the task rows of the tool Jacobian (units
/// of J to the power m). Its gradient is analytic: ∂w/∂q_k = w tr((JJᵀ)⁻¹ (∂J/∂q_k) Jᵀ)
/// with ∂J/∂q_k from the screw derivatives of the geometric Jacobian's columns
/// (∂z_j/∂q_k = z_k × z_j for revolute k < j, ∂p/∂q_k = z_k × (p − o_k)). At an exact
/// singularity (w = 0) the gradient is reported as zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Manipulability {
    /// The task whose rows J keeps.
    pub task: TaskKind,
}

impl Manipulability {
    /// Manipulability of the rows of `task`.
    pub fn new(task: TaskKind) -> Self {
        Manipulability { task }
    }

    fn jacobian_column(frames: &Frames, j: usize, p: &Vector3<f64>, mask: &Vector6<f64>) -> Vector6<f64> {
        let ax = &frames.axes()[j];
        let z = ax.direction.into_inner();
        let c = match frames.kinds()[j] {
            JointKind::Revolute => {
                let l = z.cross(&(p - ax.point.coords));
                Vector6::new(l.x, l.y, l.z, z.x, z.y, z.z)
            }
            JointKind::Prismatic => Vector6::new(z.x, z.y, z.z, 0.0, 0.0, 0.0),
        };
        c.component_mul(mask)
    }

    /// ∂(column j of J)/∂q_k (before masking).
    fn column_derivative(frames: &Frames, j: usize, k: usize, p: &Vector3<f64>) -> Vector6<f64> {
        let zk = frames.axes()[k].direction.into_inner();
        let ok = frames.axes()[k].point.coords;
        let zj = frames.axes()[j].direction.into_inner();
        let oj = frames.axes()[j].point.coords;
        let six = |l: Vector3<f64>, a: Vector3<f64>| Vector6::new(l.x, l.y, l.z, a.x, a.y, a.z);
        let zero = Vector3::zeros();
        match (frames.kinds()[k], frames.kinds()[j]) {
            (JointKind::Revolute, JointKind::Revolute) => {
                if j > k {
                    let dz = zk.cross(&zj);
                    six(dz.cross(&(p - oj)) + zj.cross(&zk.cross(&(p - oj))), dz)
                } else {
                    six(zj.cross(&zk.cross(&(p - ok))), zero)
                }
            }
            (JointKind::Revolute, JointKind::Prismatic) => {
                if j > k {
                    six(zk.cross(&zj), zero)
                } else {
                    six(zero, zero)
                }
            }
            (JointKind::Prismatic, JointKind::Revolute) => {
                if j > k {
                    six(zero, zero)
                } else {
                    six(zj.cross(&zk), zero)
                }
            }
            (JointKind::Prismatic, JointKind::Prismatic) => six(zero, zero),
        }
    }

    /// The decomposition of the Gram matrix JJᵀ of the masked tool Jacobian (no allocation).
    fn row_space(&self, frames: &Frames) -> RowSpace {
        let p = frames.tool_pose().translation.vector;
        let mask = self.task.mask();
        let mut a = Matrix6::zeros();
        for j in 0..frames.dof() {
            let c = Self::jacobian_column(frames, j, &p, &mask);
            a.ger(1.0, &c, &c, 1.0);
        }
        RowSpace::from_gram(a, &mask)
    }
}

impl Criterion for Manipulability {
    fn name(&self) -> &str {
        "manipulability"
    }

    fn value(&self, frames: &Frames, _q: &[f64]) -> f64 {
        let rs = self.row_space(frames);
        (0..rs.rows).map(|k| rs.sigma2[k]).product::<f64>().sqrt()
    }

    fn gradient(&self, frames: &Frames, _q: &[f64], grad: &mut [f64]) -> f64 {
        let n = frames.dof();
        let rs = self.row_space(frames);
        let w = (0..rs.rows).map(|k| rs.sigma2[k]).product::<f64>().sqrt();
        grad.iter_mut().for_each(|g| *g = 0.0);
        if w.is_nan() || w <= 1e-300 {
            return w;
        }
        let p = frames.tool_pose().translation.vector;
        let mask = self.task.mask();
        // ∂w/∂q_k = w Σ_j B_j · ∂J_j/∂q_k with B_j = (JJᵀ)⁻¹ J_j; O(n²), no allocation.
        for j in 0..n {
            let b = rs.solve(&Self::jacobian_column(frames, j, &p, &mask), 0.0, 0.0);
            for k in 0..n {
                grad[k] += w * b.dot(&Self::column_derivative(frames, j, k, &p).component_mul(&mask));
            }
        }
        w
    }
}

/// The boxed closure of a [`ClosureCriterion`]'s value.
pub type ValueFn = Box<dyn Fn(&[f64]) -> f64 + Send + Sync>;
/// The boxed closure of a [`ClosureCriterion`]'s gradient: writes ∇f, returns f.
pub type GradientFn = Box<dyn Fn(&[f64], &mut [f64]) -> f64 + Send + Sync>;

/// A criterion given by closures over q (for tests and users): f(q) and optionally ∇f;
/// without one, ∇f is the central difference with step ε_mach^{1/3} max(1, |q_i|).
pub struct ClosureCriterion {
    name: String,
    value: ValueFn,
    gradient: Option<GradientFn>,
}

impl ClosureCriterion {
    /// A criterion with value `f` and a finite-difference gradient.
    pub fn new(name: impl Into<String>, f: impl Fn(&[f64]) -> f64 + Send + Sync + 'static) -> Self {
        ClosureCriterion { name: name.into(), value: Box::new(f), gradient: None }
    }

    /// The same criterion with an analytic gradient `g` (writes ∇f into its slice, returns f).
    pub fn with_gradient(mut self, g: impl Fn(&[f64], &mut [f64]) -> f64 + Send + Sync + 'static) -> Self {
        self.gradient = Some(Box::new(g));
        self
    }
}

impl std::fmt::Debug for ClosureCriterion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClosureCriterion").field("name", &self.name).finish_non_exhaustive()
    }
}

impl Criterion for ClosureCriterion {
    fn name(&self) -> &str {
        &self.name
    }

    fn value(&self, _frames: &Frames, q: &[f64]) -> f64 {
        (self.value)(q)
    }

    fn gradient(&self, _frames: &Frames, q: &[f64], grad: &mut [f64]) -> f64 {
        if let Some(g) = &self.gradient {
            return g(q, grad);
        }
        let mut x = q.to_vec();
        for i in 0..q.len() {
            let h = f64::EPSILON.cbrt() * q[i].abs().max(1.0);
            x[i] = q[i] + h;
            let fp = (self.value)(&x);
            x[i] = q[i] - h;
            let fm = (self.value)(&x);
            x[i] = q[i];
            grad[i] = (fp - fm) / (2.0 * h);
        }
        (self.value)(q)
    }
}

/// Evaluates f and ∇f, checking both are finite ([`RedundancyError::NonFiniteCriterion`]).
pub fn checked_gradient(c: &dyn Criterion, frames: &Frames, q: &[f64], grad: &mut [f64]) -> Result<f64> {
    let f = c.gradient(frames, q, grad);
    if !f.is_finite() {
        return Err(RedundancyError::NonFiniteCriterion { name: c.name().into(), what: "value", value: f });
    }
    if let Some(&g) = grad.iter().find(|g| !g.is_finite()) {
        return Err(RedundancyError::NonFiniteCriterion {
            name: c.name().into(),
            what: "gradient",
            value: g,
        });
    }
    Ok(f)
}
