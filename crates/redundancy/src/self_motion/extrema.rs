//! The criterion on a loop: its feasible arcs, the interior local extrema refined on the
//! manifold (jumps of f located and kept as one-sided extrema), the arc ends at the limits,
//! and the global worst and best over a set of loops.

use std::f64::consts::TAU;

use faultline_kinematics::{Chain, JointKind};

use super::limits::{feasible, wrap_into_limits};
use super::loops::{LoopPoint, SelfMotionLoop};
use super::trace::{dist, dot, TraceOptions, Tracer};
use crate::criterion::{checked_gradient, Criterion};
use crate::error::Result;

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
    // The trace is unwrapped, so a revolute angle may sit 2π away from its limits; f is
    // taken at the equivalent inside them, as the extrema report it (a free-swinging
    // joint's stops, a limit criterion, depend on which one). The tangent is the same.
    let wrapped = wrap_into_limits(tr.chain, q);
    let q = wrapped.as_deref().unwrap_or(q);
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
