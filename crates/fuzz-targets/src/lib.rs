//! The bodies of the fuzz targets, one function per target, each taking the fuzzer's bytes
//! and calling the library's public API on them. None asserts anything but "no panic":
//! every error is an acceptable outcome. The cargo-fuzz crate's `fuzz/fuzz_targets/*.rs` call
//! these under libFuzzer; `tests/tests/fuzz_corpus.rs` replays the committed corpora and
//! regressions through the same functions in `cargo test --workspace`.
//!
//! Only the faultline crates and nalgebra are used here, so that the crate builds in both
//! places without libFuzzer.

use std::path::Path;
use std::sync::OnceLock;

use faultline_composite::JointErrors;
use faultline_failures::{parse_failure, FailureScratch, FailureSpec};
use faultline_kinematics::{parse_dh_robot, parse_mjcf, parse_urdf, Frames, Geometry, LoadOptions, Robot};
use faultline_measures::{multi_object_gradients, EuclideanDistance, MeasureScratch, Measures};
use faultline_moments::{link_moments, parse_mesh, MeshObject, MeshPolicy, Source, Weighting};
use nalgebra::Vector3;

/// A fuzz target's body: the fuzzer's bytes in, nothing out (it must not panic).
pub type Target = fn(&[u8]);

/// Every target by name, as the fuzz crate's `[[bin]]`s and the corpus folders name them.
pub const TARGETS: [(&str, Target); 10] = [
    ("dh_toml", dh_toml),
    ("urdf", urdf),
    ("mjcf", mjcf),
    ("stl", stl),
    ("obj", obj),
    ("dae", dae),
    ("failure_spec", failure_spec),
    ("configuration", configuration),
    ("measure", measure),
    ("scene_toml", scene_toml),
];

/// The `measure` target skips chains longer than this, to keep executions fast.
pub const MAX_MEASURE_JOINTS: usize = 50;

/// A fixture robot (a D-H file's text) parsed once.
fn fixture(cell: &'static OnceLock<Robot>, text: &str, name: &str) -> &'static Robot {
    cell.get_or_init(|| {
        let path = Path::new(name);
        Robot::from_description(parse_dh_robot(text, path).expect("fixture robot parses"), path)
    })
}

/// The paper's planar three-link arm (fixtures/robots/planar3.toml).
fn planar3() -> &'static Robot {
    static CELL: OnceLock<Robot> = OnceLock::new();
    fixture(&CELL, include_str!("../../../fixtures/robots/planar3.toml"), "planar3.toml")
}

/// The K-1207i (fixtures/robots/k1207i.toml).
fn k1207i() -> &'static Robot {
    static CELL: OnceLock<Robot> = OnceLock::new();
    fixture(&CELL, include_str!("../../../fixtures/robots/k1207i.toml"), "k1207i.toml")
}

/// A D-H robot file's text: parsed, and made a [`Robot`] (adds `home`) when it parses.
pub fn dh_toml(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let path = Path::new("fuzz.toml");
    if let Ok(description) = parse_dh_robot(text, path) {
        let _ = Robot::from_description(description, path);
    }
}

/// A clearance scene file's text (issue 31): parsed, and when it parses, a clearance model
/// of a one-joint arm with a ball link built in it (the shapes made, meshes not loaded).
pub fn scene_toml(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(scene) = faultline_clearance::parse_scene(text, Path::new("fuzz.toml"), Path::new("/nonexistent"))
    else {
        return;
    };
    let Ok(mut chain) =
        faultline_kinematics::dh_chain("one", &[faultline_kinematics::DhLink::revolute(0.5, 0.0, 0.0)])
    else {
        return;
    };
    chain.bodies[1].collision.push(faultline_kinematics::Shape {
        pose: nalgebra::Isometry3::identity(),
        geometry: faultline_kinematics::Geometry::Sphere { radius: 0.1 },
        density: None,
    });
    if let Ok(model) =
        faultline_clearance::ClearanceModel::new(&chain, &scene, faultline_clearance::MeshMode::Surface)
    {
        if let Ok(frames) = Frames::at(&chain, &[0.0]) {
            let mut scratch = faultline_clearance::ClearanceScratch::new(&model);
            let _ = model.joint_clearance(&frames, 0, 0.7, &mut scratch);
        }
    }
}

/// A URDF's text, with the default chain choice (root to the longest movable chain's tip).
pub fn urdf(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let path = Path::new("fuzz.urdf");
    if let Ok(description) = parse_urdf(text, path, &LoadOptions::default()) {
        let _ = Robot::from_description(description, path);
    }
}

/// An MJCF's text with the default chain choice; when it loads, its forward kinematics at
/// `home` and its link moments (inertial, and by geometry when it names no mesh file).
pub fn mjcf(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let path = Path::new("fuzz.xml");
    let Ok(description) = parse_mjcf(text, path, &LoadOptions::default()) else { return };
    let robot = Robot::from_description(description, path);
    if robot.chain.dof() > MAX_MEASURE_JOINTS {
        return;
    }
    if let Ok(q) = robot.parse_q("home") {
        let _ = Frames::at(&robot.chain, &q);
    }
    let _ = link_moments(&robot.chain, Weighting::Inertial, MeshPolicy::Hull);
    let meshes = robot.chain.bodies.iter().flat_map(|b| b.collision.iter().chain(&b.visual));
    if !meshes.clone().any(|s| matches!(s.geometry, Geometry::Mesh { .. })) {
        let _ = link_moments(&robot.chain, Weighting::Geometry, MeshPolicy::Hull);
    }
}

/// A mesh file's bytes named `name` (the extension picks the format): parsed at scale 1
/// and, when it parses, read as an object under [`MeshPolicy::Hull`] and its moments taken.
fn mesh(data: &[u8], name: &str) {
    let path = Path::new(name);
    let Ok(mesh) = parse_mesh(data, path, &Vector3::repeat(1.0)) else { return };
    let mut notices = Vec::new();
    if let Ok(object) = MeshObject::from_mesh(&mesh, MeshPolicy::Hull, path, &mut notices) {
        let _ = object.moments(1.0);
    }
}

/// An STL file's bytes (ASCII or binary).
pub fn stl(data: &[u8]) {
    mesh(data, "x.stl");
}

/// A Wavefront OBJ file's bytes.
pub fn obj(data: &[u8]) {
    mesh(data, "x.obj");
}

/// A COLLADA file's bytes.
pub fn dae(data: &[u8]) {
    mesh(data, "x.dae");
}

/// A failure spec: parsed alone and, when it parses, built for the planar arm and
/// evaluated at its `home`.
pub fn failure_spec(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if FailureSpec::parse(text).is_err() {
        return;
    }
    let robot = planar3();
    let Ok(model) = parse_failure(text, robot) else { return };
    let Ok(frames) = Frames::at(&robot.chain, &robot.configurations["home"]) else { return };
    let _ = model.joint_errors(&frames);
}

/// A configuration (`zeros`, a name, or n numbers) for the K-1207i, and its frames when
/// it parses.
pub fn configuration(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let robot = k1207i();
    if let Ok(q) = robot.parse_q(text) {
        let _ = Frames::at(&robot.chain, &q);
    }
}

/// End to end, as `faultline measure --q home --failure calibration:0.1` does: a fuzzed D-H
/// robot file, its links' moments (geometry weighting, hull policy), a 0.1 calibration
/// error, and the multi-object measures and gradients at `home`. Chains of more than
/// [`MAX_MEASURE_JOINTS`] joints are skipped.
pub fn measure(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let path = Path::new("fuzz.toml");
    let Ok(description) = parse_dh_robot(text, path) else { return };
    let robot = Robot::from_description(description, path);
    let chain = &robot.chain;
    let n = chain.dof();
    if n > MAX_MEASURE_JOINTS {
        return;
    }
    let Ok(q) = robot.parse_q("home") else { return };
    let Ok((moments, _notices)) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull) else { return };
    let Ok(model) = parse_failure("calibration:0.1", &robot) else { return };
    let Ok(frames) = Frames::at(chain, &q) else { return };
    let mut failure_ws = FailureScratch::new(n);
    let mut errors = JointErrors::zeros(n);
    if model.evaluate(&frames, &mut failure_ws, &mut errors).is_err() {
        return;
    }
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let _ = multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut out);
}
