//! The locked model: q̃_i = locked − q_i, ∂q̃_i/∂q_j = −δ_ij, free joints zero.

mod common;

use common::{cases, fd4};
use faultline_composite::{Input, InputError, JointErrors, Quantity};
use faultline_failures::{FailureModel, FailureScratch, FailuresError, Locked, Status};
use faultline_kinematics::Frames;
use proptest::prelude::*;

#[test]
fn locked_joint_error_and_free_joints() {
    let robot = common::fixture("planar3.toml");
    let model = Locked::single(3, 1, 0.5).unwrap();
    let frames = Frames::at(&robot.chain, &[0.1, 0.2, 0.3]).unwrap();
    let (e, ws) = model.joint_errors(&frames).unwrap();
    assert_eq!(e.value, vec![0.0, 0.3, 0.0]);
    assert_eq!(e.gradient, vec![0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(ws.status, vec![Status::Healthy, Status::Locked, Status::Healthy]);
    assert_eq!(model.name(), "locked");
}

#[test]
fn bad_locked_values_are_typed_errors() {
    assert!(matches!(
        Locked::single(3, 3, 0.1),
        Err(FailuresError::Input(InputError::JointIndexOutOfRange { index: 3, n: 3 }))
    ));
    assert!(matches!(
        Locked::new(vec![None, Some(f64::NAN)]),
        Err(FailuresError::Input(InputError::NonFinite { quantity: Quantity::LockedValue, joint: 2, .. }))
    ));
    let robot = common::fixture("planar3.toml");
    let frames = Frames::at(&robot.chain, &[0.0; 3]).unwrap();
    let model = Locked::single(4, 0, 0.0).unwrap();
    let err = model.evaluate(&frames, &mut FailureScratch::new(4), &mut JointErrors::zeros(4)).unwrap_err();
    assert!(
        matches!(
            err,
            FailuresError::Input(InputError::WrongLength { input: Input::FramesQ, expected: 4, got: 3 })
        ),
        "{err}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(32)))]

    /// Along any desired configuration, the gradient is −δ_ij (finite differences agree).
    #[test]
    fn gradient_is_minus_delta((chain, q) in faultline_kinematics::strategies::chain_and_q(1, 7),
                               pick in 0..7usize, v in -3.0..3.0f64) {
        let n = chain.dof();
        let j = pick % n + 1;
        let model = Locked::single(n, j - 1, v).unwrap();
        let (e, _) = model.joint_errors(&Frames::at(&chain, &q).unwrap()).unwrap();
        prop_assert_eq!(e.value[j - 1], v - q[j - 1]);
        let fd = fd4(&q, 1e-3, |x| Some(model.joint_errors(&Frames::at(&chain, x).unwrap()).unwrap().0.value[j - 1]))
            .unwrap();
        for k in 0..n {
            prop_assert!((e.gradient_row(j - 1)[k] - fd[k]).abs() < 1e-9);
            prop_assert_eq!(e.gradient_row(j - 1)[k], if k == j - 1 { -1.0 } else { 0.0 });
        }
    }
}
