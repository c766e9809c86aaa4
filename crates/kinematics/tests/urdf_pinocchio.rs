//! The Panda URDF chain against Pinocchio 4.1.0 (`fixtures/reference/panda_pinocchio.json`):
//! joint axes, link poses, tip pose and tip Jacobian for 32 configurations, to 1e-9.

use std::path::{Path, PathBuf};

use faultline_kinematics::{Frames, KinematicsError, LoadOptions, Notice, Robot};
use nalgebra::{Isometry3, Matrix3, Vector3};
use serde_json::Value;

const TOL: f64 = 1e-9;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn panda_path() -> PathBuf {
    repo().join("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf")
}

fn reference() -> Value {
    let text = std::fs::read_to_string(repo().join("fixtures/reference/panda_pinocchio.json"))
        .expect("fixtures/reference/panda_pinocchio.json is readable");
    serde_json::from_str(&text).expect("reference JSON parses")
}

fn options(tip: Option<&str>) -> LoadOptions {
    LoadOptions { base: None, tip: tip.map(String::from), package_paths: vec![], xacro_args: vec![] }
}

fn vec3(v: &Value) -> Vector3<f64> {
    let a: Vec<f64> = serde_json::from_value(v.clone()).expect("a 3-vector");
    assert_eq!(a.len(), 3);
    Vector3::new(a[0], a[1], a[2])
}

fn mat3(v: &Value) -> Matrix3<f64> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).expect("a 3x3 matrix");
    assert_eq!(rows.len(), 3);
    Matrix3::from_fn(|r, c| rows[r][c])
}

fn close(what: &str, got: f64, want: f64) {
    assert!((got - want).abs() <= TOL, "{what}: got {got}, want {want} (diff {:e})", (got - want).abs());
}

fn close_v(what: &str, got: &Vector3<f64>, want: &Vector3<f64>) {
    for i in 0..3 {
        close(&format!("{what}[{i}]"), got[i], want[i]);
    }
}

fn close_m(what: &str, got: &Matrix3<f64>, want: &Matrix3<f64>) {
    for r in 0..3 {
        for c in 0..3 {
            close(&format!("{what}[{r}][{c}]"), got[(r, c)], want[(r, c)]);
        }
    }
}

fn rot(p: &Isometry3<f64>) -> Matrix3<f64> {
    p.rotation.to_rotation_matrix().into_inner()
}

#[test]
fn panda_hand_chain_matches_pinocchio() {
    let reference = reference();
    let robot = Robot::load(&panda_path(), &options(Some("panda_hand"))).expect("the Panda loads");
    let chain = &robot.chain;
    assert_eq!(chain.name, "panda");
    assert_eq!(reference["base"], "panda_link0");
    assert_eq!(reference["tip"], "panda_hand");
    assert_eq!(chain.bodies[0].name, "panda_link0");
    let joint_names: Vec<String> = serde_json::from_value(reference["joint_names"].clone()).unwrap();
    let link_names: Vec<String> = serde_json::from_value(reference["link_names"].clone()).unwrap();
    assert_eq!(chain.joints.iter().map(|j| j.name.clone()).collect::<Vec<_>>(), joint_names);
    assert_eq!(chain.link_names().map(String::from).collect::<Vec<_>>(), link_names);
    let lower: Vec<f64> = serde_json::from_value(reference["joint_lower"].clone()).unwrap();
    let upper: Vec<f64> = serde_json::from_value(reference["joint_upper"].clone()).unwrap();
    for (i, j) in chain.joints.iter().enumerate() {
        let l = j.limits.expect("Panda arm joints have limits");
        close(&format!("{} lower", j.name), l.lower, lower[i]);
        close(&format!("{} upper", j.name), l.upper, upper[i]);
    }
    assert_eq!(robot.gravity, vec3(&reference["gravity"]));

    let configs = reference["configurations"].as_array().expect("configurations");
    assert_eq!(configs.len(), 32);
    let mut frames = Frames::new(chain);
    for (c, config) in configs.iter().enumerate() {
        let q: Vec<f64> = serde_json::from_value(config["q"].clone()).unwrap();
        frames.update(chain, &q).unwrap();
        let joints = config["joints"].as_array().unwrap();
        assert_eq!(joints.len(), 7);
        for (i, j) in joints.iter().enumerate() {
            assert_eq!(j["joint"].as_u64(), Some(i as u64 + 1));
            let ax = &frames.axes()[i];
            close_v(&format!("config {c} joint {} point", i + 1), &ax.point.coords, &vec3(&j["axis_point"]));
            close_v(
                &format!("config {c} joint {} direction", i + 1),
                &ax.direction,
                &vec3(&j["axis_direction"]),
            );
        }
        let links = config["links"].as_array().unwrap();
        assert_eq!(links.len(), 7);
        for l in links {
            let k = l["link"].as_u64().unwrap() as usize;
            let pose = &frames.link_poses()[k];
            close_v(
                &format!("config {c} link {k} position"),
                &pose.translation.vector,
                &vec3(&l["position"]),
            );
            close_m(&format!("config {c} link {k} rotation"), &rot(pose), &mat3(&l["rotation"]));
        }
        close_v(
            &format!("config {c} tip position"),
            &frames.tool_pose().translation.vector,
            &vec3(&config["tip_position"]),
        );
        close_m(
            &format!("config {c} tip rotation"),
            &rot(frames.tool_pose()),
            &mat3(&config["tip_rotation"]),
        );
        let jac = frames.tool_jacobian();
        let rows: Vec<Vec<f64>> = serde_json::from_value(config["tip_jacobian"].clone()).unwrap();
        assert_eq!((jac.nrows(), jac.ncols()), (6, 7));
        assert_eq!(rows.len(), 6);
        for (r, row) in rows.iter().enumerate() {
            assert_eq!(row.len(), 7);
            for (col, &want) in row.iter().enumerate() {
                close(&format!("config {c} tip jacobian[{r}][{col}]"), jac[(r, col)], want);
            }
        }
    }
}

/// Merges a body's inertials (each in its own frame) into mass, com and inertia about the
/// com in the chain link frame.
fn merged(
    inertials: &[(Isometry3<f64>, faultline_kinematics::Inertial)],
) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let mass: f64 = inertials.iter().map(|(_, i)| i.mass).sum();
    let com = inertials
        .iter()
        .map(|(p, i)| i.mass * (p * nalgebra::Point3::from(i.com)).coords)
        .sum::<Vector3<f64>>()
        / mass;
    let mut inertia = Matrix3::zeros();
    for (p, i) in inertials {
        let r = rot(p);
        let c = (p * nalgebra::Point3::from(i.com)).coords - com;
        inertia += r * i.inertia_com * r.transpose()
            + i.mass * (c.norm_squared() * Matrix3::identity() - c * c.transpose());
    }
    (mass, com, inertia)
}

#[test]
fn panda_merged_inertials_match_pinocchio() {
    let reference = reference();
    let robot = Robot::load(&panda_path(), &options(Some("panda_hand"))).unwrap();
    let chain = &robot.chain;
    let base = &reference["base_inertial"];
    let (m, c, i) = merged(&chain.bodies[0].inertials);
    close("base mass", m, base["mass"].as_f64().unwrap());
    close_v("base com", &c, &vec3(&base["com"]));
    close_m("base inertia", &i, &mat3(&base["inertia_com"]));
    for li in reference["link_inertials"].as_array().unwrap() {
        let k = li["link"].as_u64().unwrap() as usize;
        assert_eq!(chain.bodies[k].name, li["name"].as_str().unwrap());
        let (m, c, i) = merged(&chain.bodies[k].inertials);
        close(&format!("link {k} mass"), m, li["mass"].as_f64().unwrap());
        close_v(&format!("link {k} com"), &c, &vec3(&li["com"]));
        close_m(&format!("link {k} inertia"), &i, &mat3(&li["inertia_com"]));
    }
    // Link 7 holds link8, the hand, the TCP and both fingers.
    let mut m7 = chain.bodies[7].merged.clone();
    m7.sort();
    assert_eq!(m7, ["panda_hand", "panda_hand_tcp", "panda_leftfinger", "panda_link8", "panda_rightfinger"]);
    // The tool frame is the hand: Tz(0.107) Rz(-pi/4) from link 7.
    let want =
        Isometry3::new(Vector3::new(0.0, 0.0, 0.107), Vector3::new(0.0, 0.0, -std::f64::consts::FRAC_PI_4));
    assert!((chain.tool.to_homogeneous() - want.to_homogeneous()).norm() < 1e-12);
    // The two finger joints are held at 0 and say so.
    for finger in ["panda_finger_joint1", "panda_finger_joint2"] {
        assert!(
            chain
                .notices
                .iter()
                .any(|n| matches!(n, Notice::HeldJoint { joint, q, .. } if joint == finger && *q == 0.0)),
            "no notice for {finger}: {:?}",
            chain.notices
        );
    }
    // Every mesh resolves into the vendored package, and the collision meshes exist.
    let pkg = repo().join("fixtures/robots/panda/example-robot-data").canonicalize().unwrap();
    let mut meshes = 0;
    for b in &chain.bodies {
        for s in b.collision.iter().chain(&b.visual) {
            if let faultline_kinematics::Geometry::Mesh { path, uri, .. } = &s.geometry {
                meshes += 1;
                assert!(uri.starts_with("package://example-robot-data/"), "{uri}");
                assert!(path.canonicalize().unwrap().starts_with(&pkg), "{}", path.display());
            }
        }
    }
    assert_eq!(meshes, 2 * 9 + 2, "9 collision and 9 visual link meshes, 2 finger visuals");
}

#[test]
fn panda_default_tip_is_the_left_finger() {
    // The longest chain of movable non-mimic joints runs through the unmimicked
    // prismatic panda_finger_joint1 (8 joints); panda_finger_joint2 mimics it, so the
    // right finger is not a candidate and the choice is not ambiguous.
    let robot = Robot::load(&panda_path(), &options(None)).unwrap();
    let chain = &robot.chain;
    assert_eq!(chain.dof(), 8);
    assert_eq!(chain.bodies.last().unwrap().name, "panda_leftfinger");
    assert_eq!(chain.joints[7].name, "panda_finger_joint1");
    assert_eq!(chain.joints[7].kind, faultline_kinematics::JointKind::Prismatic);
    assert!(chain.notices.iter().any(|n| matches!(n,
        Notice::HeldJoint { joint, mimics: Some(m), .. } if joint == "panda_finger_joint2" && m == "panda_finger_joint1")));
    assert_eq!(robot.configurations["home"].len(), 8);
    // Naming a link that does not exist lists the real ones.
    match Robot::load(&panda_path(), &options(Some("panda_hnd"))) {
        Err(KinematicsError::UnknownLink { link, candidates, .. }) => {
            assert_eq!(link, "panda_hnd");
            assert!(candidates.contains("panda_hand_tcp"));
        }
        other => panic!("expected UnknownLink, got {other:?}"),
    }
}
