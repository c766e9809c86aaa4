//! Tracing the loop through a configuration by predictor–corrector continuation: the
//! cofactor null vector of J as the consistently oriented tangent, then Newton back onto
//! the task.

use faultline_kinematics::{Chain, Frames, JointKind};
use nalgebra::Matrix6xX;

use super::limits::nearest_equivalent;
use super::loops::SelfMotionLoop;
use crate::error::{check_finite, RedundancyError, Result};
use crate::linalg::{cofactor_null_vector, jt_times, RowSpace, RANK_CUTOFF2};
use crate::task::Task;

/// Settings of the predictor–corrector trace.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceOptions {
    /// First predictor step (joint-space arc length, rad/m).
    pub initial_step: f64,
    /// Largest predictor step.
    pub max_step: f64,
    /// Smallest predictor step before [`RedundancyError::TraceFailed`].
    pub min_step: f64,
    /// Step budget before giving up on closing (the loop is returned open).
    pub max_steps: usize,
    /// Task error the corrector reaches (m and rad; raised to the chain's
    /// [`faultline_kinematics::Chain::position_resolution`] for very large arms).
    pub tolerance: f64,
    /// Newton steps allowed per corrector.
    pub max_corrector_iterations: usize,
    /// Largest angle between successive tangents (rad); a larger turn halves the step.
    pub max_turn: f64,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions {
            initial_step: 0.01,
            max_step: 0.05,
            min_step: 1e-9,
            max_steps: 200_000,
            tolerance: 1e-12,
            max_corrector_iterations: 12,
            max_turn: 0.15,
        }
    }
}

/// Per-configuration scratch of the trace.
pub(super) struct Tracer<'a> {
    pub(super) chain: &'a Chain,
    pub(super) task: &'a Task,
    pub(super) frames: Frames,
    pub(super) jac: Matrix6xX<f64>,
    pub(super) dq: Vec<f64>,
    pub(super) opts: TraceOptions,
}

impl<'a> Tracer<'a> {
    pub(super) fn new(chain: &'a Chain, task: &'a Task, mut opts: TraceOptions) -> Result<Self> {
        // never below what f64 resolves at this arm's size, once for every corrector step
        opts.tolerance = opts.tolerance.max(chain.position_resolution());
        let (n, m) = (chain.dof(), task.rows());
        if n != m + 1 {
            return Err(RedundancyError::NoRedundancy {
                dof: n,
                rows: m,
                extra: ", exactly one degree of redundancy",
            });
        }
        Ok(Tracer {
            chain,
            task,
            frames: Frames::new(chain),
            jac: Matrix6xX::zeros(n),
            dq: vec![0.0; n],
            opts,
        })
    }

    /// Newton (minimum-norm, undamped) back onto the task; Ok(iterations) or Err(()).
    pub(super) fn correct(&mut self, q: &mut [f64]) -> Result<std::result::Result<usize, ()>> {
        let mask = self.task.kind.mask();
        self.frames.update(self.chain, q)?;
        let mut e = self.task.error(&self.frames);
        let mut prev = f64::INFINITY;
        for it in 0..=self.opts.max_corrector_iterations {
            let en = e.norm();
            if en <= self.opts.tolerance {
                return Ok(Ok(it));
            }
            if !en.is_finite() || (it > 1 && en > 0.5 * prev) || it == self.opts.max_corrector_iterations {
                return Ok(Err(()));
            }
            prev = en;
            self.task.jacobian_into(&self.frames, &mut self.jac)?;
            let rs = RowSpace::new(&self.jac, &mask);
            let y = rs.solve(&e, 0.0, RANK_CUTOFF2 * rs.sigma2[rs.rows - 1]);
            jt_times(&self.jac, &y, &mut self.dq);
            for i in 0..q.len() {
                q[i] += self.dq[i];
            }
            self.frames.update(self.chain, q)?;
            e = self.task.error(&self.frames);
        }
        Ok(Err(()))
    }

    /// The unit tangent at q (frames must be at q), oriented along `reference` if given.
    pub(super) fn tangent(&mut self, q: &[f64], reference: Option<&[f64]>, out: &mut [f64]) -> Result<f64> {
        self.frames.update(self.chain, q)?;
        self.task.jacobian_into(&self.frames, &mut self.jac)?;
        cofactor_null_vector(&self.jac, &self.task.kind.mask(), out);
        let norm = out.iter().map(|x| x * x).sum::<f64>().sqrt();
        if !norm.is_finite() || norm <= 0.0 {
            return Ok(0.0);
        }
        let mut s = 1.0 / norm;
        if let Some(r) = reference {
            if out.iter().zip(r).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
                s = -s;
            }
        }
        out.iter_mut().for_each(|x| *x *= s);
        Ok(norm)
    }

    /// The chart point Π(q_a + τ(q_b − q_a)) on the manifold.
    pub(super) fn chart(&mut self, a: &[f64], b: &[f64], tau: f64) -> Result<Option<Vec<f64>>> {
        let mut q: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + tau * (y - x)).collect();
        Ok(self.correct(&mut q)?.ok().map(|_| q))
    }
}

/// The Euclidean distance of two configurations.
pub(super) fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

/// a · b.
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Traces the self-motion loop of `task` through `start` (projected onto the task first)
/// until it closes (or `max_steps` run out: returned with `closed = false`). Needs
/// n = m + 1; errors at a singular start or when the step shrinks below `min_step`.
pub fn trace_loop(
    chain: &Chain,
    task: &Task,
    start: &[f64],
    options: &TraceOptions,
) -> Result<SelfMotionLoop> {
    check_finite("start q", start, chain.dof())?;
    let mut tr = Tracer::new(chain, task, *options)?;
    let n = chain.dof();
    let kinds: Vec<JointKind> = chain.joints.iter().map(|j| j.kind).collect();
    let mut q0 = start.to_vec();
    if tr.correct(&mut q0)?.is_err() {
        let residual = task.error_norm(&Frames::at(chain, start)?);
        return Err(RedundancyError::Unreachable {
            residual,
            iterations: options.max_corrector_iterations,
            tolerance: options.tolerance,
        });
    }
    let mut t0 = vec![0.0; n];
    let norm0 = tr.tangent(&q0, None, &mut t0)?;
    if norm0 == 0.0 {
        return Err(RedundancyError::Singular { what: "task Jacobian at the loop's start", sigma_min: 0.0 });
    }
    let mut points = vec![q0.clone()];
    let mut tangents = vec![t0.clone()];
    let mut arc = vec![0.0];
    let (mut q, mut t) = (q0.clone(), t0.clone());
    let mut h = options.initial_step;
    let mut length = 0.0;
    let mut tn = vec![0.0; n];
    let mut closed = false;
    let mut winding = vec![0i64; n];
    let mut steps = 0;
    while steps < options.max_steps {
        steps += 1;
        let mut qn: Vec<f64> = q.iter().zip(&t).map(|(a, b)| a + h * b).collect();
        let ok = tr.correct(&mut qn)?;
        let good = match ok {
            Ok(_) => {
                let nn = tr.tangent(&qn, Some(&t), &mut tn)?;
                let turn = dot(&t, &tn).clamp(-1.0, 1.0).acos();
                nn > 0.0 && turn <= options.max_turn && dist(&qn, &q) <= 1.5 * h
            }
            Err(()) => false,
        };
        if !good {
            h *= 0.5;
            if h < options.min_step {
                return Err(RedundancyError::TraceFailed {
                    steps,
                    length,
                    reason: "the predictor step fell below its minimum (a singularity?)",
                });
            }
            continue;
        }
        let chord = dist(&qn, &q);
        let theta = dot(&t, &tn).clamp(-1.0, 1.0).acos();
        // Closure: the segment q → qn passes the first point (some 2π-equivalent of it).
        if points.len() >= 3 {
            let (q0w, k) = nearest_equivalent(&kinds, &q0, &qn);
            let seg: Vec<f64> = qn.iter().zip(&q).map(|(a, b)| a - b).collect();
            let rel: Vec<f64> = q0w.iter().zip(&q).map(|(a, b)| a - b).collect();
            let tau = dot(&rel, &seg) / dot(&seg, &seg);
            let foot: Vec<f64> = q.iter().zip(&seg).map(|(a, s)| a + tau.clamp(0.0, 1.0) * s).collect();
            if tau > 0.0 && tau <= 1.0 + 1e-9 && dist(&foot, &q0w) <= 0.25 * chord && dot(&t0, &seg) > 0.0 {
                let c = dist(&q0w, &q);
                let th = dot(&t, &t0).clamp(-1.0, 1.0).acos();
                length += c * (1.0 + th * th / 24.0);
                closed = true;
                winding = k;
                break;
            }
        }
        length += chord * (1.0 + theta * theta / 24.0);
        points.push(qn.clone());
        tangents.push(tn.clone());
        arc.push(length);
        q = qn;
        t.copy_from_slice(&tn);
        if theta < 0.3 * options.max_turn {
            h = (1.5 * h).min(options.max_step);
        }
    }
    Ok(SelfMotionLoop { task: *task, points, tangents, arc, closed, length, winding })
}
