//! Self-motion manifolds for one degree of redundancy (n = m + 1): the set of
//! configurations that keep a task value is a union of closed curves ("self-motion
//! manifolds", Burdick 1989 — the paper's [31] finds local optima on them). This module
//! traces the loop through a configuration by predictor–corrector continuation (the
//! cofactor null vector of J as the consistently oriented tangent, then Newton back onto
//! the task), splits it into arcs inside the joint limits (a revolute angle is feasible
//! when any of its 2π-equivalents lies inside the limits), finds every loop of a task value
//! by multi-start IK, and gives the global worst and best of a criterion over the feasible
//! arcs together with every interior local extremum, each refined along the manifold.

use std::f64::consts::TAU;

use faultline_kinematics::rng::SeededRng;
use faultline_kinematics::{solve_ik_restarts, Chain, Frames, IkOptions, JointKind};
use nalgebra::{Isometry3, Matrix6xX, Translation3};

use crate::criterion::{checked_gradient, Criterion};
use crate::error::{check_finite, RedundancyError, Result};
use crate::linalg::{cofactor_null_vector, jt_times, RowSpace, RANK_CUTOFF2};
use crate::task::{Task, TaskKind};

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

/// A traced self-motion loop: points in order along the consistently oriented tangent,
/// with the q values unwrapped (continuous), so a closed loop ends at its first point plus
/// `winding` · 2π on revolute joints.
#[derive(Debug, Clone, PartialEq)]
pub struct SelfMotionLoop {
    /// The task the loop keeps.
    pub task: Task,
    /// Configurations along the loop (rad or m), unwrapped; the closing point is not repeated.
    pub points: Vec<Vec<f64>>,
    /// The unit tangent (cofactor null vector, normalised) at each point.
    pub tangents: Vec<Vec<f64>>,
    /// Cumulative arc length at each point (joint-space Euclidean metric).
    pub arc: Vec<f64>,
    /// Whether the trace came back to its first point.
    pub closed: bool,
    /// Total arc length (closed: including the closing segment).
    pub length: f64,
    /// Per joint, how many 2π a revolute joint gains around the loop (0 for prismatic).
    pub winding: Vec<i64>,
}

/// A configuration on a loop with its criterion value.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopPoint {
    /// The configuration, inside the limits (wrapped to the 2π-equivalent that is).
    pub q: Vec<f64>,
    /// f(q).
    pub value: f64,
    /// Index of the loop in the analysed set.
    pub loop_index: usize,
    /// Arc-length position along that loop.
    pub arc: f64,
    /// Whether the point is an arc end at a joint limit (not an interior extremum).
    pub at_limit: bool,
}

impl LoopPoint {
    /// START as a loop point: the first point (arc 0) of loop 0, the loop through it, with
    /// f = `value`; `q` projected onto the task inside the limits ([`loops_from`]).
    pub fn start(q: Vec<f64>, value: f64) -> LoopPoint {
        LoopPoint { q, value, loop_index: 0, arc: 0.0, at_limit: false }
    }
}

/// An arc of a loop inside the joint limits, as arc-length positions [start, end] (end may
/// exceed the loop length for an arc through the loop's first point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeasibleArc {
    /// Arc position where it starts.
    pub start: f64,
    /// Arc position where it ends.
    pub end: f64,
}

/// The analysis of one loop: feasible arcs and the criterion's extrema on them.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopAnalysis {
    /// The loop.
    pub trace: SelfMotionLoop,
    /// Its arcs inside the limits (empty: nowhere feasible; one spanning the loop: all).
    pub arcs: Vec<FeasibleArc>,
    /// Feasible length / total length.
    pub feasible_fraction: f64,
    /// Interior local minima inside the limits.
    pub local_minima: Vec<LoopPoint>,
    /// Interior local maxima inside the limits.
    pub local_maxima: Vec<LoopPoint>,
    /// Arc ends at the limits (candidates for the global extrema).
    pub arc_ends: Vec<LoopPoint>,
}

/// The global extrema of a criterion over the feasible parts of a set of loops.
#[derive(Debug, Clone, PartialEq)]
pub struct SelfMotionExtrema {
    /// Each loop's analysis.
    pub loops: Vec<LoopAnalysis>,
    /// The largest f over every feasible arc (None when no loop is feasible anywhere).
    pub worst: Option<LoopPoint>,
    /// The smallest f over every feasible arc.
    pub best: Option<LoopPoint>,
}

impl SelfMotionExtrema {
    /// Counts `point` as a candidate for the worst and the best too; a tie goes to `point`
    /// for the worst and stays with the extremum found for the best. For START
    /// ([`LoopPoint::start`]): a cost can jump at START — the free-swinging cost where a
    /// joint axis is vertical — and the loop refinement never samples the jump.
    ///
    /// ```
    /// use faultline_redundancy::{LoopPoint, SelfMotionExtrema};
    /// let found = LoopPoint::start(vec![0.3], 1.0);
    /// let mut e = SelfMotionExtrema { loops: vec![], worst: Some(found.clone()), best: Some(found) };
    /// e.include(&LoopPoint::start(vec![0.0], 2.0));
    /// assert_eq!((e.worst.unwrap().value, e.best.unwrap().value), (2.0, 1.0));
    /// ```
    pub fn include(&mut self, point: &LoopPoint) {
        use std::cmp::Ordering::Less;
        if self.worst.as_ref().is_none_or(|w| point.value.total_cmp(&w.value) != Less) {
            self.worst = Some(point.clone());
        }
        if self.best.as_ref().is_none_or(|b| point.value.total_cmp(&b.value) == Less) {
            self.best = Some(point.clone());
        }
    }
}

/// Per-configuration scratch of the trace.
struct Tracer<'a> {
    chain: &'a Chain,
    task: &'a Task,
    frames: Frames,
    jac: Matrix6xX<f64>,
    dq: Vec<f64>,
    opts: TraceOptions,
}

impl<'a> Tracer<'a> {
    fn new(chain: &'a Chain, task: &'a Task, mut opts: TraceOptions) -> Result<Self> {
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
    fn correct(&mut self, q: &mut [f64]) -> Result<std::result::Result<usize, ()>> {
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
    fn tangent(&mut self, q: &[f64], reference: Option<&[f64]>, out: &mut [f64]) -> Result<f64> {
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
    fn chart(&mut self, a: &[f64], b: &[f64], tau: f64) -> Result<Option<Vec<f64>>> {
        let mut q: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + tau * (y - x)).collect();
        Ok(self.correct(&mut q)?.ok().map(|_| q))
    }
}

/// The 2π-equivalent of `target` on each revolute joint that lies nearest `near`.
fn nearest_equivalent(kinds: &[JointKind], target: &[f64], near: &[f64]) -> (Vec<f64>, Vec<i64>) {
    let mut out = target.to_vec();
    let mut k = vec![0i64; target.len()];
    for i in 0..target.len() {
        if kinds[i] == JointKind::Revolute {
            k[i] = ((near[i] - target[i]) / TAU).round() as i64;
            out[i] = target[i] + TAU * k[i] as f64;
        }
    }
    (out, k)
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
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

/// Whether q lies inside the limits, a revolute angle counting when any 2π-equivalent does.
pub fn feasible(chain: &Chain, q: &[f64]) -> bool {
    wrap_into_limits(chain, q).is_some()
}

/// q with each revolute angle replaced by a 2π-equivalent inside its limits (the one
/// nearest the original), or None when some joint has none.
pub fn wrap_into_limits(chain: &Chain, q: &[f64]) -> Option<Vec<f64>> {
    let mut out = q.to_vec();
    for (i, j) in chain.joints.iter().enumerate() {
        let Some(l) = j.limits else { continue };
        if l.contains(q[i]) {
            continue;
        }
        if j.kind == JointKind::Prismatic {
            return None;
        }
        let k_lo = ((l.lower - q[i]) / TAU).ceil();
        let k_hi = ((l.upper - q[i]) / TAU).floor();
        if k_lo > k_hi {
            return None;
        }
        let k = if k_lo > 0.0 { k_lo } else { k_hi };
        out[i] = (q[i] + TAU * k).clamp(l.lower, l.upper);
    }
    Some(out)
}

/// Settings of [`analyze_loop`] / [`self_motion_extrema`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtremaOptions {
    /// The trace's settings.
    pub trace: TraceOptions,
    /// Root-finding iterations per extremum or limit crossing (bisection + secant).
    pub max_refine_iterations: usize,
}

impl Default for ExtremaOptions {
    fn default() -> Self {
        ExtremaOptions { trace: TraceOptions::default(), max_refine_iterations: 200 }
    }
}

/// The criterion's derivative along the loop at q: ∇f · t, with t the oriented unit tangent.
fn along(
    tr: &mut Tracer,
    c: &dyn Criterion,
    q: &[f64],
    reference: &[f64],
    grad: &mut [f64],
    t: &mut [f64],
) -> Result<(f64, f64)> {
    tr.tangent(q, Some(reference), t)?;
    tr.frames.update(tr.chain, q)?;
    let f = checked_gradient(c, &tr.frames, q, grad)?;
    Ok((f, dot(grad, t)))
}

/// A point of a segment's chart: τ, q on the manifold, f and ∇f·t there.
struct Sample {
    tau: f64,
    q: Vec<f64>,
    f: f64,
    d: f64,
}

/// How far f's change between two samples is from the trapezoid of its derivative along
/// the chord: O(Δs³) where f is smooth, O(Δs·Δf′) at a kink, the jump's size at a jump.
fn trapezoid_mismatch(lo: &Sample, hi: &Sample) -> f64 {
    (hi.f - lo.f - 0.5 * (lo.d + hi.d) * dist(&lo.q, &hi.q)).abs()
}

/// A jump of f inside the segment `ends` (τ = 0 → 1 on the chart between their q): halves
/// the segment towards the half whose trapezoid mismatch is larger until τ is resolved to
/// 1e-12 and returns the two samples straddling the jump, or None as soon as both halves
/// agree with their trapezoids to `tolerance` (f smooth there, or only a kink).
fn locate_jump(
    tr: &mut Tracer,
    c: &dyn Criterion,
    ends: (Sample, Sample),
    reference: &[f64],
    tolerance: f64,
    grad: &mut [f64],
    t: &mut [f64],
) -> Result<Option<(Sample, Sample)>> {
    let (mut lo, mut hi) = ends;
    if trapezoid_mismatch(&lo, &hi) <= tolerance {
        return Ok(None);
    }
    let (a, b) = (lo.q.clone(), hi.q.clone());
    while hi.tau - lo.tau > 1e-12 {
        let x = 0.5 * (lo.tau + hi.tau);
        let Some(qx) = tr.chart(&a, &b, x)? else { return Ok(None) };
        let (f, d) = along(tr, c, &qx, reference, grad, t)?;
        let mid = Sample { tau: x, q: qx, f, d };
        let (left, right) = (trapezoid_mismatch(&lo, &mid), trapezoid_mismatch(&mid, &hi));
        if left.max(right) <= tolerance {
            return Ok(None);
        }
        if left >= right {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(if (hi.f - lo.f).abs() > tolerance { Some((lo, hi)) } else { None })
}

/// `q` wrapped into the limits as an interior [`LoopPoint`] with f there (None outside).
fn interior_point(
    tr: &mut Tracer,
    c: &dyn Criterion,
    q: &[f64],
    arc: f64,
    loop_index: usize,
) -> Result<Option<LoopPoint>> {
    let Some(w) = wrap_into_limits(tr.chain, q) else { return Ok(None) };
    tr.frames.update(tr.chain, &w)?;
    let value = c.value(&tr.frames, &w);
    Ok(Some(LoopPoint { q: w, value, loop_index, arc, at_limit: false }))
}

/// Analyses one loop: its feasible arcs, the interior local extrema of `criterion` inside
/// the limits (each a root of ∇f·t refined on the manifold chart by bisection/secant to
/// machine precision in the chart parameter, so f is exact to ~1e-15 relative), and the
/// arc ends at the limits (refined by bisection). Where f jumps inside a bracket, the
/// refinement closes in on the jump and keeps its most extreme iterate: a maximum is the
/// high side's one-sided limit (to ~1e-15 in the chart parameter), a minimum the low side's.
/// A segment without a bracket is checked for a jump too (f's change against the trapezoid
/// of ∇f·t, halved down to 1e-12 in the chart parameter; jumps above 1e-5 of the largest
/// sampled |f|): a side of the jump where f falls (high side) or rises (low side) moving
/// away from it is a one-sided local maximum (minimum) and listed as one.
pub fn analyze_loop(
    chain: &Chain,
    trace: SelfMotionLoop,
    criterion: &dyn Criterion,
    loop_index: usize,
    options: &ExtremaOptions,
) -> Result<LoopAnalysis> {
    let task = trace.task;
    let mut tr = Tracer::new(chain, &task, options.trace)?;
    let n = chain.dof();
    let kinds: Vec<JointKind> = chain.joints.iter().map(|j| j.kind).collect();
    let np = trace.points.len();
    // Segments k → k+1, and for a closed loop the closing one (last → first + winding).
    let closing: Vec<f64> = trace.points[0]
        .iter()
        .zip(&trace.winding)
        .zip(&kinds)
        .map(|((q, &w), k)| if *k == JointKind::Revolute { q + TAU * w as f64 } else { *q })
        .collect();
    let nseg = if trace.closed { np } else { np - 1 };
    let end_of = |k: usize| -> (&[f64], f64) {
        if k + 1 < np {
            (&trace.points[k + 1], trace.arc[k + 1])
        } else {
            (&closing, trace.length)
        }
    };
    let mut grad = vec![0.0; n];
    let mut t = vec![0.0; n];
    let mut fs = Vec::with_capacity(np);
    let mut ds = Vec::with_capacity(np);
    for k in 0..np {
        let (f, d) = along(&mut tr, criterion, &trace.points[k], &trace.tangents[k], &mut grad, &mut t)?;
        fs.push(f);
        ds.push(d);
    }
    // A jump smaller than this (relative to the largest |f| sampled) goes unnoticed.
    let jump_tolerance = 1e-5 * fs.iter().fold(0.0f64, |m, f| m.max(f.abs())).max(f64::MIN_POSITIVE);
    let feas: Vec<bool> = trace.points.iter().map(|q| feasible(chain, q)).collect();
    let mut local_minima = Vec::new();
    let mut local_maxima = Vec::new();
    let mut arc_ends = Vec::new();
    let mut crossings: Vec<(f64, bool)> = Vec::new(); // (arc, entering feasible)
    for k in 0..nseg {
        let (b, arc_b) = end_of(k);
        let a = trace.points[k].clone();
        let b = b.to_vec();
        let kb = (k + 1) % np;
        let (fa_ok, fb_ok) = (feas[k], feas[kb]);
        // Limit crossings: bisection on feasibility along the chart.
        if fa_ok != fb_ok {
            let (mut lo, mut hi) = (0.0, 1.0); // lo on a's side
            let mut qin = if fa_ok { a.clone() } else { b.clone() };
            for _ in 0..options.max_refine_iterations.min(60) {
                let mid = 0.5 * (lo + hi);
                match tr.chart(&a, &b, mid)? {
                    Some(qm) => {
                        if feasible(chain, &qm) == fa_ok {
                            lo = mid;
                            if fa_ok {
                                qin = qm;
                            }
                        } else {
                            hi = mid;
                            if !fa_ok {
                                qin = qm;
                            }
                        }
                    }
                    None => break,
                }
            }
            let tau = if fa_ok { lo } else { hi };
            let s = trace.arc[k] + tau * (arc_b - trace.arc[k]);
            crossings.push((s, !fa_ok));
            let wrapped = wrap_into_limits(chain, &qin).unwrap_or(qin);
            tr.frames.update(chain, &wrapped)?;
            let f = criterion.value(&tr.frames, &wrapped);
            arc_ends.push(LoopPoint { q: wrapped, value: f, loop_index, arc: s, at_limit: true });
        }
        // Interior extrema: a sign change of ∇f·t between a and b.
        let (da, db) = (ds[k], ds[kb]);
        if da == 0.0 || (da > 0.0) != (db > 0.0) {
            if db == 0.0 {
                continue; // counted as the next segment's start
            }
            let is_max = da > 0.0 || (da == 0.0 && db < 0.0);
            let (mut lo, mut hi, mut dlo, mut dhi) = (0.0, 1.0, da, db);
            // The most extreme iterate, not the last: where f jumps inside the bracket (the
            // free-swinging cost where the outboard centre of mass passes straight over the
            // axis and one way down meets a stop), the iterates close in on the jump from
            // both sides, and the last one lands on either side by chance.
            let sign = if is_max { 1.0 } else { -1.0 };
            let (mut best, mut best_f, mut best_tau) = (a.clone(), fs[k], 0.0);
            let mut side = 0i8;
            let reference = &trace.tangents[k];
            for _ in 0..options.max_refine_iterations {
                if hi - lo <= 1e-15 {
                    break;
                }
                // Illinois-modified regula falsi, bisection when it stalls.
                let mut x = lo - dlo * (hi - lo) / (dhi - dlo);
                if !(x > lo && x < hi) {
                    x = 0.5 * (lo + hi);
                }
                let Some(qx) = tr.chart(&a, &b, x)? else { break };
                let (fx, dx) = along(&mut tr, criterion, &qx, reference, &mut grad, &mut t)?;
                if sign * fx >= sign * best_f {
                    (best, best_f, best_tau) = (qx, fx, x);
                }
                if dx == 0.0 {
                    break;
                }
                if (dx > 0.0) == (dlo > 0.0) {
                    lo = x;
                    dlo = dx;
                    if side == -1 {
                        dhi *= 0.5;
                    }
                    side = -1;
                } else {
                    hi = x;
                    dhi = dx;
                    if side == 1 {
                        dlo *= 0.5;
                    }
                    side = 1;
                }
            }
            let s = trace.arc[k] + best_tau * (arc_b - trace.arc[k]);
            let p = interior_point(&mut tr, criterion, &best, s, loop_index)?;
            if is_max {
                local_maxima.extend(p);
            } else {
                local_minima.extend(p);
            }
        } else {
            // No bracket, but f may still jump inside the segment (∇f·t of one sign on both
            // sides of the jump): each side that is a one-sided local extremum is a candidate.
            let ends =
                (Sample { tau: 0.0, q: a, f: fs[k], d: da }, Sample { tau: 1.0, q: b, f: fs[kb], d: db });
            let reference = &trace.tangents[k];
            let Some((lo, hi)) =
                locate_jump(&mut tr, criterion, ends, reference, jump_tolerance, &mut grad, &mut t)?
            else {
                continue;
            };
            // f's rate moving away from the jump: backwards on the low-τ side, forwards on the other.
            let high_is_lo = lo.f > hi.f;
            let (high, low) = if high_is_lo { (&lo, &hi) } else { (&hi, &lo) };
            let away = |side: &Sample, is_lo: bool| if is_lo { -side.d } else { side.d };
            let arc_at = |side: &Sample| trace.arc[k] + side.tau * (arc_b - trace.arc[k]);
            if away(high, high_is_lo) < 0.0 {
                local_maxima.extend(interior_point(&mut tr, criterion, &high.q, arc_at(high), loop_index)?);
            }
            if away(low, !high_is_lo) > 0.0 {
                local_minima.extend(interior_point(&mut tr, criterion, &low.q, arc_at(low), loop_index)?);
            }
        }
    }
    // Feasible arcs from the crossings (sorted along the loop).
    crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut arcs = Vec::new();
    if crossings.is_empty() {
        if feas[0] {
            arcs.push(FeasibleArc { start: 0.0, end: trace.length });
        }
    } else {
        let first_exit = crossings.iter().position(|c| !c.1);
        let mut open: Option<f64> = if feas[0] { Some(0.0) } else { None };
        for &(s, entering) in &crossings {
            if entering {
                open = Some(s);
            } else if let Some(st) = open.take() {
                arcs.push(FeasibleArc { start: st, end: s });
            }
        }
        if let Some(st) = open {
            // An arc through the loop's first point joins the first one (closed loops).
            if trace.closed && feas[0] && first_exit.is_some() && !arcs.is_empty() && arcs[0].start == 0.0 {
                let end = arcs[0].end + trace.length;
                arcs[0] = FeasibleArc { start: st, end };
            } else {
                arcs.push(FeasibleArc { start: st, end: trace.length });
            }
        }
    }
    let feasible_length: f64 = arcs.iter().map(|a| a.end - a.start).sum();
    let feasible_fraction =
        if trace.length > 0.0 { (feasible_length / trace.length).clamp(0.0, 1.0) } else { 0.0 };
    Ok(LoopAnalysis { trace, arcs, feasible_fraction, local_minima, local_maxima, arc_ends })
}

/// Settings of [`find_loops`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopSearchOptions {
    /// Random IK starts tried (each with `ik_restarts` inner restarts).
    pub starts: usize,
    /// Inner restarts of each [`solve_ik_restarts`] call.
    pub ik_restarts: usize,
    /// Seed of the start generator (results repeat for a seed).
    pub seed: u64,
    /// Two configurations are on the same loop when, after sliding along the loop to the
    /// nearest point, they are closer than this (rad/m).
    pub same_loop_distance: f64,
}

impl Default for LoopSearchOptions {
    fn default() -> Self {
        LoopSearchOptions { starts: 32, ik_restarts: 4, seed: 1, same_loop_distance: 1e-6 }
    }
}

/// The distance from q (on the manifold) to a traced loop: from the nearest traced point,
/// three slides along the tangent and back onto the task, then the joint-space distance
/// (revolute joints compared modulo 2π).
pub fn distance_to_loop(
    chain: &Chain,
    lp: &SelfMotionLoop,
    q: &[f64],
    options: &TraceOptions,
) -> Result<f64> {
    let kinds: Vec<JointKind> = chain.joints.iter().map(|j| j.kind).collect();
    let mut tr = Tracer::new(chain, &lp.task, *options)?;
    let mut best = (f64::INFINITY, 0usize);
    for (k, p) in lp.points.iter().enumerate() {
        let (qw, _) = nearest_equivalent(&kinds, q, p);
        let d = dist(&qw, p);
        if d < best.0 {
            best = (d, k);
        }
    }
    let mut cur = lp.points[best.1].clone();
    let mut t = lp.tangents[best.1].clone();
    let mut tn = vec![0.0; q.len()];
    for _ in 0..4 {
        let (qw, _) = nearest_equivalent(&kinds, q, &cur);
        let delta = dot(&t, &qw.iter().zip(&cur).map(|(a, b)| a - b).collect::<Vec<_>>());
        let mut next: Vec<f64> = cur.iter().zip(&t).map(|(a, b)| a + delta * b).collect();
        if tr.correct(&mut next)?.is_err() {
            break;
        }
        tr.tangent(&next, Some(&t), &mut tn)?;
        t.copy_from_slice(&tn);
        cur = next;
    }
    let (qw, _) = nearest_equivalent(&kinds, q, &cur);
    Ok(dist(&qw, &cur))
}

/// Every loop of the task value of `task` that multi-start IK finds: `starts` seeded
/// random starts (inside the limits; ±π where unlimited), each solved by
/// [`solve_ik_restarts`] (position-only for position and plane tasks — for a plane task the
/// IK also meets the target's z, which a planar arm keeps anyway), polished onto the task
/// and traced unless it lies on a loop already found ([`distance_to_loop`] below
/// `same_loop_distance`). `first` (if any) is traced first. Starts that fail, and loops
/// through a singular configuration that cannot be traced, are skipped.
pub fn find_loops(
    chain: &Chain,
    task: &Task,
    first: Option<&[f64]>,
    trace: &TraceOptions,
    search: &LoopSearchOptions,
) -> Result<Vec<SelfMotionLoop>> {
    let n = chain.dof();
    Tracer::new(chain, task, *trace)?;
    let mut loops: Vec<SelfMotionLoop> = Vec::new();
    let consider = |q: &[f64], loops: &mut Vec<SelfMotionLoop>| -> Result<()> {
        let mut tr = Tracer::new(chain, task, *trace)?;
        let mut qc = q.to_vec();
        if tr.correct(&mut qc)?.is_err() {
            return Ok(());
        }
        for lp in loops.iter() {
            if distance_to_loop(chain, lp, &qc, trace)? < search.same_loop_distance {
                return Ok(());
            }
        }
        match trace_loop(chain, task, &qc, trace) {
            Ok(lp) => loops.push(lp),
            Err(RedundancyError::Singular { .. }) | Err(RedundancyError::TraceFailed { .. }) => {}
            Err(e) => return Err(e),
        }
        Ok(())
    };
    if let Some(q) = first {
        check_finite("start q", q, n)?;
        consider(q, &mut loops)?;
    }
    let target = match task.kind {
        TaskKind::Pose => task.target,
        TaskKind::Position | TaskKind::Plane => {
            Isometry3::from_parts(Translation3::from(task.target.translation.vector), Default::default())
        }
    };
    let ik = IkOptions {
        position_only: task.kind != TaskKind::Pose,
        position_tolerance: 1e-10,
        orientation_tolerance: 1e-10,
        ..IkOptions::default()
    };
    let mut rng = SeededRng::xorshift(search.seed.wrapping_mul(0x2545_f491_4f6c_dd1d) | 1);
    for s in 0..search.starts {
        let q = rng.q_inside(chain);
        if let Ok(sol) =
            solve_ik_restarts(chain, &target, &q, &ik, search.ik_restarts, search.seed.wrapping_add(s as u64))
        {
            consider(&sol.q, &mut loops)?;
        }
    }
    Ok(loops)
}

/// The global worst and best of `criterion` over the feasible arcs of `loops`, with every
/// loop's analysis ([`analyze_loop`]).
pub fn self_motion_extrema(
    chain: &Chain,
    loops: Vec<SelfMotionLoop>,
    criterion: &dyn Criterion,
    options: &ExtremaOptions,
) -> Result<SelfMotionExtrema> {
    let mut analyses = Vec::with_capacity(loops.len());
    for (i, lp) in loops.into_iter().enumerate() {
        analyses.push(analyze_loop(chain, lp, criterion, i, options)?);
    }
    let candidates =
        || analyses.iter().flat_map(|a| a.local_minima.iter().chain(&a.local_maxima).chain(&a.arc_ends));
    let worst = candidates().max_by(|a, b| a.value.total_cmp(&b.value)).cloned();
    let best = candidates().min_by(|a, b| a.value.total_cmp(&b.value)).cloned();
    Ok(SelfMotionExtrema { loops: analyses, worst, best })
}

/// The self-motion of START's task value: START projected onto the task (Newton
/// re-projection inside the limits) and the loop through it, or with `all_loops` every
/// loop of that task value that [`find_loops`] finds (the one through START first).
/// Returns the projected START with the loops; [`self_motion_extrema`] analyses them.
pub fn loops_from(
    chain: &Chain,
    task: &Task,
    start: &[f64],
    all_loops: bool,
    trace: &TraceOptions,
    search: &LoopSearchOptions,
) -> Result<(Vec<f64>, Vec<SelfMotionLoop>)> {
    let mut projected = start.to_vec();
    let mut frames = Frames::new(chain);
    let mut scratch = crate::projection::ProjectionScratch::new(chain.dof());
    crate::projection::project_onto_task(
        chain,
        task,
        &mut projected,
        &mut frames,
        &mut scratch,
        &crate::projection::ProjectionOptions::default(),
    )?;
    let loops = if all_loops {
        find_loops(chain, task, Some(&projected), trace, search)?
    } else {
        vec![trace_loop(chain, task, &projected, trace)?]
    };
    Ok((projected, loops))
}
