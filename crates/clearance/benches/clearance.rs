//! Benchmarks: the Panda (collision STL meshes) at its home configuration in the four-obstacle
//! work cell fixtures/scenes/panda-cell.toml — one joint's clearance along its failure motion
//! (joint 1 clear, joint 2 into the wall) and all seven joints, q̃ = 0.5 rad one way, with
//! meshes as triangle surfaces and as convex hulls. Targets (issue 31): one joint ≤ 1 ms,
//! all joints ≤ 5 ms.
#![allow(missing_docs)] // criterion_group! generates an undocumented function

use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use faultline_clearance::{load_scene, ClearanceModel, ClearanceScratch, MeshMode};
use faultline_kinematics::{Frames, LoadOptions, Robot};

fn benches(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf");
    let options = LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() };
    let robot = Robot::load(&urdf, &options).expect("the vendored Panda loads");
    let scene = load_scene(&root.join("fixtures/scenes/panda-cell.toml")).expect("the cell loads");
    let q = robot.parse_q("home").expect("home");
    let frames = Frames::at(&robot.chain, &q).expect("frames");
    for (mode, label) in [(MeshMode::Surface, "exact"), (MeshMode::Hull, "hull")] {
        let model = ClearanceModel::new(&robot.chain, &scene, mode).expect("model");
        let mut scratch = ClearanceScratch::new(&model);
        c.bench_function(&format!("panda cell joint 1 (clear), {label}"), |b| {
            b.iter(|| model.joint_clearance(&frames, 0, 0.5, &mut scratch).expect("query"))
        });
        c.bench_function(&format!("panda cell joint 2 (contact), {label}"), |b| {
            b.iter(|| model.joint_clearance(&frames, 1, -0.5, &mut scratch).expect("query"))
        });
        let errors = [0.5; 7];
        c.bench_function(&format!("panda cell all 7 joints, {label}"), |b| {
            b.iter(|| model.clearances(&frames, &errors, false, &mut scratch).expect("query"))
        });
        c.bench_function(&format!("panda cell all 7 joints both ways (calibration), {label}"), |b| {
            b.iter(|| model.clearances(&frames, &errors, true, &mut scratch).expect("query"))
        });
    }
}

criterion_group!(group, benches);
criterion_main!(group);
