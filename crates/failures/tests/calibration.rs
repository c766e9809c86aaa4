//! The calibration model: fixed bounds, zero gradient, typed errors for bad bounds.

mod common;

use common::fixture;
use faultline_composite::{Input, InputError, JointErrors, Quantity};
use faultline_failures::{Calibration, FailureModel, FailureScratch, FailuresError, Status};
use faultline_kinematics::Frames;
use proptest::prelude::*;

#[test]
fn bounds_are_the_errors_and_the_gradient_is_zero() {
    let robot = fixture("k1207i.toml");
    let model = Calibration::uniform(7, 0.1).unwrap();
    let frames = Frames::at(&robot.chain, &robot.configurations["home"]).unwrap();
    let (e, ws) = model.joint_errors(&frames).unwrap();
    assert_eq!(e.value, vec![0.1; 7]);
    assert!(e.gradient.iter().all(|g| *g == 0.0));
    assert!(ws.status.iter().all(|s| *s == Status::Bounded));
    assert_eq!(model.name(), "calibration");
    assert_eq!(e, JointErrors::new(vec![0.1; 7], vec![0.0; 49]).unwrap());
}

#[test]
fn bad_bounds_and_shapes_are_typed_errors() {
    assert!(matches!(
        Calibration::new(vec![0.1, -0.2]),
        Err(FailuresError::Input(InputError::Negative {
            quantity: Quantity::CalibrationBound,
            joint: 2,
            ..
        }))
    ));
    assert!(matches!(
        Calibration::new(vec![f64::NAN]),
        Err(FailuresError::Input(InputError::NonFinite {
            quantity: Quantity::CalibrationBound,
            joint: 1,
            ..
        }))
    ));
    assert!(matches!(
        Calibration::uniform(3, f64::INFINITY),
        Err(FailuresError::Input(InputError::NonFinite {
            quantity: Quantity::CalibrationBound,
            joint: 1,
            ..
        }))
    ));
    let robot = fixture("planar3.toml");
    let frames = Frames::at(&robot.chain, &[0.0; 3]).unwrap();
    let model = Calibration::uniform(2, 0.1).unwrap();
    let err = model.evaluate(&frames, &mut FailureScratch::new(2), &mut JointErrors::zeros(2)).unwrap_err();
    assert!(
        matches!(
            err,
            FailuresError::Input(InputError::WrongLength { input: Input::FramesQ, expected: 2, got: 3 })
        ),
        "{err}"
    );
    // a NaN q cannot reach the model: no Frames holds one (their constructors refuse it)
    assert!(Frames::at(&robot.chain, &[f64::NAN, 0.0, 0.0]).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(common::cases(32)))]

    /// Whatever the configuration, q̃ is the bound and ∇q̃ is zero; the workspace is reused.
    #[test]
    fn independent_of_configuration((chain, q) in faultline_kinematics::strategies::chain_and_q(1, 8), b in 0.0..1.0f64) {
        let n = chain.dof();
        let model = Calibration::uniform(n, b).unwrap();
        let frames = Frames::at(&chain, &q).unwrap();
        let mut ws = FailureScratch::new(n);
        let mut out = JointErrors::zeros(n);
        out.gradient.fill(7.0);
        model.evaluate(&frames, &mut ws, &mut out).unwrap();
        prop_assert!(out.value.iter().all(|v| *v == b));
        prop_assert!(out.gradient.iter().all(|v| *v == 0.0));
    }
}
