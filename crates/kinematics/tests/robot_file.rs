//! The D-H robot file and configuration parsing: good files load, bad input gets the
//! right typed error naming the file, link or joint.

use std::path::{Path, PathBuf};

use faultline_kinematics::strategies::{mutated, run_counted};
use proptest::prelude::*;

use faultline_kinematics::{
    parse_dh_robot, Item, KinematicsError, LoadOptions, ParameterProblem, Robot, RobotFileProblem,
};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots").join(name)
}

const GOOD: &str = r#"
name = "two"
[[link]]
a = 1.0
d = 0.0
alpha = 0.0
lower = -1.0
upper = 1.0
[[link]]
kind = "prismatic"
a = 0.0
d = 0.5
alpha = 0.0
"#;

#[test]
fn every_fixture_loads_with_home_inside_limits() {
    for (file, n) in [("planar3.toml", 3), ("k1207i.toml", 7), ("link12.toml", 12)] {
        let robot = Robot::load(&fixture(file), &LoadOptions::default()).unwrap();
        assert_eq!(robot.chain.dof(), n, "{file}");
        let home = robot.parse_q("home").unwrap();
        assert!(robot.chain.within_limits(&home), "{file}: home outside limits");
    }
}

#[test]
fn k1207i_carries_table_iii_masses_and_the_l() {
    let robot = Robot::load(&fixture("k1207i.toml"), &LoadOptions::default()).unwrap();
    let masses: Vec<f64> = robot.chain.bodies[1..].iter().map(|b| b.inertials[0].1.mass).collect();
    assert_eq!(masses, vec![19.051, 9.299, 11.113, 5.897, 4.536, 2.381, 0.325]);
    assert_eq!(robot.chain.bodies[7].objects.len(), 4);
    assert_eq!(robot.chain.joints[1].limits.unwrap().upper, -0.0543);
}

#[test]
fn defaults_name_joints_and_links() {
    let r = parse_dh_robot(GOOD, Path::new("two.toml")).unwrap();
    assert_eq!(r.chain.joints[1].name, "joint2");
    assert_eq!(r.chain.link_names().collect::<Vec<_>>(), vec!["link1", "link2"]);
    assert_eq!(r.settings.gravity, nalgebra::Vector3::new(0.0, 0.0, -9.81));
    assert!(r.chain.joints[1].limits.is_none());
}

fn err(text: &str) -> KinematicsError {
    parse_dh_robot(text, Path::new("bad.toml")).unwrap_err()
}

#[test]
fn malformed_toml_names_the_file() {
    let e = err("name = \"x\"\n[[link]]\na = ");
    assert!(
        matches!(&e, KinematicsError::Toml { path, line: Some(3), .. } if path == Path::new("bad.toml")),
        "{e:?}"
    );
    assert!(e.to_string().starts_with("bad.toml:3:"), "{e}");
    assert!(!e.to_string().contains('\n'), "{e}");
}

#[test]
fn missing_field_and_unknown_field_are_errors() {
    // a missing alpha: a TOML (serde) error
    assert!(matches!(err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\n"), KinematicsError::Toml { .. }));
    let e = err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nalfa = 1.0\n");
    assert!(
        matches!(&e, KinematicsError::UnknownKey { table, key, .. } if table == "link 1" && key == "alfa"),
        "{e}"
    );
    let e = err("name = \"x\"\ncolour = 1\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\n");
    assert!(matches!(&e, KinematicsError::UnknownKey { key, .. } if key == "colour"), "{e}");
    let e = err(
        "name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\n[link.inertial]\nmass = 1.0\nmas = 2.0\n",
    );
    assert!(
        matches!(&e, KinematicsError::UnknownKey { table, key, .. } if table == "link 1 inertial" && key == "mas"),
        "{e}"
    );
    // an unknown object key is still rejected (by serde)
    let e = err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\n[[link.objects]]\ntype = \"sphere\"\nradius = 1.0\nradios = 2.0\n");
    assert!(matches!(&e, KinematicsError::Toml { .. }), "{e}");
    assert!(matches!(
        err("name = \"x\"\n"),
        KinematicsError::Toml { .. } | KinematicsError::RobotFile { problem: RobotFileProblem::NoLinks, .. }
    ));
    assert!(matches!(
        err("name = \"x\"\nlink = []\n"),
        KinematicsError::RobotFile { problem: RobotFileProblem::NoLinks, .. }
    ));
}

#[test]
fn a_weighting_key_says_where_to_choose_it() {
    let e = err(&GOOD.replace("name = \"two\"", "name = \"two\"\nweighting = \"inertial\""));
    assert!(
        matches!(&e, KinematicsError::WeightingInRobotFile { path } if path == Path::new("bad.toml")),
        "{e}"
    );
    // a library error names the value, not a command-line flag
    assert!(e.to_string().contains("choose the weighting (geometry or inertial)"), "{e}");
    assert!(!e.to_string().contains("--"), "{e}");
}

#[test]
fn non_finite_gravity_is_an_error() {
    let e = err(&GOOD.replace("name = \"two\"", "name = \"two\"\ngravity = [0.0, nan, -9.81]"));
    assert!(
        matches!(&e, KinematicsError::RobotFile { problem: RobotFileProblem::GravityNotFinite { .. }, .. }),
        "{e}"
    );
}

#[test]
fn non_finite_parameter_names_the_link() {
    let e = err("name = \"x\"\n[[link]]\nname = \"upper_arm\"\na = nan\nd = 0.0\nalpha = 0.0\n");
    assert!(
        matches!(&e, KinematicsError::InvalidParameter {
            name, item: Item::Link, problem: ParameterProblem::DhNotFinite { parameter: "a", .. }, ..
        } if name == "upper_arm"),
        "{e}"
    );
    assert!(e.to_string().contains("link 'upper_arm': a = NaN is not finite"), "{e}");
}

#[test]
fn reversed_limits_name_the_joint() {
    let e = err("name = \"x\"\n[[link]]\njoint = \"shoulder\"\na = 1.0\nd = 0.0\nalpha = 0.0\nlower = 1.0\nupper = -1.0\n");
    assert!(
        matches!(&e, KinematicsError::InvalidParameter {
            name, item: Item::Joint, problem: ParameterProblem::LimitsInvalid { lower: 1.0, upper: -1.0 }, ..
        } if name == "shoulder"),
        "{e}"
    );
    let e = err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nlower = 1.0\n");
    assert!(
        matches!(
            &e,
            KinematicsError::InvalidParameter {
                item: Item::Joint,
                problem: ParameterProblem::HalfLimits,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn configuration_of_wrong_length_is_an_error() {
    // (the [configurations] table must come before the [[link]] tables it would otherwise end)
    let e = err(&GOOD.replace("name = \"two\"", "name = \"two\"\n[configurations]\nhome = [1.0]"));
    assert!(
        matches!(&e, KinematicsError::RobotFile { problem: RobotFileProblem::Configuration { name, source }, .. }
            if name == "home" && matches!(**source, KinematicsError::WrongLength { expected: 2, got: 1 })),
        "{e}"
    );
}

#[test]
fn missing_file_is_io_error_naming_it() {
    let e = Robot::load(Path::new("no/such/robot.toml"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(&e, KinematicsError::Io { path, .. } if path.ends_with("robot.toml")));
    let e = Robot::load(Path::new("robot.yaml"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(&e, KinematicsError::UnknownFileType { extension, .. } if extension == "yaml"), "{e}");
}

#[test]
fn parse_q_accepts_names_lists_and_rejects_bad_values() {
    let r =
        Robot::from_description(parse_dh_robot(GOOD, Path::new("two.toml")).unwrap(), Path::new("two.toml"));
    assert_eq!(r.parse_q("zeros").unwrap(), vec![0.0, 0.0]);
    assert_eq!(r.parse_q("home").unwrap(), vec![0.0, 0.0]);
    assert_eq!(r.parse_q(" 0.5, -1e-3 ").unwrap(), vec![0.5, -1e-3]);
    assert!(matches!(r.parse_q("0.5"), Err(KinematicsError::WrongLength { expected: 2, got: 1 })));
    assert!(
        matches!(r.parse_q("0.5,abc"), Err(KinematicsError::BadConfiguration { entry, .. }) if entry == "abc")
    );
    assert!(matches!(r.parse_q("sleep"), Err(KinematicsError::UnknownConfiguration { .. })));
    let e = r.parse_q("0.5,NaN").unwrap_err();
    assert!(matches!(&e, KinematicsError::NonFinite { joint: 2, name, .. } if name == "joint2"), "{e}");
    assert!(matches!(r.parse_q("inf,0"), Err(KinematicsError::NonFinite { joint: 1, .. })));
}

#[test]
fn frames_reject_bad_q() {
    let r = parse_dh_robot(GOOD, Path::new("two.toml")).unwrap();
    assert!(matches!(
        faultline_kinematics::Frames::at(&r.chain, &[0.0]),
        Err(KinematicsError::WrongLength { expected: 2, got: 1 })
    ));
    assert!(matches!(
        faultline_kinematics::Frames::at(&r.chain, &[f64::NAN, 0.0]),
        Err(KinematicsError::NonFinite { joint: 1, .. })
    ));
    let f = faultline_kinematics::Frames::at(&r.chain, &[0.0, 0.0]).unwrap();
    let mut jac = nalgebra::Matrix6xX::zeros(2);
    assert!(matches!(
        f.jacobian_into(3, &nalgebra::Point3::origin(), &mut jac),
        Err(KinematicsError::LinkOutOfRange { link: 3, n: 2 })
    ));
}

/// 256 cases (parsing a short file is cheap), so that the counted successes are many.
fn fuzz_config() -> ProptestConfig {
    ProptestConfig { source_file: Some(file!()), ..ProptestConfig::with_cases(256) }
}

/// Random text, and the K-1207i fixture with one to three bytes flipped, inserted or
/// deleted, never panic the robot-file parser; the mutated files (half the cases) often
/// still parse (an edit in a comment, a digit; about one in six), and at least a 32nd of
/// all cases must.
#[test]
fn random_or_mutated_text_never_panics() {
    let config = fuzz_config();
    let min = (config.cases as usize).div_ceil(32);
    let k1207i = std::fs::read_to_string(fixture("k1207i.toml")).unwrap();
    let strategy = prop_oneof![".{0,200}", mutated(k1207i)];
    run_counted("random_or_mutated_text_never_panics", config, strategy, min, |s| {
        Ok(usize::from(parse_dh_robot(&s, Path::new("fuzz.toml")).is_ok()))
    });
}

/// Truncations of a good file never panic; the cuts past its last table parse (at
/// least a tenth of the cases: the file is shorter than the 200-character range).
#[test]
fn truncated_file_never_panics() {
    let config = fuzz_config();
    let min = (config.cases as usize).div_ceil(10);
    run_counted("truncated_file_never_panics", config, 0usize..200, min, |cut| {
        let text: String = GOOD.chars().take(cut).collect();
        Ok(usize::from(parse_dh_robot(&text, Path::new("cut.toml")).is_ok()))
    });
}

/// One D-H link with the given extra TOML after its parameters.
fn one_link(extra: &str) -> String {
    format!("name = \"x\"\n[[link]]\nname = \"l1\"\na = 1.0\nd = 0.0\nalpha = 0.0\n{extra}")
}

/// Regression: a negative or non-positive-definite inertia tensor loaded and gave negative
/// inertias; it is a typed error naming the link, with the principal moments.
#[test]
fn negative_or_unphysical_inertia_is_an_error() {
    for inertia in [
        "[[-0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]", // negative principal moment
        "[[1.0, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]",  // 1.0 > 0.1 + 0.1: no rigid body
    ] {
        let e = err(&one_link(&format!("[link.inertial]\nmass = 1.0\ninertia = {inertia}\n")));
        assert!(
            matches!(&e, KinematicsError::InvalidParameter {
                name, problem: ParameterProblem::InertiaNotPhysical { .. }, ..
            } if name == "l1"),
            "{inertia}: {e}"
        );
    }
    // A thin rod (two equal moments, one zero) is physical.
    parse_dh_robot(
        &one_link("[link.inertial]\nmass = 1.0\ninertia = [[0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.0]]\n"),
        Path::new("ok.toml"),
    )
    .unwrap();
}

/// Regression: a negative object density loaded and gave negative masses.
#[test]
fn negative_density_is_an_error() {
    let e = err(&one_link("[[link.objects]]\ntype = \"sphere\"\nradius = 0.1\ndensity = -1.0\n"));
    assert!(
        matches!(
            &e,
            KinematicsError::InvalidParameter { problem: ParameterProblem::DensityInvalid { .. }, .. }
        ),
        "{e}"
    );
}

/// Regression: two D-H links (or joints) with the same name loaded silently.
#[test]
fn duplicate_link_or_joint_names_are_an_error() {
    let text = "name = \"x\"\n[[link]]\nname = \"l\"\na = 1.0\nd = 0.0\nalpha = 0.0\n[[link]]\nname = \"l\"\na = 1.0\nd = 0.0\nalpha = 0.0\n";
    let e = err(text);
    assert!(
        matches!(&e, KinematicsError::InvalidParameter { name, item: Item::Link, problem: ParameterProblem::DuplicateName, .. } if name == "l"),
        "{e}"
    );
    let text = "name = \"x\"\n[[link]]\njoint = \"j\"\na = 1.0\nd = 0.0\nalpha = 0.0\n[[link]]\njoint = \"j\"\na = 1.0\nd = 0.0\nalpha = 0.0\n";
    let e = err(text);
    assert!(
        matches!(&e, KinematicsError::InvalidParameter { name, item: Item::Joint, problem: ParameterProblem::DuplicateName, .. } if name == "j"),
        "{e}"
    );
}

/// Regression: a D-H length of 1e308 loaded and printed inf/NaN downstream.
#[test]
fn lengths_near_overflow_are_an_error() {
    let e = err("name = \"x\"\n[[link]]\na = 1e308\nd = 0.0\nalpha = 0.0\n");
    assert!(
        matches!(&e, KinematicsError::InvalidParameter { problem: ParameterProblem::TooLarge { .. }, .. }),
        "{e}"
    );
}

/// Regression: NaN in an object's point named neither the file nor the field.
#[test]
fn non_finite_object_numbers_name_the_file_link_object_and_field() {
    let e = err(&one_link(
        "[[link.objects]]\ntype = \"box\"\nsize = [0.1, 0.1, 0.1]\n[[link.objects]]\ntype = \"segment\"\nfrom = [0.0, nan, 0.0]\nto = [1.0, 0.0, 0.0]\n",
    ));
    assert!(
        matches!(&e, KinematicsError::InvalidParameter {
            name, problem: ParameterProblem::ObjectNotFinite { object: 2, .. }, ..
        } if name == "l1"),
        "{e}"
    );
    let text = e.to_string();
    assert!(text.contains("bad.toml") && text.contains("object 2") && text.contains("from/to"), "{text}");
}
