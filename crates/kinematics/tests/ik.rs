//! Inverse kinematics: reaches reachable poses within limits, reports unreachable ones.

use faultline_kinematics::strategies::chain_and_q;
use faultline_kinematics::{dh_chain, solve_ik, DhLink, Frames, IkOptions, IkProblem, KinematicsError};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// The paper's hand pose (37) for the K-1207i.
#[cfg(feature = "dh-file")]
fn pose37() -> Isometry3<f64> {
    use nalgebra::{Matrix3, Rotation3};
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    Isometry3::from_parts(
        Translation3::new(-0.25, -0.60, 0.0),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

#[cfg(feature = "dh-file")]
#[test]
fn k1207i_reaches_pose_37_within_limits() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/k1207i.toml");
    let robot = faultline_kinematics::load_dh_file(&path).unwrap();
    let start = robot.settings.configurations["home"].clone();
    let sol = solve_ik(&robot.chain, &pose37(), &start, &IkOptions::default()).unwrap();
    assert!(robot.chain.within_limits(&sol.q));
    let f = Frames::at(&robot.chain, &sol.q).unwrap();
    let e = faultline_kinematics::pose_error(f.tool_pose(), &pose37());
    assert!(e.norm() < 1e-8, "{e}");
}

#[test]
fn unreachable_pose_reports_residual() {
    let chain = dh_chain("planar", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
    let goal = Isometry3::translation(5.0, 0.0, 0.0);
    let opts = IkOptions { position_only: true, ..IkOptions::default() };
    match solve_ik(&chain, &goal, &[0.1, 0.2, 0.3], &opts) {
        Err(KinematicsError::Unreachable { position_residual, best_q, .. }) => {
            assert!((position_residual - 2.0).abs() < 1e-3, "{position_residual}");
            assert_eq!(best_q.len(), 3);
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

#[test]
fn ik_rejects_bad_start() {
    let chain = dh_chain("planar", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let goal = Isometry3::translation(1.0, 1.0, 0.0);
    assert!(matches!(
        solve_ik(&chain, &goal, &[f64::NAN, 0.0], &IkOptions::default()),
        Err(KinematicsError::NonFinite { joint: 1, .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, max_global_rejects: 1_000_000, ..ProptestConfig::default() })]
    /// Any position FK produces is reached from a nearby start where the chain is not
    /// near-singular there (position rows of J with smallest singular value > 0.05).
    #[test]
    fn reaches_poses_that_fk_produced((chain, q) in chain_and_q(3, 8), dq in proptest::collection::vec(-0.2..0.2f64, 8)) {
        let f0 = Frames::at(&chain, &q).unwrap();
        let jac = f0.tool_jacobian();
        let jp = jac.rows(0, 3).into_owned();
        let smin = jp.svd(false, false).singular_values.min();
        prop_assume!(smin > 0.05);
        let goal = f0.tool_pose();
        let start: Vec<f64> = q.iter().zip(&dq).map(|(a, b)| a + b).collect();
        let opts = IkOptions { position_only: true, max_iterations: 2000, ..IkOptions::default() };
        let sol = solve_ik(&chain, goal, &start, &opts);
        prop_assert!(sol.is_ok(), "{sol:?}");
        let f = Frames::at(&chain, &sol.unwrap().q).unwrap();
        prop_assert!((f.tool_pose().translation.vector - goal.translation.vector).norm() < 1e-8);
    }
}

#[test]
fn rotation_helpers_are_consistent() {
    let r = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.3);
    let a = Isometry3::from_parts(Translation3::identity(), r);
    let e = faultline_kinematics::pose_error(&Isometry3::identity(), &a);
    assert!((e.fixed_rows::<3>(3) - Vector3::new(0.0, 0.3, 0.0)).norm() < 1e-14);
}

/// A non-finite target (or unusable settings) was reported as a non-finite value of
/// joint 1, which the caller never gave; it is now its own error kind.
#[test]
fn non_finite_target_or_bad_options_are_invalid_requests() {
    let chain = dh_chain("planar", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let nan_goal = Isometry3::translation(f64::NAN, 1.0, 0.0);
    assert!(matches!(
        solve_ik(&chain, &nan_goal, &[0.1, 0.2], &IkOptions::default()),
        Err(KinematicsError::InvalidIkRequest { problem: IkProblem::TargetNotFinite { translation, .. } })
            if translation[0].is_nan()
    ));
    let goal = Isometry3::translation(1.0, 1.0, 0.0);
    let max_step = |p: &IkProblem| matches!(p, IkProblem::MaxStep { .. });
    let damping = |p: &IkProblem| matches!(p, IkProblem::Damping { value } if value.is_infinite());
    let position = |p: &IkProblem| matches!(p, IkProblem::Tolerance { option: "position_tolerance", value } if *value == -1.0);
    let orientation =
        |p: &IkProblem| matches!(p, IkProblem::Tolerance { option: "orientation_tolerance", .. });
    type Expected<'a> = &'a dyn Fn(&IkProblem) -> bool;
    let cases: [(IkOptions, Expected); 5] = [
        (IkOptions { max_step: f64::NAN, ..IkOptions::default() }, &max_step),
        (IkOptions { max_step: 0.0, ..IkOptions::default() }, &max_step),
        (IkOptions { damping: f64::INFINITY, ..IkOptions::default() }, &damping),
        (IkOptions { position_tolerance: -1.0, ..IkOptions::default() }, &position),
        (IkOptions { orientation_tolerance: f64::NAN, ..IkOptions::default() }, &orientation),
    ];
    for (opts, expected) in cases {
        match solve_ik(&chain, &goal, &[0.1, 0.2], &opts) {
            Err(KinematicsError::InvalidIkRequest { problem }) => {
                assert!(expected(&problem), "{opts:?}: {problem:?}")
            }
            other => panic!("{opts:?}: expected InvalidIkRequest, got {other:?}"),
        }
    }
}

/// From q = 0 (outside the K-1207i's joint-2 limits, clamped) plain DLS stalls short of
/// pose (37); random restarts inside the limits reach it, repeatably for a seed.
#[cfg(feature = "dh-file")]
#[test]
fn restarts_reach_pose_37_from_a_bad_start() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/k1207i.toml");
    let robot = faultline_kinematics::load_dh_file(&path).unwrap();
    let zeros = [0.0; 7];
    assert!(matches!(
        solve_ik(&robot.chain, &pose37(), &zeros, &IkOptions::default()),
        Err(KinematicsError::Unreachable { .. })
    ));
    let restarts = || {
        faultline_kinematics::solve_ik_restarts(
            &robot.chain,
            &pose37(),
            &zeros,
            &IkOptions::default(),
            100,
            7,
        )
        .unwrap()
    };
    let (a, b) = (restarts(), restarts());
    assert_eq!(a, b);
    assert!(robot.chain.within_limits(&a.q));
    let f = Frames::at(&robot.chain, &a.q).unwrap();
    assert!(faultline_kinematics::pose_error(f.tool_pose(), &pose37()).norm() < 1e-8);
    // An unreachable pose still fails, with the best residual of all attempts.
    let far = Isometry3::translation(5.0, 0.0, 0.0);
    match faultline_kinematics::solve_ik_restarts(&robot.chain, &far, &zeros, &IkOptions::default(), 5, 7) {
        Err(KinematicsError::Unreachable { position_residual, .. }) => assert!(position_residual > 3.0),
        other => panic!("expected Unreachable, got {other:?}"),
    }
}
