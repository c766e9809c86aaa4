//! The trait and its helpers: a user-defined model, statuses, the failed configuration.

mod common;

use faultline_composite::{Input, InputError, JointErrors};
use faultline_failures::{
    failed_configuration, FailureModel, FailureScratch, FailuresError, Neutral, Result, Status, Stop,
};
use faultline_kinematics::Frames;

/// A user's own model: q̃_i = 0.1 sin q_i, written against the public trait only.
#[derive(Debug)]
struct Wobble(usize);

impl FailureModel for Wobble {
    fn name(&self) -> &str {
        "wobble"
    }
    fn dof(&self) -> usize {
        self.0
    }
    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()> {
        let n = self.0;
        ws.check(n)?;
        if frames.dof() != n {
            return Err(
                InputError::WrongLength { input: Input::FramesQ, expected: n, got: frames.dof() }.into()
            );
        }
        out.gradient.fill(0.0);
        for i in 0..n {
            out.value[i] = 0.1 * frames.q()[i].sin();
            out.gradient[i * n + i] = 0.1 * frames.q()[i].cos();
            ws.status[i] = Status::Bounded;
        }
        Ok(())
    }
}

#[test]
fn user_models_box_and_evaluate() {
    let robot = common::fixture("planar3.toml");
    let model: Box<dyn FailureModel> = Box::new(Wobble(3));
    let (e, ws) = model.joint_errors(&Frames::at(&robot.chain, &[0.0, 0.5, 1.0]).unwrap()).unwrap();
    assert!((e.value[1] - 0.1 * 0.5f64.sin()).abs() < 1e-15);
    assert_eq!(ws.status_of(2).unwrap(), Status::Bounded);
    assert!(matches!(
        ws.status_of(3),
        Err(FailuresError::Input(InputError::JointIndexOutOfRange { index: 3, n: 3 }))
    ));
    // A workspace made for another chain is refused at the door.
    let mut e = JointErrors::zeros(3);
    let frames = Frames::at(&robot.chain, &[0.0; 3]).unwrap();
    assert!(matches!(
        model.evaluate(&frames, &mut FailureScratch::new(2), &mut e),
        Err(FailuresError::Input(InputError::WrongLength { input: Input::Scratch, expected: 3, got: 2 }))
    ));
}

#[test]
fn statuses_name_themselves() {
    assert!(Status::Stop(Stop::Upper).hit_stop());
    assert!(!Status::Settled.hit_stop());
    assert!(Status::Neutral(Neutral::NoMass).is_neutral());
    assert_eq!(Status::Stop(Stop::Lower).as_str(), "stop-lower");
    assert_eq!(Status::Neutral(Neutral::CentreOnAxis).as_str(), "neutral-centre-on-axis");
    assert_eq!(FailureScratch::new(4).status, vec![Status::Healthy; 4]);
}

#[test]
fn failed_configuration_moves_one_joint() {
    let e = JointErrors { value: vec![0.0, -0.4, 0.0], gradient: vec![0.0; 9] };
    assert_eq!(failed_configuration(&[1.0, 1.0, 1.0], 1, &e).unwrap(), vec![1.0, 0.6, 1.0]);
    assert!(matches!(
        failed_configuration(&[1.0; 3], 3, &e),
        Err(FailuresError::Input(InputError::JointIndexOutOfRange { index: 3, n: 3 }))
    ));
    assert!(matches!(
        failed_configuration(&[1.0; 2], 1, &e),
        Err(FailuresError::Input(InputError::WrongLength { input: Input::JointErrors, expected: 2, got: 3 }))
    ));
}
