//! Numerical robustness (issue 11, item 5): singular and near-singular configurations, an
//! axis parallel to gravity, the centre of mass on the axis, n = 1000 chains, millimetre
//! and kilometre scales, values near the input bounds. Every outcome is either a typed
//! error or a result whose every number is finite — and, where an oracle exists, right:
//! the scale laws (δ̂ ∝ s², q̃ invariant), central differences, closed forms.

use faultline_composite::JointErrors;
use faultline_failures::{Calibration, FailureModel, FailureScratch, FailuresError, FreeSwinging, Status};
use faultline_kinematics::rng::{random_dh_links, SeededRng};
use faultline_kinematics::{
    chain::MAX_LENGTH, dh_chain, solve_ik, Chain, DhLink, Frames, IkOptions, JointKind, KinematicsError,
    Limits,
};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, EuclideanDistance, MeasureScratch, Measures, PathLength,
    Phi, PhiKind,
};
use faultline_moments::Moments;
use faultline_redundancy::{
    optimize, CostMeasure, Direction, FailureCost, GpOptions, Manipulability, RedundancyError, StopReason,
    Task, TaskKind,
};
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

/// The workspace's random D-H links ([`random_dh_links`], a and d in ±`s` m) seeded `seed`,
/// every fifth joint prismatic unless `revolute_only`, then per joint a configuration value
/// and the link's physical moments, every length and position scaled by `s`.
fn random_arm(n: usize, seed: u64, s: f64, revolute_only: bool) -> (Chain, Vec<Moments>, Vec<f64>) {
    let mut rng = SeededRng::xorshift(seed | 1);
    let mut links = random_dh_links(&mut rng, n, s);
    let mut q = Vec::with_capacity(n);
    let mut moments = vec![Moments::default()];
    for (i, link) in links.iter_mut().enumerate() {
        let prismatic = !revolute_only && i % 5 == 4;
        if prismatic {
            link.kind = JointKind::Prismatic;
        }
        let qi = 3.0 * rng.signed();
        q.push(if prismatic { s * qi } else { qi });
        let c = Vector3::new(rng.signed(), rng.signed(), rng.signed()) * 0.3;
        let i_com = Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4));
        moments.push(Moments::from_inertial(1.0 + rng.signed().abs(), s * c, s * s * i_com));
    }
    (dh_chain("random", &links).unwrap(), moments, q)
}

/// Asserts every entry is finite, naming the quantity.
fn assert_finite(what: &str, values: &[f64]) {
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        panic!("{what}[{i}] = {} is not finite", values[i]);
    }
}

/// δ̂ and ∇δ̂ for all joints at q under calibration bounds (rad for revolute, m for prismatic).
fn measures_at(chain: &Chain, moments: &[Moments], q: &[f64], bounds: &[f64], phi: &dyn Phi) -> Measures {
    let n = chain.dof();
    let frames = Frames::at(chain, q).unwrap();
    let model = Calibration::new(bounds.to_vec()).unwrap();
    let (errors, _) = model.joint_errors(&frames).unwrap();
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    multi_object_gradients(&frames, moments, phi, &errors, &mut ws, &mut out).unwrap();
    out
}

/// Relative difference |a − b| / max(|b|, floor).
fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

// --- Millimetre and kilometre scales -------------------------------------------------------

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    /// Scaling every length by s (masses fixed) scales δ̂_i by s² (e_i ∝ s, Σ m e²), its
    /// revolute partials by s² and prismatic partials by s; with φ either shape. Checked at
    /// s = 10⁻³ (mm), 10³ (km) and 10⁵ against s = 1.
    #[test]
    fn delta_scales_as_length_squared(seed in any::<u64>(), n in 1usize..14, path in any::<bool>()) {
        let phi: &dyn Phi = if path { &PathLength } else { &EuclideanDistance };
        let (chain, moments, q) = random_arm(n, seed, 1.0, false);
        let bounds: Vec<f64> = (0..n).map(|i| 0.01 + 0.1 * (i % 3) as f64).collect();
        let unit = measures_at(&chain, &moments, &q, &bounds, phi);
        for s in [1e-3, 1e3, 1e5] {
            let (chain_s, moments_s, q_s) = random_arm(n, seed, s, false);
            let bounds_s: Vec<f64> = bounds
                .iter()
                .zip(&chain_s.joints)
                .map(|(b, j)| if j.kind == JointKind::Prismatic { s * b } else { *b })
                .collect();
            let m = measures_at(&chain_s, &moments_s, &q_s, &bounds_s, phi);
            assert_finite("δ̂", &m.value);
            assert_finite("∇δ̂", &m.gradient);
            let vmax = unit.value.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for i in 0..n {
                prop_assert!(rel(m.value[i] / (s * s), unit.value[i], 1e-12 * vmax.max(1e-300)) < 1e-9,
                    "s {s} δ̂_{} {} vs {}", i + 1, m.value[i] / (s * s), unit.value[i]);
            }
            let gmax = unit.gradient.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (k, (g_s, g)) in m.gradient.iter().zip(&unit.gradient).enumerate() {
                let j = k % n;
                let factor = if chain.joints[j].kind == JointKind::Prismatic { s } else { s * s };
                prop_assert!((g_s / factor - g).abs() <= 1e-8 * gmax.max(1e-300) + 1e-12 * g.abs(),
                    "s {s} ∂δ̂_{}/∂q_{}: {} vs {g}", k / n + 1, j + 1, g_s / factor);
            }
        }
    }

    /// A free-swinging revolute joint's rest angle and its gradient do not depend on the
    /// arm's size: q̃ and ∇q̃ at mm, km and 10⁵ m equal those at 1 m (a rotation's
    /// equilibrium depends on directions only).
    #[test]
    fn free_swinging_rest_angle_is_scale_free(seed in any::<u64>(), n in 1usize..14) {
        let g = Vector3::new(0.3, -9.7, 0.8);
        let (chain, moments, q) = random_arm(n, seed, 1.0, true);
        let model = FreeSwinging::new(&chain, moments, g).unwrap();
        let (unit, _) = model.joint_errors(&Frames::at(&chain, &q).unwrap()).unwrap();
        for s in [1e-3, 1e3, 1e5] {
            let (chain_s, moments_s, q_s) = random_arm(n, seed, s, true);
            let model_s = FreeSwinging::new(&chain_s, moments_s, g).unwrap();
            let (e, _) = model_s.joint_errors(&Frames::at(&chain_s, &q_s).unwrap()).unwrap();
            assert_finite("q̃", &e.value);
            assert_finite("∇q̃", &e.gradient);
            for i in 0..n {
                // the rest angle is an atan2 of moments: agreement to rounding unless near ±π
                let d = (e.value[i] - unit.value[i]).abs();
                prop_assert!(d < 1e-9 || (2.0 * std::f64::consts::PI - d).abs() < 1e-9,
                    "s {s} q̃_{}: {} vs {}", i + 1, e.value[i], unit.value[i]);
            }
        }
    }
}

/// The planar arm of Sec. V scaled to `s` metres per link, joint limits ±π.
fn planar(s: f64) -> Chain {
    let mut chain = dh_chain("planar3", &[DhLink::revolute(s, 0.0, 0.0); 3]).unwrap();
    for j in &mut chain.joints {
        j.limits = Some(Limits { lower: -3.0, upper: 3.0 });
    }
    chain
}

/// IK, gradient projection and self-motion tracing from 1 µm to 1000 km per link: the pose
/// the arm reaches at q is found again from another start, the manipulability optimum keeps
/// the hand, the self-motion loop closes. Regression: absolute tolerances (10⁻¹² m in the
/// tracer) could not be met by a 100 km arm ("predictor step fell below its minimum (a
/// singularity?)"); GP's absolute σ_min threshold called a micrometre arm singular at its
/// start, and its absolute gradient tolerance (10⁻¹⁰) "converged" a millimetre arm's
/// 10⁻¹⁰ cost after 0 iterations; all three now follow the arm's size
/// (`Chain::position_resolution`, `Chain::length_scale`, min(1, |f(start)|)).
#[test]
fn regression_absolute_tolerances_failed_at_large_and_tiny_scales() {
    use faultline_redundancy::{trace_loop, TraceOptions};
    let q = [0.4, -0.9, 1.2];
    for s in [1e-6, 1e-3, 1.0, 1e3, 1e5, 1e6] {
        let chain = planar(s);
        let floor = chain.position_resolution();
        let goal = *Frames::at(&chain, &q).unwrap().tool_pose();
        let opts = IkOptions { position_only: true, ..IkOptions::default() };
        let sol = solve_ik(&chain, &goal, &[0.1, -0.5, 0.7], &opts)
            .unwrap_or_else(|e| panic!("scale {s}: ik failed: {e}"));
        assert!(sol.position_residual <= 1e-9f64.max(floor), "scale {s}: residual {}", sol.position_residual);
        let task = Task::at(TaskKind::Plane, &chain, &q).unwrap();
        let r = optimize(
            &chain,
            &task,
            &Manipulability::new(TaskKind::Plane),
            &q,
            &GpOptions { direction: Direction::Worst, ..GpOptions::default() },
        )
        .unwrap_or_else(|e| panic!("scale {s}: optimize failed: {e}"));
        {
            assert!(
                r.value.is_finite() && r.value > r.start_value,
                "scale {s}: {} → {}",
                r.start_value,
                r.value
            );
            assert!(r.task_error <= 1e-11f64.max(floor), "scale {s}: task error {}", r.task_error);
            assert!(
                matches!(r.stop, StopReason::Converged | StopReason::JointLimit),
                "scale {s}: stop {:?}",
                r.stop
            );
            // the optimum of manipulability is scale-free in q: the same as at 1 m
            let unit = optimize(
                &planar(1.0),
                &Task::at(TaskKind::Plane, &planar(1.0), &q).unwrap(),
                &Manipulability::new(TaskKind::Plane),
                &q,
                &GpOptions { direction: Direction::Worst, ..GpOptions::default() },
            )
            .unwrap();
            for (a, b) in r.q.iter().zip(&unit.q) {
                assert!((a - b).abs() < 1e-5, "scale {s}: optimum {:?} vs {:?}", r.q, unit.q);
            }
        }
        let lp = trace_loop(&chain, &task, &q, &TraceOptions::default())
            .unwrap_or_else(|e| panic!("scale {s}: trace failed: {e}"));
        assert!(lp.closed, "scale {s}: loop not closed");
        for p in &lp.points {
            let e = task.error_norm(&Frames::at(&chain, p).unwrap());
            assert!(e <= 1e-12f64.max(floor), "scale {s}: loop point off the task by {e}");
        }
    }
}

// --- Singular and near-singular configurations --------------------------------------------

/// The planar arm stretched straight (its Jacobian loses rank) and within 10⁻¹² … 10⁻³ rad of
/// it: the measures are finite (they invert nothing); gradient projection either moves off
/// the singularity or stops with the typed `StopReason::Singular` / `RedundancyError::Singular`,
/// never with a NaN.
#[test]
fn stretched_arm_near_singular_gives_finite_or_typed_outcomes() {
    let chain = planar(1.0);
    let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
    let moments = vec![Moments::default(), bob, bob, bob];
    let mut outcomes = Vec::new();
    for eps in [0.0, 1e-12, 1e-9, 1e-6, 1e-3] {
        let q = [0.3, eps, -eps];
        let m = measures_at(&chain, &moments, &q, &[0.1; 3], &PathLength);
        assert_finite("δ̂", &m.value);
        assert_finite("∇δ̂", &m.gradient);
        let cost = FailureCost::new(
            Box::new(Calibration::uniform(3, 0.1).unwrap()),
            PhiKind::PathLength,
            moments.clone(),
            CostMeasure::AllLinks,
            vec![1.0; 3],
        )
        .unwrap();
        let task = Task::at(TaskKind::Plane, &chain, &q).unwrap();
        match optimize(&chain, &task, &cost, &q, &GpOptions::default()) {
            Ok(r) => {
                assert!(r.value.is_finite() && r.task_error.is_finite(), "eps {eps}: {r:?}");
                assert_finite("q", &r.q);
                outcomes.push(format!("{eps:e}: {:?}", r.stop));
            }
            Err(e @ RedundancyError::Singular { .. }) => outcomes.push(format!("{eps:e}: {e}")),
            Err(e) => panic!("eps {eps}: unexpected error {e}"),
        }
    }
    println!("{outcomes:#?}");
}

/// A pose beyond the reach of the arm is `Unreachable` with finite residuals; the closest
/// configuration (stretched, a singularity) is finite.
#[test]
fn unreachable_pose_is_typed_with_finite_residuals() {
    let chain = planar(1.0);
    let goal = nalgebra::Isometry3::translation(3.5, 0.0, 0.0);
    let opts = IkOptions { position_only: true, ..IkOptions::default() };
    match solve_ik(&chain, &goal, &[0.1, 0.1, 0.1], &opts) {
        Err(KinematicsError::Unreachable { position_residual, best_q, .. }) => {
            assert!((position_residual - 0.5).abs() < 1e-6, "residual {position_residual}");
            assert_finite("best q", &best_q);
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

// --- Axis parallel to gravity, centre of mass on the axis ---------------------------------

/// A one-link pendulum about z_0 (joint 1's axis) with its bob at (1, 0, 0) from the axis
/// and gravity tilted from the axis by `tilt` rad toward −y.
fn tilted_pendulum(tilt: f64) -> (Chain, FreeSwinging) {
    let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    let bob = Moments::from_inertial(2.0, Vector3::zeros(), Matrix3::zeros());
    let g = Vector3::new(0.0, -tilt.sin(), -tilt.cos()) * 9.81;
    let model = FreeSwinging::new(&chain, vec![Moments::default(), bob], g).unwrap();
    (chain, model)
}

/// Gravity exactly along the axis: neutral (q̃ = 0, ∇q̃ = 0). Tilted by 10⁻¹⁶ … 10⁻¹: either
/// neutral (below the tolerance) or the closed-form rest angle −π/2 − q (the bob, at angle q
/// in the x-y plane, falls to −y), with the closed-form gradient −1; never a NaN, and δ̂
/// and ∇δ̂ built on it finite.
#[test]
fn axis_parallel_and_nearly_parallel_to_gravity() {
    let q = [0.3];
    for tilt in [0.0, 1e-16, 1e-13, 1e-10, 1e-8, 1e-6, 1e-3, 1e-1] {
        let (chain, model) = tilted_pendulum(tilt);
        let frames = Frames::at(&chain, &q).unwrap();
        let (e, ws) = model.joint_errors(&frames).unwrap();
        assert_finite("q̃", &e.value);
        assert_finite("∇q̃", &e.gradient);
        match ws.status_of(0).unwrap() {
            Status::Neutral(_) => {
                assert_eq!((e.value[0], e.gradient[0]), (0.0, 0.0), "tilt {tilt}");
                assert!(tilt <= faultline_failures::DEFAULT_TOLERANCE, "tilt {tilt} called neutral");
            }
            Status::Settled => {
                let want = -std::f64::consts::FRAC_PI_2 - q[0];
                assert!((e.value[0] - want).abs() < 1e-9, "tilt {tilt}: q̃ {} vs {want}", e.value[0]);
                assert!((e.gradient[0] + 1.0).abs() < 1e-9, "tilt {tilt}: ∇q̃ {}", e.gradient[0]);
            }
            s => panic!("tilt {tilt}: status {s:?}"),
        }
        let bob = Moments::from_inertial(2.0, Vector3::zeros(), Matrix3::zeros());
        let mut mws = MeasureScratch::new(1);
        let mut out = Measures::new(1);
        multi_object_gradients(&frames, &[Moments::default(), bob], &PathLength, &e, &mut mws, &mut out)
            .unwrap();
        assert_finite("δ̂", &out.value);
        assert_finite("∇δ̂", &out.gradient);
    }
}

/// The outboard centre of mass on the axis (bob at the joint) and 10⁻¹⁵ … 10⁻² m off it:
/// neutral or the closed-form rest angle; a 2-link arm whose second link's COM sits on
/// joint 2's axis is neutral at joint 2 and settled at joint 1, all finite.
#[test]
fn centre_of_mass_on_and_near_the_axis() {
    let g = Vector3::new(0.0, -9.81, 0.0);
    for offset in [0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-2] {
        // one link of length `offset` with a point mass at its end: the COM is `offset` from the axis
        let chain = dh_chain("short", &[DhLink::revolute(offset, 0.0, 0.0)]).unwrap();
        let bob = Moments::from_inertial(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.1)),
        );
        let model = FreeSwinging::new(&chain, vec![Moments::default(), bob], g).unwrap();
        let (e, ws) = model.joint_errors(&Frames::at(&chain, &[0.3]).unwrap()).unwrap();
        assert_finite("q̃", &e.value);
        assert_finite("∇q̃", &e.gradient);
        match ws.status_of(0).unwrap() {
            Status::Neutral(_) => assert_eq!((e.value[0], e.gradient[0]), (0.0, 0.0)),
            Status::Settled => {
                let want = -std::f64::consts::FRAC_PI_2 - 0.3;
                assert!((e.value[0] - want).abs() < 1e-9, "offset {offset}: q̃ {} vs {want}", e.value[0]);
            }
            s => panic!("offset {offset}: status {s:?}"),
        }
        if offset == 0.0 {
            assert!(matches!(ws.status_of(0).unwrap(), Status::Neutral(_)));
        }
        if offset >= 1e-6 {
            assert_eq!(ws.status_of(0).unwrap(), Status::Settled, "offset {offset}");
        }
    }
    // two links, link 2's COM on joint 2's axis (a = 0, COM at the origin of frame 2 = on z_1)
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0), DhLink::revolute(0.0, 0.0, 0.0)]).unwrap();
    let m =
        Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.1)));
    let model = FreeSwinging::new(&chain, vec![Moments::default(), m, m], g).unwrap();
    let (e, ws) = model.joint_errors(&Frames::at(&chain, &[0.3, 0.2]).unwrap()).unwrap();
    assert_finite("∇q̃", &e.gradient);
    assert!(matches!(ws.status_of(1).unwrap(), Status::Neutral(_)));
    assert_eq!(ws.status_of(0).unwrap(), Status::Settled);
}

// --- n = 1000 and values near the bounds --------------------------------------------------

/// n = 1000: δ̂, ∇δ̂ and the free-swinging errors are finite, and a sample of ∇δ̂ entries
/// agrees with central differences of δ̂.
#[test]
fn thousand_joint_chain_is_finite_and_its_gradient_checks() {
    let n = 1000;
    let (chain, moments, q) = random_arm(n, 7, 1.0, false);
    let bounds = vec![0.05; n];
    let m = measures_at(&chain, &moments, &q, &bounds, &EuclideanDistance);
    assert_finite("δ̂", &m.value);
    assert_finite("∇δ̂", &m.gradient);
    let errors = JointErrors::new(bounds.clone(), vec![0.0; n * n]).unwrap();
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let mut x = q.clone();
    let scale = m.gradient.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    // δ̂_i at x with q_j set to `value`
    let mut delta_at = |i: usize, j: usize, value: f64| {
        x[j] = value;
        let frames = Frames::at(&chain, &x).unwrap();
        multi_object_measures(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        x[j] = q[j];
        out.value[i]
    };
    for &(i, j) in &[(0usize, 0usize), (0, 999), (500, 499), (500, 501), (998, 999), (3, 700)] {
        let h = 1e-6;
        let (plus, minus) = (delta_at(i, j, q[j] + h), delta_at(i, j, q[j] - h));
        let fd = (plus - minus) / (2.0 * h);
        let an = m.gradient[i * n + j];
        assert!(
            (fd - an).abs() <= 1e-6 * scale,
            "∂δ̂_{}/∂q_{}: {an} vs fd {fd} (scale {scale})",
            i + 1,
            j + 1
        );
    }
    let model = FreeSwinging::new(&chain, moments, Vector3::new(0.0, 0.0, -9.81)).unwrap();
    let frames = Frames::at(&chain, &q).unwrap();
    match model.joint_errors(&frames) {
        Ok((e, _)) => {
            assert_finite("q̃", &e.value);
            assert_finite("∇q̃", &e.gradient);
        }
        // a prismatic joint with no stop slides without end: typed
        Err(FailuresError::Unbounded { .. }) => {}
        Err(e) => panic!("free-swinging at n = 1000: {e}"),
    }
}

/// At the input bounds — every length 10⁶ m (`MAX_LENGTH`), masses 10⁹ kg, q near 10⁶ rad,
/// n = 1000 — δ̂ and ∇δ̂ are finite (≈ 10⁴¹ at most); one step past a bound is a typed error.
#[test]
fn values_at_the_input_bounds_stay_finite_and_past_them_are_typed() {
    let n = 1000;
    let links: Vec<DhLink> =
        (0..n).map(|i| DhLink::revolute(MAX_LENGTH, MAX_LENGTH * 0.5, 0.3 * i as f64)).collect();
    let chain = dh_chain("huge", &links).unwrap();
    let heavy = Moments::from_inertial(
        1e9,
        Vector3::new(MAX_LENGTH, 0.0, 0.0),
        Matrix3::identity() * 1e9 * MAX_LENGTH * MAX_LENGTH,
    );
    let moments: Vec<Moments> =
        std::iter::once(Moments::default()).chain(std::iter::repeat_n(heavy, n)).collect();
    let q: Vec<f64> = (0..n).map(|i| 1e6 - 0.37 * i as f64).collect();
    let m = measures_at(&chain, &moments, &q, &vec![1e6; n], &EuclideanDistance);
    assert_finite("δ̂", &m.value);
    assert_finite("∇δ̂", &m.gradient);
    let model = FreeSwinging::new(&chain, moments, Vector3::new(0.0, 0.0, -9.81)).unwrap();
    let (e, _) = model.joint_errors(&Frames::at(&chain, &q).unwrap()).unwrap();
    assert_finite("q̃", &e.value);
    assert_finite("∇q̃", &e.gradient);
    // past the bounds: typed
    assert!(matches!(
        dh_chain("too long", &[DhLink::revolute(MAX_LENGTH * 1.01, 0.0, 0.0)]),
        Err(KinematicsError::InvalidParameter { .. })
    ));
    let mut q_far = q.clone();
    q_far[0] = 2e6;
    assert!(matches!(Frames::at(&chain, &q_far), Err(KinematicsError::ValueTooLarge { .. })));
    assert!(Calibration::new(vec![1e7; n]).is_err());
}

/// Gravity of any representable size (10⁻³⁰⁰ … 10³⁰⁰ m/s²) gives the same rest angles as
/// 9.81 m/s²: only its direction matters, and nothing is squared into overflow.
#[test]
fn gravity_magnitude_changes_no_rest_angle() {
    let (chain, moments, q) = random_arm(12, 3, 1.0, true);
    let dir = Vector3::new(0.2, -0.3, -0.93).normalize();
    let frames = Frames::at(&chain, &q).unwrap();
    let (unit, _) =
        FreeSwinging::new(&chain, moments.clone(), dir * 9.81).unwrap().joint_errors(&frames).unwrap();
    for g in [1e-300, 1e-30, 1e30, 1e300] {
        let model = FreeSwinging::new(&chain, moments.clone(), dir * g).unwrap();
        let mut fws = FailureScratch::new(12);
        let mut e = JointErrors::zeros(12);
        model.evaluate(&frames, &mut fws, &mut e).unwrap();
        assert_finite("q̃", &e.value);
        assert_finite("∇q̃", &e.gradient);
        for (a, b) in e.value.iter().zip(&unit.value) {
            assert!((a - b).abs() < 1e-12, "g {g}: {a} vs {b}");
        }
        for (a, b) in e.gradient.iter().zip(&unit.gradient) {
            assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "g {g}: ∇ {a} vs {b}");
        }
    }
}

/// The best configuration for Σδ̂ (calibration errors, point masses at the link ends) does
/// not depend on the arm's size: from 10 µm to 100 km per link, gradient projection ends
/// where it ends at 1 m, with the cost scaled by s² (≈ 10⁻¹¹ at 10 µm: before the absolute
/// gradient tolerance followed |f|, that cost was "converged" at its start).
#[test]
fn failure_cost_optimum_is_the_same_at_every_scale() {
    let q = [0.4, -0.9, 1.2];
    let run = |s: f64| {
        let chain = planar(s);
        let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
        let cost = FailureCost::new(
            Box::new(Calibration::uniform(3, 0.1).unwrap()),
            PhiKind::Euclidean,
            vec![Moments::default(), bob, bob, bob],
            CostMeasure::AllLinks,
            vec![1.0; 3],
        )
        .unwrap();
        let task = Task::at(TaskKind::Plane, &chain, &q).unwrap();
        optimize(&chain, &task, &cost, &q, &GpOptions::default()).unwrap()
    };
    let unit = run(1.0);
    assert!(unit.iterations > 0 && unit.value < unit.start_value, "{unit:?}");
    for s in [1e-5, 1e-3, 1e3, 1e5] {
        let r = run(s);
        assert!(matches!(r.stop, StopReason::Converged | StopReason::JointLimit), "scale {s}: {:?}", r.stop);
        assert!(
            rel(r.value / (s * s), unit.value, 1e-300) < 1e-6,
            "scale {s}: {} vs {}",
            r.value / (s * s),
            unit.value
        );
        for (a, b) in r.q.iter().zip(&unit.q) {
            assert!((a - b).abs() < 1e-4, "scale {s}: {:?} vs {:?}", r.q, unit.q);
        }
    }
}
