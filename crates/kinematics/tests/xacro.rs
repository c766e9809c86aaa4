//! xacro files through the `xacro` command: `fixtures/robots/xacro-tests/arm.urdf.xacro`
//! with `upper_length=0.55` loads as the committed expansion `arm-upper-0.55.urdf` (made by
//! `xacro arm.urdf.xacro upper_length:=0.55`, xacro 2.2.0), and a command that does not
//! exist is the typed error naming `pip install xacro`.
//!
//! Needs xacro (`pip install xacro`: `xacro` on PATH, or `FAULTLINE_XACRO`); without it the
//! expansion test is skipped with a note, except under `FAULTLINE_CI=1`, where it fails.

use std::path::{Path, PathBuf};

use faultline_kinematics::{
    expand_xacro, expand_xacro_with, KinematicsError, LoadOptions, Robot, XacroProblem,
};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/xacro-tests")
}

fn available() -> bool {
    match expand_xacro(&dir().join("arm.urdf.xacro"), &[]) {
        Ok(_) => true,
        Err(KinematicsError::Xacro { problem: XacroProblem::NotInstalled { .. }, .. }) => {
            assert!(
                std::env::var("FAULTLINE_CI").as_deref() != Ok("1"),
                "FAULTLINE_CI=1 but the xacro command is missing (pip install xacro)"
            );
            eprintln!("xacro is not installed: the expansion test is skipped (pip install xacro)");
            false
        }
        Err(e) => panic!("xacro failed on the fixture: {e}"),
    }
}

#[test]
fn xacro_with_an_argument_equals_its_committed_expansion() {
    if !available() {
        return;
    }
    let options = LoadOptions { xacro_args: vec!["upper_length=0.55".into()], ..LoadOptions::default() };
    let from_xacro = Robot::load(&dir().join("arm.urdf.xacro"), &options).unwrap();
    let expanded = Robot::load(&dir().join("arm-upper-0.55.urdf"), &LoadOptions::default()).unwrap();
    assert_eq!(from_xacro.chain, expanded.chain);
    assert_eq!(from_xacro.configurations, expanded.configurations);
    // the argument reached the file: the elbow sits 0.55 m up, not at the default 0.4
    assert_eq!(from_xacro.chain.joints[1].before.translation.vector.z, 0.55);
    let default = Robot::load(&dir().join("arm.urdf.xacro"), &LoadOptions::default()).unwrap();
    assert_eq!(default.chain.joints[1].before.translation.vector.z, 0.4);
}

#[test]
fn a_missing_xacro_command_is_a_typed_error() {
    let err =
        expand_xacro_with("/nonexistent/xacro-command", &dir().join("arm.urdf.xacro"), &[]).unwrap_err();
    assert!(
        matches!(&err, KinematicsError::Xacro { problem: XacroProblem::NotInstalled { tried }, .. } if tried.contains("/nonexistent/xacro-command"))
    );
    let text = err.to_string();
    assert!(text.contains("arm.urdf.xacro") && text.contains("pip install xacro"), "{text}");
}

#[test]
fn a_malformed_argument_is_a_typed_error() {
    let err =
        expand_xacro_with("/nonexistent/xacro-command", &dir().join("arm.urdf.xacro"), &["no-equals".into()])
            .unwrap_err();
    assert!(matches!(err, KinematicsError::Xacro { problem: XacroProblem::BadArgument { .. }, .. }), "{err}");
}

/// The expanded URDF itself with xacro arguments: they would be ignored, so they are a typed
/// error naming the file and the arguments (no xacro command is needed to see it).
#[test]
fn xacro_arguments_for_a_file_that_is_not_xacro_are_a_typed_error() {
    let urdf = dir().join("arm-upper-0.55.urdf");
    let options = LoadOptions { xacro_args: vec!["upper_length=0.7".into()], ..Default::default() };
    match Robot::load(&urdf, &options) {
        Err(e @ KinematicsError::XacroArgumentsUnused { .. }) => {
            let text = e.to_string();
            assert!(text.contains("arm-upper-0.55.urdf") && text.contains("upper_length=0.7"), "{text}");
        }
        other => panic!("expected XacroArgumentsUnused, got {other:?}"),
    }
    // and without arguments it loads
    assert!(Robot::load(&urdf, &LoadOptions::default()).is_ok());
}
