//! MJCF chains against MuJoCo 4.2.0 (`fixtures/reference/mjcf_mujoco.json`, made by
//! `fixtures/reference/mujoco_reference.py`): for the robosuite Jaco and xArm7, the
//! gymnasium Pusher and the synthetic `primitives.xml`, at 20 configurations each, every
//! chain joint's axis point and direction against MuJoCo's `xanchor`/`xaxis` and the tip
//! body's pose against `xpos`/`xquat`, to 1e-9; the keyframe, gravity and notices.

use std::path::{Path, PathBuf};

use faultline_kinematics::{Frames, LoadOptions, Notice, Robot};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde_json::Value;

const TOL: f64 = 1e-9;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn reference() -> Value {
    let text = std::fs::read_to_string(repo().join("fixtures/reference/mjcf_mujoco.json"))
        .expect("fixtures/reference/mjcf_mujoco.json is readable");
    serde_json::from_str(&text).expect("reference JSON parses")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

fn vec3(v: &Value) -> Vector3<f64> {
    let a = floats(v);
    Vector3::new(a[0], a[1], a[2])
}

fn load(model: &Value) -> Robot {
    let options = LoadOptions { tip: Some(model["tip"].as_str().unwrap().into()), ..LoadOptions::default() };
    Robot::load(&repo().join(model["file"].as_str().unwrap()), &options).expect("the MJCF loads")
}

#[test]
fn axes_and_tip_pose_match_mujoco() {
    let reference = reference();
    let models = reference["models"].as_object().unwrap();
    assert_eq!(models.len(), 4);
    let mut worst = (0.0f64, String::new());
    let mut worst_tip = (0.0f64, 0.0f64);
    for (name, model) in models {
        let robot = load(model);
        let names: Vec<&str> = robot.chain.joints.iter().map(|j| j.name.as_str()).collect();
        let want: Vec<&str> =
            model["joints"].as_array().unwrap().iter().map(|j| j.as_str().unwrap()).collect();
        assert_eq!(names, want, "{name}: chain joints");
        let configs = model["configurations"].as_array().unwrap();
        assert_eq!(configs.len(), 20);
        for (c, config) in configs.iter().enumerate() {
            let q = floats(&config["q"]);
            let frames = Frames::at(&robot.chain, &q).unwrap();
            for (i, axis) in frames.axes().iter().enumerate() {
                let p = vec3(&config["xanchor"][i]);
                let d = vec3(&config["xaxis"][i]);
                let ep = (axis.point.coords - p).amax();
                let ed = (axis.direction.into_inner() - d).amax();
                for (what, e) in [("anchor", ep), ("axis", ed)] {
                    if e > worst.0 {
                        worst = (e, format!("{name} config {c} joint {} {what}", i + 1));
                    }
                    assert!(e < TOL, "{name}, configuration {c}, joint {}: {what} off by {e:e}", i + 1);
                }
            }
            let tool = frames.tool_pose();
            let ep = (tool.translation.vector - vec3(&config["tip_pos"])).amax();
            let w = floats(&config["tip_quat"]);
            let mq = UnitQuaternion::from_quaternion(Quaternion::new(w[0], w[1], w[2], w[3]));
            let er = tool.rotation.angle_to(&mq);
            worst_tip = (worst_tip.0.max(ep), worst_tip.1.max(er));
            assert!(
                ep < TOL && er < TOL,
                "{name}, configuration {c}: tip position off {ep:e} m, rotation {er:e} rad"
            );
        }
    }
    eprintln!("worst axis error against MuJoCo: {:e} ({})", worst.0, worst.1);
    eprintln!("worst tip error against MuJoCo: {:e} m, {:e} rad", worst_tip.0, worst_tip.1);
}

#[test]
fn primitives_settings_notices_and_shapes() {
    let path = repo().join("fixtures/robots/mjcf-tests/primitives.xml");
    let robot =
        Robot::load(&path, &LoadOptions { tip: Some("tool".into()), ..LoadOptions::default() }).unwrap();
    // <option gravity> and the included <keyframe> (the chain's entries of qpos)
    assert_eq!(robot.gravity, Vector3::new(0.0, 0.0, -9.5));
    assert_eq!(robot.configurations["home"], vec![0.1, 0.2, 0.05, -0.3]);
    assert_eq!(robot.parse_q("home").unwrap(), vec![0.1, 0.2, 0.05, -0.3]);
    // degrees by default: j1's range is ±170°
    let l = robot.chain.joints[0].limits.unwrap();
    assert!((l.upper - 170f64.to_radians()).abs() < 1e-15 && (l.lower + 170f64.to_radians()).abs() < 1e-15);
    // the finger is held at its ref (5°), merged into link3; the plane is skipped
    assert!(robot.chain.notices.iter().any(|n| matches!(n,
        Notice::HeldJoint { joint, q, into, .. } if joint == "finger_joint" && (q - 5f64.to_radians()).abs() < 1e-15 && into == "link3")));
    assert!(robot
        .chain
        .notices
        .iter()
        .any(|n| matches!(n, Notice::SkippedGeom { body, .. } if body == "world")));
    let names: Vec<&str> = robot.chain.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["world", "link1", "link2", "link3", "link4"]);
    assert_eq!(robot.chain.bodies[0].merged, ["base"]);
    assert_eq!(robot.chain.bodies[2].merged, ["elbow"]);
    // link1: the capsule (collision) and the visual-class sphere (visual)
    let b1 = &robot.chain.bodies[1];
    assert_eq!((b1.collision.len(), b1.visual.len()), (1, 1));
    assert!(matches!(b1.collision[0].geometry,
        faultline_kinematics::Geometry::Capsule { radius, length } if radius == 0.04 && (length - 0.3).abs() < 1e-15));
    // link2's box: half-sizes 0.03 0.04 0.15 are full edges 0.06 0.08 0.30
    assert!(matches!(robot.chain.bodies[2].collision[0].geometry,
        faultline_kinematics::Geometry::Box { size } if (size - Vector3::new(0.06, 0.08, 0.3)).amax() < 1e-15));
    // inertia from the geoms: MuJoCo's body masses
    let reference = reference();
    let masses = &reference["models"]["primitives"]["body_mass"];
    let link_mass = |k: usize| robot.chain.bodies[k].inertials.iter().map(|(_, i)| i.mass).sum::<f64>();
    let m = |b: &str| masses[b].as_f64().unwrap();
    for (k, want) in
        [(1, m("link1")), (2, m("link2") + m("elbow")), (3, m("link3") + m("finger")), (4, m("link4"))]
    {
        assert!((link_mass(k) - want).abs() < 1e-12 * want, "link {k}: {} vs MuJoCo {want}", link_mass(k));
    }
}

#[test]
fn pusher_needs_a_tip_and_jaco_finds_its_own() {
    let pusher = repo().join("fixtures/robots/gymnasium-pusher/pusher.xml");
    let err = Robot::load(&pusher, &LoadOptions::default()).unwrap_err().to_string();
    assert!(err.contains("tips_arm") && err.contains("object") && err.contains("goal"), "{err}");
    let jaco = repo().join("fixtures/robots/robosuite-jaco/robot.xml");
    let robot = Robot::load(&jaco, &LoadOptions::default()).unwrap();
    assert_eq!(robot.chain.dof(), 7);
    assert_eq!(robot.chain.bodies.last().unwrap().name, "j2s7s300_link_7");
    assert_eq!(robot.chain.bodies[0].merged, ["base", "j2s7s300_link_0"]);
}
