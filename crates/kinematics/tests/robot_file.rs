//! The D-H robot file and configuration parsing: good files load, bad input gets the
//! right typed error naming the file, link or joint.

use std::path::{Path, PathBuf};

use faultline_kinematics::{parse_dh_robot, KinematicsError, LoadOptions, Robot};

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
    assert_eq!(r.gravity, nalgebra::Vector3::new(0.0, 0.0, -9.81));
    assert!(r.chain.joints[1].limits.is_none());
}

fn err(text: &str) -> KinematicsError {
    parse_dh_robot(text, Path::new("bad.toml")).unwrap_err()
}

#[test]
fn malformed_toml_names_the_file() {
    let e = err("name = \"x\"\n[[link]]\na = ");
    assert!(matches!(&e, KinematicsError::RobotFile { path, .. } if path == Path::new("bad.toml")), "{e}");
    assert!(e.to_string().contains("bad.toml"));
}

#[test]
fn missing_field_and_unknown_field_are_errors() {
    assert!(matches!(err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\n"), KinematicsError::RobotFile { .. }));
    assert!(matches!(
        err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nalfa = 1.0\n"),
        KinematicsError::RobotFile { .. }
    ));
    assert!(matches!(err("name = \"x\"\n"), KinematicsError::RobotFile { .. }));
}

#[test]
fn non_finite_parameter_names_the_link() {
    let e = err("name = \"x\"\n[[link]]\nname = \"upper_arm\"\na = nan\nd = 0.0\nalpha = 0.0\n");
    assert!(matches!(&e, KinematicsError::InvalidParameter { name, .. } if name == "upper_arm"), "{e}");
}

#[test]
fn reversed_limits_name_the_joint() {
    let e = err("name = \"x\"\n[[link]]\njoint = \"shoulder\"\na = 1.0\nd = 0.0\nalpha = 0.0\nlower = 1.0\nupper = -1.0\n");
    assert!(
        matches!(&e, KinematicsError::InvalidParameter { name, item: "joint", .. } if name == "shoulder"),
        "{e}"
    );
    let e = err("name = \"x\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nlower = 1.0\n");
    assert!(matches!(&e, KinematicsError::InvalidParameter { item: "joint", .. }), "{e}");
}

#[test]
fn configuration_of_wrong_length_is_an_error() {
    let e = err(&format!("{GOOD}\n[configurations]\nhome = [1.0]\n")
        .replace("\n[configurations]", "")
        .replace("name = \"two\"", "name = \"two\"\n[configurations]\nhome = [1.0]"));
    assert!(matches!(&e, KinematicsError::RobotFile { message, .. } if message.contains("home")), "{e}");
}

#[test]
fn missing_file_is_io_error_naming_it() {
    let e = Robot::load(Path::new("no/such/robot.toml"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(&e, KinematicsError::Io { path, .. } if path.ends_with("robot.toml")));
    let e = Robot::load(Path::new("robot.yaml"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, KinematicsError::RobotFile { .. }));
}

#[test]
fn parse_q_accepts_names_lists_and_rejects_bad_values() {
    let mut r = parse_dh_robot(GOOD, Path::new("two.toml")).unwrap();
    r.ensure_home();
    assert_eq!(r.parse_q("zeros").unwrap(), vec![0.0, 0.0]);
    assert_eq!(r.parse_q("home").unwrap(), vec![0.0, 0.0]);
    assert_eq!(r.parse_q(" 0.5, -1e-3 ").unwrap(), vec![0.5, -1e-3]);
    assert!(matches!(r.parse_q("0.5"), Err(KinematicsError::WrongLength { expected: 2, got: 1 })));
    assert!(matches!(r.parse_q("0.5,abc"), Err(KinematicsError::BadConfiguration { .. })));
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

proptest::proptest! {
    /// Random text never panics the robot-file parser.
    #[test]
    fn random_text_never_panics(s in ".{0,200}") {
        let _ = parse_dh_robot(&s, Path::new("fuzz.toml"));
    }
    /// Truncations of a good file never panic.
    #[test]
    fn truncated_file_never_panics(cut in 0usize..200) {
        let text: String = GOOD.chars().take(cut).collect();
        let _ = parse_dh_robot(&text, Path::new("cut.toml"));
    }
}
