//! Gradient projection: the planar arm of the paper's Sec. V against its closed-form
//! self-motion (two-link sub-problem), joint-limit saturation, random chains (no NaN,
//! limits kept, task kept, monotone), typed errors, and the Panda (6 × 7) where the
//! secondary criterion must actually move the arm.

mod common;

use common::{cases, panda, planar3, q_inside, SeededRng};
use faultline_kinematics::strategies::{chain_and_q, run_counted};
use faultline_kinematics::{Frames, Limits};
use faultline_redundancy::{
    optimize, ClosureCriterion, Criterion, Direction, GpOptions, JointLimitCriterion, RedundancyError,
    StopReason, Task, TaskKind,
};
use nalgebra::{DMatrix, Isometry3};
use proptest::prelude::*;

/// The paper's end point.
const END: (f64, f64) = (0.61, -1.92);

/// A smooth 2π-periodic criterion of the planar arm, independent of the crate's code.
pub fn wave() -> ClosureCriterion {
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

/// The closed-form self-motion of the planar 3R arm (unit links) to (x, y): for q1 and an
/// elbow sign, the 2-link sub-problem from the end of link 1.
pub fn planar_q(q1: f64, elbow: f64, p: (f64, f64)) -> Option<[f64; 3]> {
    let (wx, wy) = (p.0 - q1.cos(), p.1 - q1.sin());
    let d2 = wx * wx + wy * wy;
    let c3 = (d2 - 2.0) / 2.0;
    if !(-1.0..=1.0).contains(&c3) {
        return None;
    }
    let q3 = elbow * c3.acos();
    let q2 = wy.atan2(wx) - q1 - q3.sin().atan2(1.0 + q3.cos());
    Some([q1, q2, q3])
}

fn task_at_end() -> Task {
    Task::new(TaskKind::Plane, Isometry3::translation(END.0, END.1, 0.0))
}

/// f along the closed-form self-motion, as a function of q1 (fixed elbow).
fn f_of_q1(c: &dyn Criterion, q1: f64, elbow: f64) -> Option<f64> {
    let chain = planar3();
    planar_q(q1, elbow, END).map(|q| c.value(&Frames::at(&chain, &q).unwrap(), &q))
}

#[test]
fn planar_best_and_worst_are_critical_points_of_the_closed_form_self_motion() {
    let chain = planar3();
    let c = wave();
    let task = task_at_end();
    let mut checked = 0;
    for (q1, elbow) in [(-0.9, 1.0), (-0.5, -1.0), (-1.6, 1.0), (-0.2, 1.0), (-1.2, -1.0)] {
        let start = planar_q(q1, elbow, END).unwrap();
        for direction in [Direction::Best, Direction::Worst] {
            let r = optimize(&chain, &task, &c, &start, &GpOptions { direction, ..GpOptions::default() })
                .unwrap();
            assert_eq!(r.stop, StopReason::Converged, "{r:?}");
            assert!(r.task_error < 1e-10, "{}", r.task_error);
            match direction {
                Direction::Best => assert!(r.value <= r.start_value + 1e-15),
                Direction::Worst => assert!(r.value >= r.start_value - 1e-15),
            }
            // Oracle: df/dq1 along the closed-form self-motion vanishes at the result
            // (the elbow sign is the sign of q3; away from the straight elbow).
            let e = r.q[2].signum();
            assert_off_straight_elbow(r.q[2].abs() > 1e-3);
            let h = 1e-5;
            let d = (f_of_q1(&c, r.q[0] + h, e).unwrap() - f_of_q1(&c, r.q[0] - h, e).unwrap()) / (2.0 * h);
            assert!(d.abs() < 1e-7, "df/dq1 = {d} at {:?}", r.q);
            checked += 1;
        }
    }
    assert!(checked >= 8, "only {checked} cases checked");
}

fn assert_off_straight_elbow(b: bool) {
    assert!(b, "an optimum landed at the straight elbow, where q1 is no coordinate");
}

#[test]
fn planar_saturates_at_a_joint_limit_instead_of_clamping() {
    let mut chain = planar3();
    // Joint 1 may not go below -1.3: the unconstrained best of f = q1² + ... would.
    chain.joints[0].limits = Some(Limits { lower: -1.3, upper: 0.5 });
    let c = ClosureCriterion::new("q1", |q: &[f64]| q[0]).with_gradient(|q: &[f64], g: &mut [f64]| {
        g.copy_from_slice(&[1.0, 0.0, 0.0]);
        q[0]
    });
    let start = planar_q(-0.9, 1.0, END).unwrap();
    let r = optimize(&chain, &task_at_end(), &c, &start, &GpOptions::default()).unwrap();
    assert_eq!(r.stop, StopReason::JointLimit, "{r:?}");
    assert_eq!(r.active_limits, vec![1]);
    assert_eq!(r.q[0], -1.3);
    assert!(chain.within_limits(&r.q));
    assert!(r.task_error < 1e-10);
    // Oracle: the closed form reaches q1 = -1.3 on this elbow.
    let exact = planar_q(-1.3, 1.0, END).unwrap();
    for i in 0..3 {
        assert!((r.q[i] - exact[i]).abs() < 1e-8, "{:?} vs {exact:?}", r.q);
    }
}

#[test]
fn typed_errors_for_bad_input() {
    let chain = planar3();
    let c = wave();
    let pose = Task::at(TaskKind::Pose, &chain, &[0.1, 0.2, 0.3]).unwrap();
    assert!(matches!(
        optimize(&chain, &pose, &c, &[0.1, 0.2, 0.3], &GpOptions::default()),
        Err(RedundancyError::NoRedundancy { dof: 3, rows: 6, .. })
    ));
    let task = task_at_end();
    assert!(matches!(
        optimize(&chain, &task, &c, &[0.1, f64::NAN, 0.3], &GpOptions::default()),
        Err(RedundancyError::NonFinite { index: 2, .. })
    ));
    let far = Task::new(TaskKind::Plane, Isometry3::translation(5.0, 0.0, 0.0));
    assert!(matches!(
        optimize(&chain, &far, &c, &[0.1, 0.2, 0.3], &GpOptions::default()),
        Err(RedundancyError::Unreachable { .. })
    ));
    let constant = ClosureCriterion::new("one", |_q: &[f64]| 1.0);
    assert!(matches!(
        optimize(&chain, &task, &constant, &planar_q(-0.9, 1.0, END).unwrap(), &GpOptions::default()),
        Err(RedundancyError::ConstantCriterion { .. })
    ));
    let mut limited = planar3();
    limited.joints[1].limits = Some(Limits { lower: -1.0, upper: 1.0 });
    assert!(matches!(
        optimize(&limited, &task, &c, &[0.1, 2.0, 0.3], &GpOptions::default()),
        Err(RedundancyError::OutsideLimits { joint: 2, .. })
    ));
    let bad_target = Task::new(TaskKind::Plane, Isometry3::translation(f64::NAN, 0.0, 0.0));
    assert!(matches!(
        optimize(&chain, &bad_target, &c, &[0.1, 0.2, 0.3], &GpOptions::default()),
        Err(RedundancyError::NonFinite { .. })
    ));
    let nan = ClosureCriterion::new("nan", |_q: &[f64]| f64::NAN);
    assert!(matches!(
        optimize(&chain, &task, &nan, &planar_q(-0.9, 1.0, END).unwrap(), &GpOptions::default()),
        Err(RedundancyError::NonFiniteCriterion { .. })
    ));
}

/// Random chains with limits, position task, joint-limit criterion: no NaN, every result
/// inside the limits, on the task, and monotone in the right direction. A start where the
/// criterion is constant is a typed error and checks nothing else; at least 3/4 of the
/// cases must reach the optimizer's result.
#[test]
fn random_chains_keep_task_and_limits() {
    let config = ProptestConfig { source_file: Some(file!()), ..ProptestConfig::with_cases(cases(24)) };
    let min = (config.cases as usize * 3).div_ceil(4);
    let strategy = (chain_and_q(4, 8), any::<bool>());
    run_counted("random_chains_keep_task_and_limits", config, strategy, min, |((mut chain, q), worst)| {
        for (j, &v) in chain.joints.iter_mut().zip(&q) {
            j.limits = Some(Limits { lower: v - 1.0, upper: v + 0.7 });
        }
        let c = JointLimitCriterion::new(&chain).unwrap();
        let task = Task::at(TaskKind::Position, &chain, &q).unwrap();
        let direction = if worst { Direction::Worst } else { Direction::Best };
        let opts = GpOptions { direction, max_iterations: 300, ..GpOptions::default() };
        match optimize(&chain, &task, &c, &q, &opts) {
            Ok(r) => {
                prop_assert!(r.q.iter().all(|v| v.is_finite()) && r.value.is_finite());
                prop_assert!(chain.within_limits(&r.q));
                prop_assert!(r.task_error < 1e-9, "task error {}", r.task_error);
                prop_assert!(direction.sign() * (r.value - r.start_value) <= 1e-14);
                Ok(1)
            }
            Err(RedundancyError::ConstantCriterion { .. }) => Ok(0),
            Err(e) => Err(TestCaseError::fail(format!("unexpected error {e}"))),
        }
    });
}

/// StopReason-reason counts over random starts of the 7-DOF Panda (printed; run
/// with --nocapture to see them). Every run keeps the pose and the limits.
#[test]
fn panda_random_starts_stop_reasons() {
    let chain = panda();
    let c = ClosureCriterion::new("tilt", |q: &[f64]| (q[0] - 1.0).powi(2) + 0.5 * (q[2] + 0.4).powi(2))
        .with_gradient(|q: &[f64], g: &mut [f64]| {
            g.iter_mut().for_each(|x| *x = 0.0);
            g[0] = 2.0 * (q[0] - 1.0);
            g[2] = q[2] + 0.4;
            (q[0] - 1.0).powi(2) + 0.5 * (q[2] + 0.4).powi(2)
        });
    let mut rng = SeededRng::splitmix(7);
    let mut counts = std::collections::BTreeMap::new();
    let runs = 50;
    for _ in 0..runs {
        let q = q_inside(&mut rng, &chain, 0.05);
        let task = Task::at(TaskKind::Pose, &chain, &q).unwrap();
        let r = optimize(&chain, &task, &c, &q, &GpOptions::default()).unwrap();
        assert!(chain.within_limits(&r.q));
        assert!(r.task_error < 1e-9, "{}", r.task_error);
        assert!(r.value <= r.start_value);
        if r.stop == StopReason::MaxIterations || r.stop == StopReason::Stalled {
            println!(
                "{:?}: {} iterations, |Pg| {:e}, f {} -> {}, active {:?}",
                r.stop, r.iterations, r.projected_gradient_norm, r.start_value, r.value, r.active_limits
            );
        }
        *counts.entry(r.stop.as_str()).or_insert(0) += 1;
    }
    println!("panda stop reasons over {runs} random starts: {counts:?}");
    let good = counts.get("converged").unwrap_or(&0) + counts.get("joint-limit").unwrap_or(&0);
    assert!(good >= runs * 9 / 10, "{counts:?}");
}

/// KDL's null-space optimiser once never moved a 6 × 7 arm: here the secondary criterion
/// must move the Panda by a lot while the hand pose holds. Oracle for stationarity: the
/// gradient projected with an independent full SVD of J (nalgebra) is ~0.
#[test]
fn panda_secondary_criterion_moves_the_arm() {
    let chain = panda();
    let start = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
    let task = Task::at(TaskKind::Pose, &chain, &start).unwrap();
    let c = ClosureCriterion::new("q1-to-0.8", |q: &[f64]| (q[0] - 0.8).powi(2)).with_gradient(
        |q: &[f64], g: &mut [f64]| {
            g.iter_mut().for_each(|x| *x = 0.0);
            g[0] = 2.0 * (q[0] - 0.8);
            (q[0] - 0.8).powi(2)
        },
    );
    let r = optimize(&chain, &task, &c, &start, &GpOptions::default()).unwrap();
    let moved = r.q.iter().zip(&start).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
    assert!(moved > 0.3, "the arm moved only {moved} rad");
    assert!(r.value < 0.5 * r.start_value, "{} -> {}", r.start_value, r.value);
    assert!(r.task_error < 1e-9);
    assert!(chain.within_limits(&r.q));
    let frames = Frames::at(&chain, &r.q).unwrap();
    let j = DMatrix::from_fn(6, 7, |a, b| frames.tool_jacobian()[(a, b)]);
    let svd = j.clone().svd(true, true);
    let pinv = svd.pseudo_inverse(1e-12).unwrap();
    let mut g = vec![0.0; 7];
    c.gradient(&frames, &r.q, &mut g);
    let g = nalgebra::DVector::from_vec(g);
    let pg = &g - &pinv * (&j * &g);
    if r.stop == StopReason::Converged {
        assert!(pg.norm() < 1e-7, "projected gradient {} (stop {:?})", pg.norm(), r.stop);
    } else {
        assert_eq!(r.stop, StopReason::JointLimit, "{r:?}");
    }
    println!(
        "panda: q1 {} -> {}, moved {moved:.3} rad, f {} -> {}, stop {:?}, {} iterations",
        start[0], r.q[0], r.start_value, r.value, r.stop, r.iterations
    );
}

/// StopReason-reason counts over seeded random 7-joint D-H chains (limits around a random start,
/// position task, joint-limit criterion; best and worst): printed with --nocapture. Every
/// run keeps its task and its limits, none returns NaN, and most end at an optimum.
#[test]
fn random_chain_stop_reasons() {
    use faultline_kinematics::rng::random_dh_links;
    use faultline_kinematics::{dh_chain, JointKind};
    let mut rng = SeededRng::splitmix(2026);
    let mut counts = std::collections::BTreeMap::new();
    let mut checked = 0;
    for k in 0..100 {
        let mut links = random_dh_links(&mut rng, 7, 1.0);
        for link in &mut links {
            if rng.uniform() < 0.2 {
                link.kind = JointKind::Prismatic;
            }
        }
        let mut chain = dh_chain("random", &links).unwrap();
        let q: Vec<f64> = (0..7).map(|_| 4.0 * rng.uniform() - 2.0).collect();
        for (j, &v) in chain.joints.iter_mut().zip(&q) {
            j.limits = Some(Limits { lower: v - 0.3 - rng.uniform(), upper: v + 0.3 + rng.uniform() });
        }
        let c = JointLimitCriterion::new(&chain).unwrap();
        let task = Task::at(TaskKind::Position, &chain, &q).unwrap();
        let direction = if k % 2 == 0 { Direction::Best } else { Direction::Worst };
        let r = match optimize(&chain, &task, &c, &q, &GpOptions { direction, ..GpOptions::default() }) {
            Ok(r) => r,
            Err(RedundancyError::ConstantCriterion { .. }) => continue,
            Err(e) => panic!("chain {k}: {e}"),
        };
        assert!(r.q.iter().all(|v| v.is_finite()) && r.value.is_finite());
        assert!(chain.within_limits(&r.q));
        assert!(r.task_error < 1e-9, "chain {k}: task error {}", r.task_error);
        assert!(direction.sign() * (r.value - r.start_value) <= 1e-14);
        *counts.entry(r.stop.as_str()).or_insert(0) += 1;
        checked += 1;
    }
    println!("random 7-joint chains, position task, joint-limit criterion: {counts:?} of {checked}");
    assert!(checked >= 90, "only {checked} chains checked");
    let good = counts.get("converged").unwrap_or(&0) + counts.get("joint-limit").unwrap_or(&0);
    assert!(good * 10 >= checked * 8, "{counts:?}");
}

/// The Liégeois rate q̇ = J⁺ẋ + (I − J⁺J)(−k∇f) against nalgebra's SVD pseudo-inverse on
/// the Panda away from singularities and limits: J q̇ = ẋ and the null part is −k P∇f.
#[test]
fn liegeois_rate_matches_an_svd_pseudo_inverse() {
    use faultline_redundancy::{gradient_projection_rate, GpScratch};
    use nalgebra::{DVector, Vector6};
    let chain = panda();
    let q = [0.1, -0.6, 0.2, -2.0, 0.3, 1.6, 0.5];
    let task = Task::at(TaskKind::Pose, &chain, &q).unwrap();
    let c = JointLimitCriterion::new(&chain).unwrap();
    let xdot = Vector6::new(0.05, -0.02, 0.01, 0.1, 0.0, -0.05);
    let k = 0.7;
    let mut ws = GpScratch::new(&chain);
    let mut rate = vec![0.0; 7];
    gradient_projection_rate(&chain, &task, &c, &q, &xdot, k, &GpOptions::default(), &mut ws, &mut rate)
        .unwrap();
    let f = Frames::at(&chain, &q).unwrap();
    let j = DMatrix::from_fn(6, 7, |a, b| f.tool_jacobian()[(a, b)]);
    let pinv = j.clone().svd(true, true).pseudo_inverse(1e-12).unwrap();
    let mut g = vec![0.0; 7];
    c.gradient(&f, &q, &mut g);
    let g = DVector::from_vec(g);
    let xd = DVector::from_column_slice(xdot.as_slice());
    let expect = &pinv * &xd - (&g - &pinv * (&j * &g)) * k;
    for i in 0..7 {
        assert!((rate[i] - expect[i]).abs() < 1e-10, "joint {}: {} vs {}", i + 1, rate[i], expect[i]);
    }
}

/// The other stop reasons: `Singular` at full reach (σ_min = 0), `MaxIterations` on a budget of one.
#[test]
fn singular_and_max_iterations_stops() {
    let chain = planar3();
    let c = wave();
    let reach = Task::new(TaskKind::Plane, Isometry3::translation(3.0, 0.0, 0.0));
    let r = optimize(&chain, &reach, &c, &[0.0, 0.0, 0.0], &GpOptions::default()).unwrap();
    assert_eq!(r.stop, StopReason::Singular);
    assert!(r.q.iter().all(|v| v.is_finite()));
    let start = planar_q(-0.9, 1.0, END).unwrap();
    let r = optimize(
        &chain,
        &task_at_end(),
        &c,
        &start,
        &GpOptions { max_iterations: 1, ..GpOptions::default() },
    )
    .unwrap();
    assert_eq!(r.stop, StopReason::MaxIterations);
    assert_eq!(r.iterations, 1);
    assert!(r.value < r.start_value);
}
