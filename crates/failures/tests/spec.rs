//! Failure spec strings: every form, and bad strings as typed errors.

mod common;

use common::fixture;
use faultline_composite::{InputError, Quantity};
use faultline_failures::{parse_failure, FailureSpec, FailuresError, SpecProblem, Status};
use faultline_kinematics::strategies::{mutated, run_counted};
use faultline_kinematics::Frames;
use proptest::prelude::*;

#[test]
fn every_form_parses() {
    use FailureSpec::*;
    assert_eq!(FailureSpec::parse("calibration:0.1").unwrap(), CalibrationUniform(0.1));
    assert_eq!(FailureSpec::parse(" calibration : 0.1, 0.2 ,0").unwrap(), Calibration(vec![0.1, 0.2, 0.0]));
    assert_eq!(FailureSpec::parse("locked:2=0.5").unwrap(), LockedJoints(vec![(2, 0.5)]));
    assert_eq!(FailureSpec::parse("locked:1=-0.5, 3=1e-1").unwrap(), LockedJoints(vec![(1, -0.5), (3, 0.1)]));
    assert_eq!(FailureSpec::parse("locked:-,0.3,-").unwrap(), Locked(vec![None, Some(0.3), None]));
    assert_eq!(FailureSpec::parse("locked:-0.3").unwrap(), Locked(vec![Some(-0.3)]));
    assert_eq!(FailureSpec::parse("free-swinging").unwrap(), FreeSwinging(None));
    assert_eq!(FailureSpec::parse("free_swinging:2").unwrap(), FreeSwinging(Some(2)));
    assert_eq!("free-swinging:3".parse::<FailureSpec>().unwrap(), FreeSwinging(Some(3)));
}

#[test]
fn bad_strings_are_typed_errors() {
    use SpecProblem::*;
    let nan = |t: &str| NotANumber { text: t.to_string() };
    let joint = |t: &str| NotAJoint { text: t.to_string() };
    let cases: Vec<(&str, SpecProblem)> = vec![
        ("", Empty),
        ("stuck", UnknownModel { name: "stuck".into() }),
        ("calibration", MissingArguments { model: "calibration" }),
        ("calibration:", nan("")),
        ("calibration:0.1,x", nan("x")),
        ("calibration:nan", nan("nan")),
        ("calibration:inf", nan("inf")),
        ("locked", MissingArguments { model: "locked" }),
        ("locked:", nan("")),
        ("locked:0=0.1", joint("0")),
        ("locked:x=0.1", joint("x")),
        ("locked:1=0.1,1=0.2", LockedTwice { joint: 1 }),
        ("locked:1=0.1,0.2", Mixed { item: "0.2".into() }),
        ("locked:-,-", LocksNothing),
        ("locked:nan,0.1", nan("nan")),
        ("locked:1=nan", nan("nan")),
        ("free-swinging:0", joint("0")),
        ("free-swinging:x", joint("x")),
        ("free-swinging:-1", joint("-1")),
    ];
    for (bad, want) in cases {
        match FailureSpec::parse(bad) {
            Err(FailuresError::BadSpec { spec, problem }) => {
                assert_eq!(spec, bad);
                assert_eq!(problem, want, "{bad}");
            }
            other => panic!("{bad}: expected BadSpec, got {other:?}"),
        }
        let err = FailureSpec::parse(bad).unwrap_err();
        assert!(err.to_string().contains("bad failure spec"), "{err}");
    }
    // A negative bound parses (it is a number) and is refused once, by the calibration
    // model itself, when the spec is built for a robot.
    let robot = fixture("planar3.toml");
    let err = parse_failure("calibration:-0.1", &robot).unwrap_err();
    assert!(
        matches!(
            err,
            FailuresError::Input(InputError::Negative { quantity: Quantity::CalibrationBound, joint: 1, .. })
        ),
        "{err}"
    );
}

#[test]
fn builds_against_the_robot() {
    let robot = fixture("planar3.toml");
    let frames = Frames::at(&robot.chain, &[0.0, 0.0, 0.0]).unwrap();
    let (e, _) = parse_failure("calibration:0.1,0.2,0.3", &robot).unwrap().joint_errors(&frames).unwrap();
    assert_eq!(e.value, vec![0.1, 0.2, 0.3]);
    let (e, _) = parse_failure("locked:3=0.25", &robot).unwrap().joint_errors(&frames).unwrap();
    assert_eq!(e.value, vec![0.0, 0.0, 0.25]);
    let (e, _) = parse_failure("locked:0.5,-,-", &robot).unwrap().joint_errors(&frames).unwrap();
    assert_eq!(e.value, vec![0.5, 0.0, 0.0]);
    let model = parse_failure("free-swinging", &robot).unwrap();
    assert_eq!(model.name(), "free-swinging");
    let (e, ws) = model.joint_errors(&frames).unwrap();
    assert!(e.value.iter().all(|v| (v + std::f64::consts::FRAC_PI_2).abs() < 1e-12));
    let (e, ws2) = parse_failure("free-swinging:2", &robot).unwrap().joint_errors(&frames).unwrap();
    assert_eq!(ws2.status, vec![Status::Healthy, ws.status[1], Status::Healthy]);
    assert_eq!(e.value[0], 0.0);

    let wrong = [("calibration:0.1,0.2", 3, 2), ("locked:0.1,-", 3, 2), ("locked:0.1,-,-,-", 3, 4)];
    for (spec, expected, got) in wrong {
        let err = parse_failure(spec, &robot).unwrap_err();
        assert!(
            matches!(&err, FailuresError::SpecLength { spec: s, expected: e, got: g }
                if s == spec && *e == expected && *g == got),
            "{spec}: {err}"
        );
    }
    for spec in ["locked:4=0.1", "free-swinging:4"] {
        let err = parse_failure(spec, &robot).unwrap_err();
        assert!(matches!(err, FailuresError::NoSuchJoint { joint: 4, n: 3 }), "{spec}: {err}");
    }
}

/// Regression: a per-joint list of the wrong length inside a failure spec was reported as
/// "per-joint values has 2 entries but the chain needs 7", naming no spec; the line now
/// quotes the spec as written and gives both counts.
#[test]
fn a_per_joint_list_of_the_wrong_length_names_the_spec() {
    let robot = fixture("k1207i.toml");
    assert_eq!(robot.chain.dof(), 7);
    let err = parse_failure("calibration:0.1,0.2", &robot).unwrap_err();
    assert_eq!(
        err.to_string(),
        "failure spec 'calibration:0.1,0.2': expected 7 values (one per joint), got 2"
    );
    let err = parse_failure(" locked:0.1, -,0.3 ", &robot).unwrap_err();
    assert_eq!(err.to_string(), "failure spec 'locked:0.1, -,0.3': expected 7 values (one per joint), got 3");
    // built from a parsed spec (no text kept), the spec is printed back in the same syntax
    let err = FailureSpec::Locked(vec![Some(0.5), None]).build(&robot).unwrap_err();
    assert_eq!(err.to_string(), "failure spec 'locked:0.5,-': expected 7 values (one per joint), got 2");
}

/// Every spec prints back as text that parses to the same spec.
#[test]
fn a_spec_prints_as_it_parses() {
    for text in [
        "calibration:0.1",
        "calibration:0.1,0.2,0",
        "locked:2=0.5,1=-0.25",
        "locked:-,0.3,-",
        "free-swinging",
        "free-swinging:2",
    ] {
        let spec = FailureSpec::parse(text).unwrap();
        assert_eq!(spec.to_string(), text);
        assert_eq!(FailureSpec::parse(&spec.to_string()).unwrap(), spec);
    }
}

/// Whether a parse got past the model name: it succeeded or failed on an argument.
fn past_the_model_name(result: &Result<FailureSpec, FailuresError>) -> bool {
    !matches!(
        result,
        Err(FailuresError::BadSpec { problem: SpecProblem::Empty | SpecProblem::UnknownModel { .. }, .. })
    )
}

/// No string panics the parser: it parses or gives a typed error (only `BadSpec` after a
/// known head). Inputs are arbitrary strings, a known head with a random tail, and valid
/// specs with one to three bytes flipped, inserted or deleted. The mutated specs that get
/// past the model name into the argument parser (they parse, or fail on an argument) are
/// counted over the run (about a third of the cases), and at least an eighth must, so the
/// value parsers are reached.
#[test]
fn arbitrary_strings_never_panic() {
    let config =
        ProptestConfig { source_file: Some(file!()), ..ProptestConfig::with_cases(common::cases(64)) };
    let min = (config.cases as usize).div_ceil(8);
    let valid = prop_oneof![
        mutated("calibration:0.1, 0.2, 0".to_string()),
        mutated("locked:1=-0.5, 3=1e-1".to_string()),
        mutated("locked:-,0.3,-".to_string()),
        mutated("free-swinging:2".to_string()),
    ];
    let strategy = ("\\PC{0,40}", "[-0-9.,=:a-z ]{0,20}", valid);
    run_counted("arbitrary_strings_never_panic", config, strategy, min, |(s, tail, valid)| {
        let _ = FailureSpec::parse(&s);
        for head in ["calibration:", "locked:", "free-swinging:"] {
            let result = FailureSpec::parse(&format!("{head}{tail}"));
            prop_assert!(
                matches!(result, Ok(_) | Err(FailuresError::BadSpec { .. })),
                "unexpected {result:?}"
            );
        }
        Ok(usize::from(past_the_model_name(&FailureSpec::parse(&valid))))
    });
}

/// Regression: `calibration:1e308` and `locked:1=1e308` built models whose φ overflowed,
/// and the CLI printed inf/NaN; both are typed errors naming the joint and the limit.
#[test]
fn values_near_overflow_are_typed_errors() {
    let robot = fixture("planar3.toml");
    for (spec, joint, quantity) in [
        ("calibration:1e308", 1, Quantity::CalibrationBound),
        ("calibration:0.1,2e6,0.1", 2, Quantity::CalibrationBound),
        ("locked:3=1e308", 3, Quantity::LockedValue),
        ("locked:-,-,-1e7", 3, Quantity::LockedValue),
    ] {
        let err = parse_failure(spec, &robot).unwrap_err();
        assert!(
            matches!(err, FailuresError::Input(InputError::TooLarge { quantity: q, joint: j, .. }) if q == quantity && j == joint),
            "{spec}: {err}"
        );
    }
    // The largest accepted value still gives finite errors.
    let frames = Frames::at(&robot.chain, &[0.0, 0.0, 0.0]).unwrap();
    let (e, _) = parse_failure("locked:1=1e6", &robot).unwrap().joint_errors(&frames).unwrap();
    assert!(e.value.iter().all(|v| v.is_finite()));
}
