//! Merging of fixed links, held side branches and mesh resolution, on the fixture
//! `fixtures/robots/urdf-tests/merge_description/urdf/merge.urdf` (its header describes
//! the tree); every pose below is computed by hand from the URDF's numbers.

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::PathBuf;

use faultline_kinematics::{
    Frames, Geometry, JointKind, KinematicsError, LinkBody, LoadOptions, Notice, Robot, Shape,
};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

fn pkg() -> PathBuf {
    root().join("fixtures/robots/urdf-tests/merge_description")
}

fn fixture() -> PathBuf {
    pkg().join("urdf/merge.urdf")
}

fn load(base: Option<&str>, tip: Option<&str>) -> Result<Robot, KinematicsError> {
    let options = LoadOptions {
        base: base.map(String::from),
        tip: tip.map(String::from),
        package_paths: vec![],
        xacro_args: vec![],
    };
    Robot::load(&fixture(), &options)
}

fn t(x: f64, y: f64, z: f64) -> Isometry3<f64> {
    Isometry3::translation(x, y, z)
}

fn rx(a: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), a))
}

fn ry(a: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a))
}

fn rz(a: f64) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a))
}

#[track_caller]
fn same(what: &str, got: &Isometry3<f64>, want: &Isometry3<f64>) {
    let d = (got.to_homogeneous() - want.to_homogeneous()).abs().max();
    assert!(d < 1e-12, "{what}: got {got}, want {want} (diff {d:e})");
}

fn poses(shapes: &[Shape]) -> Vec<Isometry3<f64>> {
    shapes.iter().map(|s| s.pose).collect()
}

#[track_caller]
fn same_all(what: &str, got: &[Isometry3<f64>], want: &[Isometry3<f64>]) {
    assert_eq!(got.len(), want.len(), "{what}: {} poses, want {}", got.len(), want.len());
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        same(&format!("{what} #{i}"), g, w);
    }
}

fn meshes(body: &LinkBody) -> Vec<(String, PathBuf, Vector3<f64>)> {
    body.collision
        .iter()
        .chain(&body.visual)
        .filter_map(|s| match &s.geometry {
            Geometry::Mesh { path, uri, scale } => Some((uri.clone(), path.clone(), *scale)),
            _ => None,
        })
        .collect()
}

#[test]
fn default_chain_structure() {
    let robot = load(None, None).unwrap();
    let c = &robot.chain;
    assert_eq!(c.name, "merge_demo");
    assert_eq!(robot.gravity, Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(c.joints.iter().map(|j| j.name.as_str()).collect::<Vec<_>>(), ["shoulder", "elbow", "slide"]);
    assert_eq!(
        c.bodies.iter().map(|b| b.name.as_str()).collect::<Vec<_>>(),
        ["base_link", "upper", "fore", "carriage"]
    );
    assert_eq!(c.bodies[0].merged, ["sensor", "plate", "fan"]);
    assert_eq!(c.bodies[1].merged, ["camera", "elbow_block"]);
    assert!(c.bodies[2].merged.is_empty());
    assert_eq!(c.bodies[3].merged, ["tool0", "finger_left", "fingertip_left", "finger_right"]);

    let [shoulder, elbow, slide] = &c.joints[..] else { panic!("three joints") };
    assert_eq!(shoulder.kind, JointKind::Revolute);
    assert_eq!(shoulder.limits.map(|l| (l.lower, l.upper)), Some((-2.0, 2.0)));
    assert_eq!(shoulder.axis.into_inner(), Vector3::z());
    same("shoulder before", &shoulder.before, &(t(0.0, 0.0, 0.1) * rz(FRAC_PI_2) * t(0.0, 0.0, 0.2)));
    same("shoulder before (numbers)", &shoulder.before, &(t(0.0, 0.0, 0.3) * rz(FRAC_PI_2)));
    // The continuous elbow: revolute without limits, about y, after the fixed elbow block.
    assert_eq!(elbow.kind, JointKind::Revolute);
    assert!(elbow.limits.is_none());
    assert_eq!(elbow.axis.into_inner(), Vector3::y());
    same("elbow before", &elbow.before, &(t(0.3, -0.05, 0.0) * rx(FRAC_PI_2)));
    assert_eq!(slide.kind, JointKind::Prismatic);
    assert_eq!(slide.limits.map(|l| (l.lower, l.upper)), Some((0.1, 0.3)));
    same("slide before", &slide.before, &t(0.4, 0.0, 0.0));
    for j in &c.joints {
        same(&format!("{} after", j.name), &j.after, &Isometry3::identity());
    }
    same("tool", &c.tool, &t(0.0, 0.0, 0.1));
    // q = 0 is outside the slide's limits: home clamps it.
    assert_eq!(robot.configurations["home"], [0.0, 0.0, 0.1]);
}

#[test]
fn held_side_joints_are_noticed() {
    let c = load(None, None).unwrap().chain;
    assert_eq!(c.notices.len(), 3, "{:#?}", c.notices);
    let find = |name: &str| {
        c.notices
            .iter()
            .find(|n| n.joint() == Some(name))
            .unwrap_or_else(|| panic!("{name}: {:?}", c.notices))
    };
    let fan = find("fan_spin");
    assert!(
        matches!(fan, Notice::HeldJoint { kind: JointKind::Revolute, q, mimics: None, .. } if *q == 0.0),
        "{fan:?}"
    );
    assert!(fan.to_string().contains("q = 0 rad"), "{fan}");
    let left = find("finger_left_joint");
    assert!(
        matches!(left, Notice::HeldJoint { kind: JointKind::Prismatic, q, mimics: Some(m), .. } if *q == 0.01 && m == "slide"),
        "{left:?}"
    );
    assert!(left.to_string().contains("q = 0.01 m") && left.to_string().contains("mimics 'slide'"), "{left}");
    let right = find("finger_right_joint");
    assert!(
        matches!(right, Notice::HeldJoint { q, mimics: Some(m), .. } if *q == 0.0 && m == "finger_left_joint"),
        "{right:?}"
    );
    assert!(right.to_string().contains("q = 0 m"), "{right}");
}

#[test]
fn inertials_are_placed_in_the_chain_link_frames() {
    let c = load(None, None).unwrap().chain;
    let b0 = &c.bodies[0].inertials;
    assert_eq!(b0.len(), 2);
    same("base_link inertial", &b0[0].0, &t(0.0, 0.0, 0.05));
    assert_eq!(b0[0].1.mass, 2.0);
    assert_eq!(b0[0].1.com, Vector3::zeros());
    assert_eq!(b0[0].1.inertia_com, Matrix3::from_diagonal(&Vector3::new(0.1, 0.2, 0.3)));
    same("plate inertial", &b0[1].0, &(t(0.0, 0.0, 0.1) * rz(FRAC_PI_2) * t(0.01, 0.0, 0.0)));
    same("plate inertial (numbers)", &b0[1].0, &(t(0.0, 0.01, 0.1) * rz(FRAC_PI_2)));
    assert_eq!(b0[1].1.mass, 0.5);
    // Links without <inertial> contribute none.
    assert!(c.bodies[1].inertials.is_empty() && c.bodies[2].inertials.is_empty());
    // The fingertip hangs on finger_left, held at 0.01 m along +y.
    let b3 = &c.bodies[3].inertials;
    assert_eq!(b3.len(), 1);
    same("fingertip inertial", &b3[0].0, &(t(0.0, 0.03, 0.085) * rx(FRAC_PI_2)));
    assert_eq!(b3[0].1.inertia_com, Matrix3::from_diagonal(&Vector3::new(1e-6, 2e-6, 3e-6)));
}

#[test]
fn shapes_are_placed_in_the_chain_link_frames() {
    let c = load(None, None).unwrap().chain;
    let [b0, b1, b2, b3] = &c.bodies[..] else { panic!("four bodies") };
    same_all(
        "base_link collision",
        &poses(&b0.collision),
        &[t(0.0, 0.0, 0.05), t(0.1, 0.0, 0.0), t(0.0, 0.0, 0.11) * rz(FRAC_PI_2), t(0.0, 0.1, 0.02)],
    );
    assert!(matches!(b0.collision[1].geometry, Geometry::Sphere { radius } if radius == 0.01));
    assert!(
        matches!(b0.collision[2].geometry, Geometry::Box { size } if size == Vector3::new(0.2, 0.2, 0.02))
    );
    assert!(
        matches!(b0.collision[3].geometry, Geometry::Cylinder { radius, length } if (radius, length) == (0.03, 0.01))
    );
    same_all("base_link visual", &poses(&b0.visual), &[Isometry3::identity()]);
    same_all(
        "upper collision",
        &poses(&b1.collision),
        &[t(0.3, 0.0, 0.0) * rx(FRAC_PI_2) * t(0.0, 0.0, 0.02) * ry(FRAC_PI_2)],
    );
    same(
        "upper collision (numbers)",
        &b1.collision[0].pose,
        &(t(0.3, -0.02, 0.0) * rx(FRAC_PI_2) * ry(FRAC_PI_2)),
    );
    same_all("upper visual", &poses(&b1.visual), &[Isometry3::identity(), t(0.0, 0.1, 0.0) * rz(PI)]);
    same_all("fore collision", &poses(&b2.collision), &[Isometry3::identity()]);
    same_all(
        "carriage collision",
        &poses(&b3.collision),
        &[Isometry3::identity(), t(0.0, 0.03, 0.06), t(0.0, 0.03, 0.08)],
    );
    assert!(
        matches!(b3.collision[0].geometry, Geometry::Capsule { radius, length } if (radius, length) == (0.02, 0.1))
    );
    same_all(
        "carriage visual",
        &poses(&b3.visual),
        &[t(0.0, 0.0, 0.1), t(0.0, 0.03, 0.05), t(0.0, -0.02, 0.05)],
    );
    assert!(c.bodies.iter().flat_map(|b| b.collision.iter().chain(&b.visual)).all(|s| s.density.is_none()));
}

#[test]
fn mesh_references_resolve() {
    let c = load(None, None).unwrap().chain;
    let d = pkg();
    let one = Vector3::repeat(1.0);
    assert_eq!(
        meshes(&c.bodies[0]),
        [
            ("package://merge_demo/meshes/base.stl".to_string(), d.join("meshes/base.stl"), one),
            ("package://merge_description/meshes/base.dae".to_string(), d.join("meshes/base.dae"), one),
        ]
    );
    assert_eq!(
        meshes(&c.bodies[1]),
        [
            ("./meshes/upper.stl".to_string(), d.join("urdf/meshes/upper.stl"), one),
            ("../meshes/camera.dae".to_string(), d.join("urdf/../meshes/camera.dae"), one),
        ]
    );
    assert_eq!(
        meshes(&c.bodies[2]),
        [(
            "package://urdf-tests/merge_description/meshes/fore.stl".to_string(),
            d.join("meshes/fore.stl"),
            Vector3::repeat(0.001)
        )]
    );
    assert_eq!(
        meshes(&c.bodies[3]),
        [
            ("finger.stl".to_string(), d.join("urdf/finger.stl"), one),
            (
                "./meshes/finger.stl".to_string(),
                d.join("urdf/meshes/finger.stl"),
                Vector3::new(1.0, -1.0, 1.0)
            ),
        ]
    );
}

#[test]
fn forward_kinematics_matches_a_hand_composition() {
    let c = load(None, None).unwrap().chain;
    let q = [0.3, -0.7, 0.2];
    let f = Frames::at(&c, &q).unwrap();
    let l1 = t(0.0, 0.0, 0.3) * rz(FRAC_PI_2) * rz(q[0]);
    let l2 = l1 * t(0.3, -0.05, 0.0) * rx(FRAC_PI_2) * ry(q[1]);
    let l3 = l2 * t(0.4 + q[2], 0.0, 0.0);
    same("link 1", &f.link_poses()[1], &l1);
    same("link 2", &f.link_poses()[2], &l2);
    same("link 3", &f.link_poses()[3], &l3);
    same("tool", f.tool_pose(), &(l3 * t(0.0, 0.0, 0.1)));
    // The elbow axis is the elbow block's y axis.
    let y = (l1 * t(0.3, 0.0, 0.0) * rx(FRAC_PI_2)) * Vector3::y();
    assert!((f.axes()[1].direction.into_inner() - y).norm() < 1e-12);
}

#[test]
fn a_tip_inside_the_tree_holds_what_hangs_below_it() {
    let robot = load(None, Some("elbow_block")).unwrap();
    let c = &robot.chain;
    assert_eq!(c.dof(), 1);
    same("tool", &c.tool, &(t(0.3, 0.0, 0.0) * rx(FRAC_PI_2)));
    assert_eq!(
        c.bodies[1].merged,
        [
            "camera",
            "elbow_block",
            "fore",
            "carriage",
            "tool0",
            "finger_left",
            "fingertip_left",
            "finger_right"
        ]
    );
    // The slide is held at its lower limit 0.1 and the elbow at 0: the carriage capsule sits
    // at elbow_block · Tz(0.05) · Tx(0.4 + 0.1).
    let capsule =
        c.bodies[1].collision.iter().find(|s| matches!(s.geometry, Geometry::Capsule { .. })).unwrap();
    same("capsule", &capsule.pose, &(t(0.3, 0.0, 0.0) * rx(FRAC_PI_2) * t(0.5, 0.0, 0.05)));
    let held = |name: &str, value: f64| {
        c.notices
            .iter()
            .any(|n| matches!(n, Notice::HeldJoint { joint, q, .. } if joint == name && *q == value))
    };
    assert!(held("slide", 0.1), "{:?}", c.notices);
    assert!(held("elbow", 0.0), "{:?}", c.notices);
}

#[test]
fn a_base_below_the_root_ignores_the_links_above() {
    let c = load(Some("plate"), None).unwrap().chain;
    assert_eq!(c.bodies[0].name, "plate");
    assert!(c.bodies[0].merged.is_empty());
    same("shoulder before", &c.joints[0].before, &t(0.0, 0.0, 0.2));
    let ignored = c.notices.iter().find(|n| matches!(n, Notice::IgnoredLinks { .. })).expect("a notice");
    assert!(
        matches!(ignored, Notice::IgnoredLinks { base, links } if base == "plate" && *links == ["base_link", "sensor", "fan"]),
        "{ignored:?}"
    );
    assert_eq!(
        ignored.to_string(),
        "3 link(s) not below the base 'plate' are ignored: base_link, sensor, fan"
    );
}

#[test]
fn the_mimic_finger_cannot_be_the_tip() {
    assert!(matches!(
        load(None, Some("fingertip_left")),
        Err(KinematicsError::MimicOnChain { joint, mimicked, .. }) if joint == "finger_left_joint" && mimicked == "slide"
    ));
}
