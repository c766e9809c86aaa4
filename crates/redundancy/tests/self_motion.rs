//! Self-motion loops of the paper's Sec. V planar arm (links 1 m) against the closed-form
//! self-motion: a brute-force scan over q1 solving the two-link sub-problem for both
//! elbows, with local extrema and limit crossings refined by golden section / bisection.

mod common;

use std::f64::consts::{PI, TAU};

use common::planar3;
use faultline_failures::FreeSwinging;
use faultline_kinematics::{Chain, Frames, Limits};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    feasible, find_loops, self_motion_extrema, trace_loop, ClosureCriterion, Criterion, ExtremaOptions,
    LoopPoint, LoopSearchOptions, Manipulability, RedundancyError, SelfMotionExtrema, Task, TaskKind,
    TraceOptions,
};
use faultline_redundancy::{CostMeasure, FailureCost};
use nalgebra::Isometry3;

const END: (f64, f64) = (0.61, -1.92);

fn wave() -> ClosureCriterion {
    ClosureCriterion::new("wave", |q: &[f64]| {
        (q[0] - 0.3).cos() + 0.5 * q[1].sin() * q[2].cos() + 0.2 * (2.0 * q[2]).sin()
    })
    .with_gradient(|q: &[f64], g: &mut [f64]| {
        g[0] = -(q[0] - 0.3).sin();
        g[1] = 0.5 * q[1].cos() * q[2].cos();
        g[2] = -0.5 * q[1].sin() * q[2].sin() + 0.4 * (2.0 * q[2]).cos();
        (q[0] - 0.3).cos() + 0.5 * q[1].sin() * q[2].cos() + 0.2 * (2.0 * q[2]).sin()
    })
}

fn planar_q(q1: f64, elbow: f64, p: (f64, f64)) -> Option<[f64; 3]> {
    let (wx, wy) = (p.0 - q1.cos(), p.1 - q1.sin());
    let c3 = (wx * wx + wy * wy - 2.0) / 2.0;
    if !(-1.0 - 1e-9..=1.0 + 1e-9).contains(&c3) {
        return None;
    }
    let c3 = c3.clamp(-1.0, 1.0);
    let q3 = elbow * c3.acos();
    let q2 = wy.atan2(wx) - q1 - q3.sin().atan2(1.0 + q3.cos());
    Some([q1, q2, q3])
}

fn task(p: (f64, f64)) -> Task {
    Task::new(TaskKind::Plane, Isometry3::translation(p.0, p.1, 0.0))
}

fn value(chain: &Chain, c: &dyn Criterion, q: &[f64]) -> f64 {
    c.value(&Frames::at(chain, q).unwrap(), q)
}

/// Golden-section refinement of an extremum of g on [a, b] (sign = +1 for a minimum).
fn golden(g: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, sign: f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..200 {
        let c = b - r * (b - a);
        let d = a + r * (b - a);
        if sign * g(c) < sign * g(d) {
            b = d;
        } else {
            a = c;
        }
        if b - a < 1e-13 {
            break;
        }
    }
    0.5 * (a + b)
}

/// Brute force over q1 ∈ [-π, π) for both elbows: the values of the interior local minima
/// and maxima and of the limit crossings, over configurations inside the limits.
struct Brute {
    minima: Vec<f64>,
    maxima: Vec<f64>,
    limit_values: Vec<f64>,
    length: f64,
    feasible_length: f64,
}

fn brute(chain: &Chain, c: &dyn Criterion, p: (f64, f64), samples: usize) -> Brute {
    let mut b =
        Brute { minima: vec![], maxima: vec![], limit_values: vec![], length: 0.0, feasible_length: 0.0 };
    let wrapd = |a: f64, b: f64| {
        let d = (a - b).rem_euclid(TAU);
        if d > PI {
            d - TAU
        } else {
            d
        }
    };
    // The q1 samples: the whole circle when |p| < 1, else the interval
    // cos(q1 − atan2 p) ≥ (|p|² − 3)/(2|p|) sampled as c + r sin θ, which is dense near its
    // ends, where the two elbows meet (q3 = 0) and q1 turns back.
    let np = (p.0 * p.0 + p.1 * p.1).sqrt();
    let kappa = (np * np - 3.0) / (2.0 * np);
    let full = kappa <= -1.0;
    let (centre, half) = (p.1.atan2(p.0), kappa.clamp(-1.0, 1.0).acos());
    let q1s: Vec<f64> = if full {
        (0..=samples).map(|k| -PI + TAU * k as f64 / samples as f64).collect()
    } else {
        (0..=samples).map(|k| centre + half * (-PI / 2.0 + PI * k as f64 / samples as f64).sin()).collect()
    };
    for elbow in [1.0, -1.0] {
        let f = |q1: f64| planar_q(q1, elbow, p).map(|q| value(chain, c, &q));
        for k in 0..samples {
            let (x1, x2) = (q1s[k], q1s[k + 1]);
            // Interior extrema: a sign change of the central differences at x1 (k > 0, or
            // across the seam of a full circle).
            if k > 0 || full {
                let x0 = if k > 0 { q1s[k - 1] } else { q1s[samples - 1] - TAU };
                if let (Some(f0), Some(f1), Some(f2)) = (f(x0), f(x1), f(x2)) {
                    let is_min = f1 < f0 && f1 <= f2;
                    let is_max = f1 > f0 && f1 >= f2;
                    if is_min || is_max {
                        let sign = if is_min { 1.0 } else { -1.0 };
                        let g = |x: f64| f(x).unwrap_or(sign * f64::INFINITY);
                        let x = golden(&g, x0, x2, sign);
                        let q = planar_q(x, elbow, p).unwrap();
                        if feasible(chain, &q) {
                            if is_min {
                                b.minima.push(g(x));
                            } else {
                                b.maxima.push(g(x));
                            }
                        }
                    }
                }
            }
            // Arc length and limit crossings on the segment x1 → x2.
            let (Some(qa), Some(qb)) = (planar_q(x1, elbow, p), planar_q(x2, elbow, p)) else { continue };
            let seg = (0..3).map(|i| wrapd(qb[i], qa[i]).powi(2)).sum::<f64>().sqrt();
            b.length += seg;
            let (fa, fb) = (feasible(chain, &qa), feasible(chain, &qb));
            if fa && fb {
                b.feasible_length += seg;
            }
            if fa != fb {
                let (mut lo, mut hi) = (x1, x2);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if feasible(chain, &planar_q(mid, elbow, p).unwrap()) == fa {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let x = if fa { lo } else { hi };
                b.limit_values.push(value(chain, c, &planar_q(x, elbow, p).unwrap()));
            }
        }
    }
    b
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

/// Every brute-force value has a traced counterpart and vice versa, to `tol`.
fn same_set(mut a: Vec<f64>, mut b: Vec<f64>, tol: f64) {
    a.sort_by(f64::total_cmp);
    b.sort_by(f64::total_cmp);
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    for (x, y) in a.iter().zip(&b) {
        assert!(close(*x, *y, tol), "{x} vs {y} ({a:?} vs {b:?})");
    }
}

#[test]
fn paper_planar_loop_closes_on_the_end_point_and_its_extrema_match_brute_force() {
    let chain = planar3();
    let t = task(END);
    let start = planar_q(-0.9, 1.0, END).unwrap();
    let lp = trace_loop(&chain, &t, &start, &TraceOptions::default()).unwrap();
    assert!(lp.closed);
    let mut checked = 0;
    for q in &lp.points {
        let f = Frames::at(&chain, q).unwrap();
        let e = ((f.tool_pose().translation.x - END.0).powi(2)
            + (f.tool_pose().translation.y - END.1).powi(2))
        .sqrt();
        assert!(e < 1e-10, "end-point error {e}");
        checked += 1;
    }
    assert!(checked > 50);
    // The paper's own cost (Sec. V): f = Σ δ̂_i, free-swinging failure anticipated in
    // every joint (1 kg at each link centre, gravity −y), φ of (3), the link segments
    // with ρ = 1 m⁻¹ as the interest objects.
    let robot = common::robot("fixtures/robots/planar3.toml", None);
    let segments = link_moments(&chain, Weighting::Geometry, MeshPolicy::Hull).unwrap().0;
    let paper = FailureCost::sum(
        Box::new(FreeSwinging::from_robot(&robot).unwrap()),
        PhiKind::Euclidean,
        segments,
        CostMeasure::AllLinks,
    )
    .unwrap();
    for c in [&wave() as &dyn Criterion, &Manipulability::new(TaskKind::Plane), &paper] {
        let b = brute(&chain, c, END, 20_000);
        assert!(close(lp.length, b.length, 1e-4), "length {} vs brute force {}", lp.length, b.length);
        let ex = self_motion_extrema(&chain, vec![lp.clone()], c, &ExtremaOptions::default()).unwrap();
        let a = &ex.loops[0];
        assert_eq!(a.feasible_fraction, 1.0);
        same_set(a.local_minima.iter().map(|p| p.value).collect(), b.minima.clone(), 1e-8);
        same_set(a.local_maxima.iter().map(|p| p.value).collect(), b.maxima.clone(), 1e-8);
        let bw = b.maxima.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let bb = b.minima.iter().cloned().fold(f64::INFINITY, f64::min);
        let (w, be) = (ex.worst.unwrap(), ex.best.unwrap());
        assert!(
            close(w.value, bw, 1e-8) && close(be.value, bb, 1e-8),
            "{} {} vs {bw} {bb}",
            w.value,
            be.value
        );
        println!(
            "planar3 at (0.61, -1.92), {}: loop length {:.6} rad, {} points, minima {:?}, maxima {:?}, worst {:.12} at {:?}, best {:.12} at {:?}",
            c.name(), lp.length, lp.points.len(), b.minima, b.maxima, w.value, w.q, be.value, be.q
        );
    }
}

#[test]
fn arcs_inside_limits_match_brute_force() {
    let mut chain = planar3();
    let t = task(END);
    let start = planar_q(-0.9, 1.0, END).unwrap();
    chain.joints[1].limits = Some(Limits { lower: start[1] - 1.0, upper: start[1] + 0.6 });
    chain.joints[2].limits = Some(Limits { lower: start[2] - 0.5, upper: start[2] + 1.2 });
    assert!(feasible(&chain, &start));
    let lp = trace_loop(&chain, &t, &start, &TraceOptions::default()).unwrap();
    let c = wave();
    let b = brute(&chain, &c, END, 20_000);
    let ex = self_motion_extrema(&chain, vec![lp], &c, &ExtremaOptions::default()).unwrap();
    let a = &ex.loops[0];
    let frac = b.feasible_length / b.length;
    assert!((a.feasible_fraction - frac).abs() < 1e-3, "feasible fraction {} vs {frac}", a.feasible_fraction);
    assert!(a.feasible_fraction < 1.0 && a.feasible_fraction > 0.0);
    same_set(a.local_minima.iter().map(|p| p.value).collect(), b.minima.clone(), 1e-8);
    same_set(a.local_maxima.iter().map(|p| p.value).collect(), b.maxima.clone(), 1e-8);
    same_set(a.arc_ends.iter().map(|p| p.value).collect(), b.limit_values.clone(), 1e-8);
    for p in a.local_minima.iter().chain(&a.local_maxima).chain(&a.arc_ends) {
        assert!(chain.within_limits(&p.q), "{:?}", p.q);
    }
    let all: Vec<f64> = b.minima.iter().chain(&b.maxima).chain(&b.limit_values).cloned().collect();
    let bw = all.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let bb = all.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(close(ex.worst.as_ref().unwrap().value, bw, 1e-8));
    assert!(close(ex.best.as_ref().unwrap().value, bb, 1e-8));
    println!("planar3 with limits: feasible fraction {:.6} (brute force {frac:.6}), {} arcs, worst {:.10} (at limit {}), best {:.10} (at limit {})",
        a.feasible_fraction, a.arcs.len(), bw, ex.worst.unwrap().at_limit, bb, ex.best.unwrap().at_limit);
}

#[test]
fn near_the_base_there_are_two_loops_each_winding_joint_1_once() {
    // For |p| < 1 both elbows exist for every q1 and never meet: two loops.
    let chain = planar3();
    let p = (0.5, 0.2);
    let loops =
        find_loops(&chain, &task(p), None, &TraceOptions::default(), &LoopSearchOptions::default()).unwrap();
    assert_eq!(loops.len(), 2, "{} loops", loops.len());
    for lp in &loops {
        assert!(lp.closed);
        assert_eq!(lp.winding[0].abs(), 1, "winding {:?}", lp.winding);
    }
    let c = wave();
    let b = brute(&chain, &c, p, 20_000);
    let ex = self_motion_extrema(&chain, loops, &c, &ExtremaOptions::default()).unwrap();
    let mins: Vec<f64> = ex.loops.iter().flat_map(|a| a.local_minima.iter().map(|p| p.value)).collect();
    let maxs: Vec<f64> = ex.loops.iter().flat_map(|a| a.local_maxima.iter().map(|p| p.value)).collect();
    same_set(mins, b.minima, 1e-8);
    same_set(maxs, b.maxima, 1e-8);
}

#[test]
fn the_paper_end_point_has_one_loop_whatever_the_seed() {
    let chain = planar3();
    for seed in [1, 2, 99] {
        let s = LoopSearchOptions { seed, starts: 12, ..LoopSearchOptions::default() };
        let loops = find_loops(&chain, &task(END), None, &TraceOptions::default(), &s).unwrap();
        assert_eq!(loops.len(), 1, "seed {seed}");
    }
}

#[test]
fn tracing_needs_exactly_one_degree_of_redundancy() {
    let chain = planar3();
    let t = Task::new(TaskKind::Position, Isometry3::translation(END.0, END.1, 0.0));
    assert!(matches!(
        trace_loop(&chain, &t, &[0.1, 0.2, 0.3], &TraceOptions::default()),
        Err(RedundancyError::NoRedundancy { .. })
    ));
}

/// Regression (CI on fc76a48, `self_motion_extrema_bracket_every_local_extremum`): on the
/// Panda's ready pose the free-swinging cost jumps at START, above every value the loop
/// refinement visits; START included as a candidate is then the worst. Ties: the worst goes
/// to START, the best stays with the extremum found (the CLI's `max_by`/`min_by`).
#[test]
fn start_above_every_loop_extremum_is_the_worst() {
    let point = |q: f64, value: f64, loop_index: usize| LoopPoint {
        q: vec![q],
        value,
        loop_index,
        arc: 1.0,
        at_limit: false,
    };
    let found = SelfMotionExtrema {
        loops: vec![],
        worst: Some(point(0.2, 0.018307, 1)),
        best: Some(point(0.4, 0.01, 1)),
    };

    let mut e = found.clone();
    e.include(&LoopPoint::start(vec![0.0], 0.018507));
    assert_eq!(e.worst, Some(LoopPoint::start(vec![0.0], 0.018507)));
    assert_eq!(e.best, found.best);

    let mut e = found.clone();
    e.include(&LoopPoint::start(vec![0.0], 0.005));
    assert_eq!((e.worst.clone(), e.best), (found.worst.clone(), Some(LoopPoint::start(vec![0.0], 0.005))));

    // ties
    let mut e =
        SelfMotionExtrema { loops: vec![], worst: Some(point(0.2, 1.0, 1)), best: Some(point(0.4, 1.0, 1)) };
    e.include(&LoopPoint::start(vec![0.0], 1.0));
    assert_eq!(e.worst.unwrap().loop_index, 0);
    assert_eq!(e.best.unwrap().q, vec![0.4]);

    // no feasible point found: START is both
    let mut e = SelfMotionExtrema { loops: vec![], worst: None, best: None };
    e.include(&LoopPoint::start(vec![0.0], 3.0));
    assert_eq!((e.worst.unwrap().value, e.best.unwrap().value), (3.0, 3.0));
}

/// Regression (K-1207i mounting at 300°, `unbracketed_jump_reports_its_low_side_k1207i_mountings`):
/// a jump of f along a loop with ∇f·t of one sign on both sides holds no bracket, and the
/// search reported nothing there. Closed form, near the base where each loop is a graph
/// over q1 winding once: the sawtooth f = wrap(q1 − 0.3) ∈ [−π, π) has no interior
/// extremum, its sup π and inf −π are the two one-sided limits at its jump; and
/// f = sin q1 + 3·[0 < q1 < π] jumps up where it rises and down where it falls, so neither
/// side of either jump is a local extremum, and the only ones are 4 (q1 = π/2) and −1.
#[test]
fn unbracketed_jump_sides_are_extrema_only_where_f_turns_back() {
    let chain = planar3();
    let p = (0.5, 0.2);
    let loops =
        find_loops(&chain, &task(p), None, &TraceOptions::default(), &LoopSearchOptions::default()).unwrap();
    assert_eq!(loops.len(), 2);
    let wrap = |x: f64| (x + PI).rem_euclid(TAU) - PI;
    let saw = ClosureCriterion::new("sawtooth", move |q: &[f64]| wrap(q[0] - 0.3)).with_gradient(
        move |q: &[f64], g: &mut [f64]| {
            g.copy_from_slice(&[1.0, 0.0, 0.0]);
            wrap(q[0] - 0.3)
        },
    );
    let ex = self_motion_extrema(&chain, loops.clone(), &saw, &ExtremaOptions::default()).unwrap();
    for a in &ex.loops {
        let maxs: Vec<f64> = a.local_maxima.iter().map(|p| p.value).collect();
        let mins: Vec<f64> = a.local_minima.iter().map(|p| p.value).collect();
        assert_eq!((maxs.len(), mins.len()), (1, 1), "maxima {maxs:?}, minima {mins:?}");
        // one-sided limits: the sides lie within 1e-12 of the chart parameter of the jump
        assert!((maxs[0] - PI).abs() < 1e-9 && (mins[0] + PI).abs() < 1e-9, "{maxs:?} {mins:?}");
    }
    let step = move |q1: f64| q1.sin() + if wrap(q1) > 0.0 && wrap(q1) < PI { 3.0 } else { 0.0 };
    let stepped = ClosureCriterion::new("stepped sine", move |q: &[f64]| step(q[0])).with_gradient(
        move |q: &[f64], g: &mut [f64]| {
            g.copy_from_slice(&[q[0].cos(), 0.0, 0.0]);
            step(q[0])
        },
    );
    let ex = self_motion_extrema(&chain, loops, &stepped, &ExtremaOptions::default()).unwrap();
    for a in &ex.loops {
        let maxs: Vec<f64> = a.local_maxima.iter().map(|p| p.value).collect();
        let mins: Vec<f64> = a.local_minima.iter().map(|p| p.value).collect();
        assert_eq!((maxs.len(), mins.len()), (1, 1), "maxima {maxs:?}, minima {mins:?}");
        assert!(close(maxs[0], 4.0, 1e-12) && close(mins[0], -1.0, 1e-12), "{maxs:?} {mins:?}");
    }
}
