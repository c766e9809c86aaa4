//! The K-1207i at the paper's hand pose (37): every self-motion loop found by multi-start
//! IK, the same set for different seeds; o_1 and o_7 of the L (in the last frame) constant
//! along every loop (paper fact, Sec. VI-A); the global worst/best of o_2 … o_5 over the
//! feasible arcs at least as extreme as gradient projection's local results.
//!
//! o_i is computed independently of the measures crate ([`common::ObjectError`]), its
//! analytic gradient checked here against central differences.

mod common;

use common::{fd_gradient, robot, ObjectError};
use faultline_kinematics::Frames;
use faultline_redundancy::{
    distance_to_loop, find_loops, optimize, self_motion_extrema, Criterion, Direction, ExtremaOptions,
    GpOptions, LoopSearchOptions, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};

fn pose37() -> Isometry3<f64> {
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    Isometry3::from_parts(
        Translation3::new(-0.25, -0.60, 0.0),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

#[test]
fn object_error_gradient_matches_central_differences() {
    let r = robot("fixtures/robots/k1207i.toml", None);
    let mut checked = 0;
    for j in 1..=7 {
        let c = ObjectError::new(&r.chain, j, 0.1);
        for q in [r.configurations["home"].clone(), vec![0.3, -1.0, -2.0, -1.2, 0.7, -0.5, 1.1]] {
            let f = Frames::at(&r.chain, &q).unwrap();
            let mut g = vec![0.0; 7];
            let value = c.gradient(&f, &q, &mut g);
            let fd = fd_gradient(&r.chain, &c, &q, 1e-6);
            let scale = g.iter().map(|x| x.abs()).fold(value, f64::max);
            for i in 0..7 {
                assert!((g[i] - fd[i]).abs() <= 1e-6 * scale, "o_{j} joint {}: {} vs {}", i + 1, g[i], fd[i]);
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 14);
}

#[test]
fn k1207i_loops_at_pose_37() {
    let r = robot("fixtures/robots/k1207i.toml", None);
    let chain = &r.chain;
    let home = &r.configurations["home"];
    let task = Task::new(TaskKind::Pose, pose37());
    let trace = TraceOptions::default();
    let a = find_loops(
        chain,
        &task,
        Some(home),
        &trace,
        &LoopSearchOptions { seed: 1, starts: 24, ..Default::default() },
    )
    .unwrap();
    let b = find_loops(
        chain,
        &task,
        None,
        &trace,
        &LoopSearchOptions { seed: 5, starts: 24, ..Default::default() },
    )
    .unwrap();
    assert!(!a.is_empty());
    assert_eq!(a.len(), b.len(), "seed 1 found {} loops, seed 5 {}", a.len(), b.len());
    for la in &a {
        assert!(la.closed);
        let near = b.iter().any(|lb| distance_to_loop(chain, lb, &la.points[0], &trace).unwrap() < 1e-6);
        assert!(near, "a loop of seed 1 is not among seed 5's");
    }
    // o_1 and o_7 are constant along every loop.
    for j in [1, 7] {
        let c = ObjectError::new(chain, j, 0.1);
        for lp in &a {
            let vals: Vec<f64> =
                lp.points.iter().map(|q| c.value(&Frames::at(chain, q).unwrap(), q)).collect();
            let (lo, hi) =
                vals.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
            assert!(hi - lo <= 1e-12 * hi.max(1e-12), "o_{j} varies by {} along a loop", hi - lo);
        }
    }
    let mut report = String::new();
    for (k, lp) in a.iter().enumerate() {
        report += &format!("loop {k}: length {:.4}, {} points; ", lp.length, lp.points.len());
    }
    for j in 2..=5 {
        let c = ObjectError::new(chain, j, 0.1);
        let ex = self_motion_extrema(chain, a.clone(), &c, &ExtremaOptions::default()).unwrap();
        let fr: Vec<String> = ex.loops.iter().map(|l| format!("{:.4}", l.feasible_fraction)).collect();
        let (w, be) = (ex.worst.clone().unwrap(), ex.best.clone().unwrap());
        // Gradient projection from home finds feasible local extrema: the global ones are at least as extreme.
        let gw = optimize(
            chain,
            &task,
            &c,
            home,
            &GpOptions { direction: Direction::Worst, ..GpOptions::default() },
        )
        .unwrap();
        let gb = optimize(chain, &task, &c, home, &GpOptions::default()).unwrap();
        assert!(
            w.value >= gw.value * (1.0 - 1e-9),
            "o_{j}: global worst {} < GP worst {}",
            w.value,
            gw.value
        );
        assert!(
            be.value <= gb.value * (1.0 + 1e-9),
            "o_{j}: global best {} > GP best {}",
            be.value,
            gb.value
        );
        assert!(chain.within_limits(&w.q) && chain.within_limits(&be.q));
        report += &format!(
            "\n o_{j}: feasible fractions {fr:?}, global worst {:.6e} (at limit {}), best {:.6e} (at limit {}), ratio {:.1}; GP from home: worst {:.6e} ({}), best {:.6e} ({})",
            w.value, w.at_limit, be.value, be.at_limit, w.value / be.value, gw.value, gw.stop.as_str(), gb.value, gb.stop.as_str()
        );
    }
    println!("K-1207i at (37): {} loops; {report}", a.len());
}

/// One mounting azimuth: the extrema found and the brute-force oracle's.
struct Mounting {
    azimuth: f64,
    worst: f64,
    best: f64,
    max: f64,
    min: f64,
}

/// The K-1207i mountings of `faultline paper` (Sec. VI-B): joint 1 free-swinging under
/// gravity in the base's xy plane at each azimuth, the all-links path-length cost, over the
/// loops at (37). Per azimuth, the worst and best found by [`self_motion_extrema`] and the
/// max and min of a dense brute-force scan of the same loops (every loop retraced with a
/// 1e-3 step), the oracle.
fn mountings_against_brute_force(azimuths: &[f64]) -> Vec<Mounting> {
    use faultline_failures::FreeSwinging;
    use faultline_measures::PhiKind;
    use faultline_moments::{link_moments, MeshPolicy, Weighting};
    use faultline_redundancy::{trace_loop, wrap_into_limits, CostMeasure, FailureCost};
    use nalgebra::Vector3;

    let r = robot("fixtures/robots/k1207i-solids.toml", None);
    let chain = &r.chain;
    let task = Task::new(TaskKind::Pose, pose37());
    let trace = TraceOptions::default();
    let loops =
        find_loops(chain, &task, Some(&r.configurations["pose37"]), &trace, &LoopSearchOptions::default())
            .unwrap();
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let fine = TraceOptions { initial_step: 1e-3, max_step: 1e-3, max_turn: 0.01, ..trace };
    let dense: Vec<Vec<f64>> = loops
        .iter()
        .flat_map(|l| trace_loop(chain, &task, &l.points[0], &fine).unwrap().points)
        .filter_map(|q| wrap_into_limits(chain, &q))
        .collect();
    azimuths
        .iter()
        .map(|&az| {
            let a = az.to_radians();
            let g = Vector3::new(-9.81 * a.cos(), -9.81 * a.sin(), 0.0);
            let model = FreeSwinging::from_chain(chain, g).unwrap().only(0).unwrap();
            let cost = FailureCost::single(
                Box::new(model),
                PhiKind::PathLength,
                moments.clone(),
                CostMeasure::AllLinks,
                0,
            )
            .unwrap();
            let e = self_motion_extrema(chain, loops.clone(), &cost, &ExtremaOptions::default()).unwrap();
            let values: Vec<f64> =
                dense.iter().map(|q| cost.value(&Frames::at(chain, q).unwrap(), q)).collect();
            let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let min = values.iter().copied().fold(f64::INFINITY, f64::min);
            Mounting { azimuth: az, worst: e.worst.unwrap().value, best: e.best.unwrap().value, max, min }
        })
        .collect()
}

/// Regression (`faultline paper`, the K-1207i mountings at azimuths 220°, 280°, 290°): a
/// free-swinging joint 1 falls the shorter way, to q̃_1 → ±π as its outboard centre of mass
/// passes straight over the axis, and one way (+π) meets the stop at 3.141 rad while the
/// other (−π) does not, so δ̂_1 jumps along the loop there (0.0726 ↔ 0.0570 m² at 220°).
/// The bracketed "local maximum" closes in on the jump from both sides; the refinement
/// reported its last iterate, the low side or the high one by chance (an ulp of libm's
/// atan2 flipped the reported worst at all three). The worst over the loops must match a
/// dense brute-force scan of the same loops.
#[test]
fn extremum_bracketing_a_jump_reports_the_high_side_k1207i_mountings() {
    for Mounting { azimuth: az, worst, max, .. } in mountings_against_brute_force(&[220.0, 280.0, 290.0]) {
        // the scan's points lie up to a step from the jump, where δ̂_1 changes by < 1e-4 m²
        assert!(
            worst >= max - 1e-9 && worst <= max + 1e-4,
            "azimuth {az}°: reported worst {worst}, brute force {max}"
        );
    }
}

/// Regression (`faultline paper`, the K-1207i mounting at azimuth 300°): δ̂_1 jumps down
/// along loop 0 (arc ≈ 3.79) with ∇f·t of one sign on both sides, so no bracket holds the
/// jump and the best was reported 0.003293 against a brute-force minimum of 0.002873
/// (+15 %). Every segment is now checked for a jump. The worst and the best at every 10°
/// of azimuth must match the brute-force scan.
#[test]
fn unbracketed_jump_reports_its_low_side_k1207i_mountings() {
    let azimuths: Vec<f64> = (0..36).map(|i| 10.0 * i as f64).collect();
    for Mounting { azimuth: az, worst, best, max, min } in mountings_against_brute_force(&azimuths) {
        assert!(
            best <= min + 1e-9 && best >= min - 1e-4,
            "azimuth {az}°: reported best {best}, brute force {min}"
        );
        assert!(
            worst >= max - 1e-9 && worst <= max + 1e-4,
            "azimuth {az}°: reported worst {worst}, brute force {max}"
        );
    }
}
