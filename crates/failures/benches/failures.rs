//! Benchmarks: free-swinging q̃ and ∇q̃ for every joint (O(n²)) and values only (O(n)),
//! on the K-1207i and on long chains.
//!
//! Run: `cargo bench -p faultline-failures --bench failures`.
//!
//! Medians of one short run (warm-up 0.5 s, 1 s measurement, the project's machine):
//!
//! | case   | evaluate (q̃, ∇q̃, all i) | values (q̃, all i) |
//! |--------|--------------------------|-------------------|
//! | k1207i | 655 ns                   | 430 ns            |
//! | n=10   | 1.09 µs                  | 592 ns            |
//! | n=100  | 60.3 µs                  | 6.45 µs           |
//! | n=1000 | 5.71 ms                  | 65.3 µs           |
//!
//! `control_step/panda` (FK + free-swinging q̃, ∇q̃ + δ̂_i, ∇δ̂_i, all joints, 7 DOF):
//! 1.25 µs median (2026-12-12, default criterion settings).
#![allow(missing_docs)]

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faultline_composite::JointErrors;
use faultline_failures::{FailureModel, FailureScratch, FreeSwinging};
use faultline_kinematics::{dh_chain, Chain, DhLink, Frames, Inertial, LoadOptions, Robot};
use nalgebra::{Isometry3, Matrix3, Vector3};

fn long_chain(n: usize) -> Chain {
    let links: Vec<DhLink> = (0..n)
        .map(|i| DhLink::revolute(0.1 + 0.01 * (i % 7) as f64, 0.02 * (i % 3) as f64, 0.3 * (i % 5) as f64))
        .collect();
    let mut chain = dh_chain("long", &links).expect("finite D-H");
    for body in chain.bodies.iter_mut().skip(1) {
        body.inertials.push((
            Isometry3::identity(),
            Inertial {
                mass: 1.0,
                com: Vector3::new(-0.05, 0.01, 0.0),
                inertia_com: Matrix3::identity() * 1e-3,
            },
        ));
    }
    chain
}

fn bench(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/k1207i.toml");
    let robot = Robot::load(path.as_ref(), &LoadOptions::default()).expect("fixture");
    let mut group = c.benchmark_group("free_swinging");
    let mut cases = vec![("k1207i".to_string(), robot.chain.clone(), robot.configurations["home"].clone())];
    for n in [10, 100, 1000] {
        cases.push((format!("chain{n}"), long_chain(n), (0..n).map(|i| 0.1 * (i % 11) as f64).collect()));
    }
    for (name, chain, q) in cases {
        let n = chain.dof();
        let model = FreeSwinging::from_chain(&chain, Vector3::new(0.0, 0.0, -9.81)).expect("model");
        let frames = Frames::at(&chain, &q).expect("frames");
        let mut ws = FailureScratch::new(n);
        let mut out = JointErrors::zeros(n);
        group.bench_function(BenchmarkId::new("evaluate", &name), |b| {
            b.iter(|| model.evaluate(black_box(&frames), &mut ws, &mut out).expect("evaluate"))
        });
        let mut values = vec![0.0; n];
        group.bench_function(BenchmarkId::new("values", &name), |b| {
            b.iter(|| model.values(black_box(&frames), &mut ws, &mut values).expect("values"))
        });
    }
    group.finish();
}

/// One control-loop step on the Franka Panda (URDF, collision-mesh moments at ρ = 1 m⁻³):
/// forward kinematics, free-swinging q̃ and ∇q̃ of every joint, then δ̂_i and ∇δ̂_i of every
/// joint (path length) — everything a 1 kHz gradient-projection loop needs per tick.
fn control_step(c: &mut Criterion) {
    use faultline_measures::{multi_object_gradients, MeasureScratch, Measures, PathLength};
    use faultline_moments::{link_moments, MeshPolicy, Weighting};
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf"
    );
    let options = LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() };
    let robot = Robot::load(path.as_ref(), &options).expect("panda");
    let chain = &robot.chain;
    let n = chain.dof();
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).expect("moments");
    let model = FreeSwinging::from_chain(chain, robot.gravity).expect("model");
    let q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
    let mut frames = Frames::new(chain);
    let mut fws = FailureScratch::new(n);
    let mut errors = JointErrors::zeros(n);
    let mut mws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    c.bench_function("control_step/panda", |b| {
        b.iter(|| {
            frames.update(chain, black_box(&q)).expect("fk");
            model.evaluate(&frames, &mut fws, &mut errors).expect("failure model");
            multi_object_gradients(&frames, &moments, &PathLength, &errors, &mut mws, &mut out)
                .expect("measures");
            black_box(out.value[1])
        })
    });
}

criterion_group!(benches, bench, control_step);
criterion_main!(benches);
