//! Criterion benchmarks: all-joint values δ̂_i (O(n)) and all-joint gradients ∇δ̂_i (O(n²))
//! on the K-1207i fixture and on random chains of n = 12, 100, 1000.
//!
//! Run: `cargo bench -p faultline-measures --bench measures`.
//!
//! Past medians (2026-12-12, the project's 2-core machine, one run):
//!
//! | case   | values (δ̂_i, all i) | gradients (∇δ̂_i, all i) | frames (FK) |
//! |--------|---------------------|--------------------------|-------------|
//! | k1207i | 302 ns              | 545 ns                   | 248 ns      |
//! | n=12   | 509 ns              | 1.00 µs                  | 474 ns      |
//! | n=100  | 4.23 µs             | 35.1 µs                  | 4.52 µs     |
//! | n=1000 | 48.4 µs             | 3.38 ms                  | 40.7 µs     |

#![allow(missing_docs)] // criterion's macros generate undocumented items

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faultline_composite::JointErrors;
use faultline_kinematics::rng::{self, SeededRng};
use faultline_kinematics::{dh_chain, load_dh_file, Chain, Frames, JointKind};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, EuclideanDistance, MeasureScratch, Measures, Phi,
    Result as MeasuresResult,
};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

/// The workspace's random D-H links (a, d in ±1 m), one in five prismatic, with moments.
fn random_chain(n: usize) -> (Chain, Vec<f64>, Vec<Moments>) {
    let mut rng = SeededRng::xorshift(0x2545_f491_4f6c_dd1d);
    let mut links = rng::random_dh_links(&mut rng, n, 1.0);
    for link in links.iter_mut().skip(4).step_by(5) {
        link.kind = JointKind::Prismatic;
    }
    let chain = dh_chain("random", &links).unwrap();
    let q = (0..n).map(|_| 3.0 * rng.signed()).collect();
    let moments = std::iter::once(Moments::default()) // the base: moved by no joint
        .chain((0..n).map(|_| {
            let c = Vector3::new(rng.signed(), rng.signed(), rng.signed()) * 0.3;
            Moments::from_inertial(
                1.0 + rng.signed().abs(),
                c,
                Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4)),
            )
        }))
        .collect();
    (chain, q, moments)
}

fn bench_case(c: &mut Criterion, label: &str, chain: &Chain, q: &[f64], moments: &[Moments]) {
    let n = chain.dof();
    let frames = Frames::at(chain, q).unwrap();
    let errors = JointErrors::new(vec![0.1; n], vec![0.0; n * n]).unwrap();
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let mut group = c.benchmark_group("measures");
    type Pass = fn(
        &Frames,
        &[Moments],
        &dyn Phi,
        &JointErrors,
        &mut MeasureScratch,
        &mut Measures,
    ) -> MeasuresResult<()>;
    let passes: [(&str, Pass); 2] =
        [("values", multi_object_measures), ("gradients", multi_object_gradients)];
    for (name, pass) in passes {
        group.bench_with_input(BenchmarkId::new(name, label), &n, |b, _| {
            b.iter(|| {
                pass(black_box(&frames), moments, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
                black_box((out.value[0], out.gradient[0]))
            })
        });
    }
    let mut frames2 = Frames::new(chain);
    group.bench_with_input(BenchmarkId::new("frames", label), &n, |b, _| {
        b.iter(|| {
            frames2.update(chain, black_box(q)).unwrap();
            black_box(frames2.tool_pose().translation.x)
        })
    });
    group.finish();
}

fn benches(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/k1207i.toml");
    let robot = load_dh_file(&path).unwrap();
    let moments: Vec<Moments> = robot
        .chain
        .bodies
        .iter()
        .map(|b| b.inertials.iter().map(|(_, i)| Moments::from_inertial(i.mass, i.com, i.inertia_com)).sum())
        .collect();
    bench_case(c, "k1207i", &robot.chain, &robot.settings.configurations["home"], &moments);
    for n in [12, 100, 1000] {
        let (chain, q, moments) = random_chain(n);
        bench_case(c, &format!("n={n}"), &chain, &q, &moments);
    }
}

criterion_group! {
    name = measures;
    config = Criterion::default()
        .sample_size(30)
        .measurement_time(std::time::Duration::from_secs(2))
        .warm_up_time(std::time::Duration::from_millis(500));
    targets = benches
}
criterion_main!(measures);
