//! Criterion benchmarks: one gradient-projection step (FK, task Jacobian, criterion
//! gradient, saturated null-space projection, damped J⁺ẋ) on the 7-DOF Panda with the
//! cheap joint-limit criterion and on random chains of n = 100 and 1000; and the linear
//! algebra behind it — the null-space projection of a 6 × n Jacobian by this crate's
//! 6 × 6 stack eigenproblem (nalgebra static) against a thin SVD (nalgebra dynamic, faer),
//! and the full SVD of the (n + 6) × n matrix [J; H] of algorithmic redundancy.
//!
//! Run: `cargo bench -p faultline-redundancy --bench gradient_projection`.
//!
//! Medians measured 2026-12-15 on the project's 2-core machine (shared with two other
//! builds, so a ±20 % noise band), one run:
//!
//! | one GP step (`gradient_projection_rate`, joint-limit criterion, pose task) | median |
//! |---|---|
//! | Panda (n = 7)                  | 2.74 µs (5.34 µs before the step reused its row-space decomposition) |
//! | random chain n = 100           | 14.9 µs |
//! | random chain n = 1000          | 116 µs |
//!
//! | null-space projection of a 6 × n J | n = 7 | n = 100 | n = 1000 |
//! |---|---|---|---|
//! | nalgebra static, 6 × 6 eigenproblem of JJᵀ (this crate) | 3.37 µs | 5.67 µs | 15.3 µs |
//! | nalgebra dynamic thin SVD of Jᵀ | 5.17 µs | 16.6 µs | 119 µs |
//! | faer thin SVD of Jᵀ | 13.4 µs | 31.7 µs | 191 µs |
//!
//! | full SVD of [J; H] ((n + 6) × n) | n = 12 | 50 | 100 | 200 | 400 |
//! |---|---|---|---|---|---|
//! | nalgebra dynamic | 9.6 µs | 240 µs | 2.41 ms | 23.5 ms | 187 ms |
//! | faer (thin, U and V) | 26.7 µs | 231 µs | 1.38 ms | 12.7 ms | 65 ms |
//!
//! Crossover: for the 6-row task Jacobian the 6 × 6 stack eigenproblem wins at every n
//! (it never forms an n × n matrix), so gradient projection stays on nalgebra; for the
//! square SVDs of algorithmic redundancy faer ties nalgebra near n = 50 and wins from there
//! (1.7× at 100, 2.9× at 400), so `linalg::FAER_MIN_COLUMNS` = 64 switches to faer.

#![allow(missing_docs)] // criterion's macros generate undocumented items

use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faultline_failures::FreeSwinging;
use faultline_kinematics::rng::{self, SeededRng};
use faultline_kinematics::{Chain, Frames, LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::linalg::{project_null, RowSpace};
use faultline_redundancy::{
    gradient_projection_rate, CostMeasure, FailureCost, GpOptions, GpScratch, JointLimitCriterion, Task,
    TaskKind,
};
use nalgebra::{DMatrix, DVector, Matrix6xX, Vector6};

/// The workspace's random revolute chain of n joints (limits ±3 rad, links of about 4/n m),
/// and a q inside its limits.
fn random_chain(n: usize) -> (Chain, Vec<f64>) {
    let mut rng = SeededRng::xorshift(0x2545_f491_4f6c_dd1d);
    let chain = rng::random_chain(&mut rng, "random", n, 4.0 / n as f64).unwrap();
    let q = (0..n).map(|_| 2.5 * rng.signed()).collect();
    (chain, q)
}

fn panda_robot() -> Robot {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf");
    let opts =
        LoadOptions { base: None, tip: Some("panda_hand".into()), package_paths: vec![], xacro_args: vec![] };
    Robot::load(&path, &opts).unwrap()
}

fn panda() -> (Chain, Vec<f64>) {
    (panda_robot().chain, vec![0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
}

/// The all-joint free-swinging cost Σ δ̂_i on the Panda (collision meshes, ρ = 1 m⁻³,
/// path length): the criterion a 1 kHz loop would run.
fn panda_free_swinging_cost() -> FailureCost {
    let robot = panda_robot();
    let moments = link_moments(&robot.chain, Weighting::Geometry, MeshPolicy::Hull).unwrap().0;
    let model = Box::new(FreeSwinging::from_robot(&robot).unwrap());
    FailureCost::sum(model, PhiKind::PathLength, moments, CostMeasure::AllLinks).unwrap()
}

fn gp_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("gp_step");
    group.sample_size(20).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    let cases = [
        ("panda", panda(), TaskKind::Pose, false),
        ("panda free-swinging Σδ̂", panda(), TaskKind::Pose, true),
        ("n=100", random_chain(100), TaskKind::Pose, false),
        ("n=1000", random_chain(1000), TaskKind::Pose, false),
    ];
    for (name, (chain, q), kind, failure_cost) in cases {
        let crit: Box<dyn faultline_redundancy::Criterion> = if failure_cost {
            Box::new(panda_free_swinging_cost())
        } else {
            Box::new(JointLimitCriterion::new(&chain).unwrap())
        };
        let task = Task::at(kind, &chain, &q).unwrap();
        let mut ws = GpScratch::new(&chain);
        let mut rate = vec![0.0; chain.dof()];
        let xdot = Vector6::new(0.01, 0.0, 0.0, 0.0, 0.0, 0.0);
        let opts = GpOptions::default();
        group.bench_function(BenchmarkId::from_parameter(name), |b| {
            b.iter(|| {
                gradient_projection_rate(
                    &chain,
                    &task,
                    crit.as_ref(),
                    black_box(&q),
                    &xdot,
                    1.0,
                    &opts,
                    &mut ws,
                    &mut rate,
                )
                .unwrap()
            })
        });
    }
    group.finish();
}

/// A 6 × n Jacobian of a random chain at q, and a gradient.
fn jacobian(n: usize) -> (Matrix6xX<f64>, Vec<f64>) {
    let (chain, q) = random_chain(n);
    let f = Frames::at(&chain, &q).unwrap();
    let g = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
    (f.tool_jacobian(), g)
}

fn projection(c: &mut Criterion) {
    let mut group = c.benchmark_group("null_projection_6xn");
    group.sample_size(20).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    for n in [7usize, 100, 1000] {
        let (jac, g) = jacobian(n);
        let mask = Vector6::repeat(1.0);
        let mut out = vec![0.0; n];
        group.bench_with_input(BenchmarkId::new("nalgebra-static-6x6-eig", n), &n, |b, _| {
            b.iter(|| {
                let rs = RowSpace::new(black_box(&jac), &mask);
                project_null(&jac, &rs, &g, &mut out);
            })
        });
        let jd = DMatrix::from_fn(6, n, |r, k| jac[(r, k)]);
        let gd = DVector::from_vec(g.clone());
        group.bench_with_input(BenchmarkId::new("nalgebra-dynamic-svd", n), &n, |b, _| {
            b.iter(|| {
                // Thin SVD of Jᵀ (n × 6): P g = g − V Vᵀ g with V = U(Jᵀ).
                let svd = black_box(&jd).transpose().svd(true, false);
                let u = svd.u.unwrap();
                &gd - &u * (u.transpose() * &gd)
            })
        });
        let jf = faer::Mat::<f64>::from_fn(n, 6, |r, k| jac[(k, r)]);
        let gf = faer::Mat::<f64>::from_fn(n, 1, |r, _| g[r]);
        group.bench_with_input(BenchmarkId::new("faer-thin-svd", n), &n, |b, _| {
            b.iter(|| {
                let svd = black_box(&jf).thin_svd().unwrap();
                let u = svd.U();
                &gf - u * (u.transpose() * &gf)
            })
        });
    }
    group.finish();
}

fn stacked_svd(c: &mut Criterion) {
    let mut group = c.benchmark_group("svd_of_j_over_hessian");
    group.sample_size(10).warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    for n in [12usize, 50, 100, 200, 400] {
        let (jac, _) = jacobian(n);
        let a = DMatrix::from_fn(n + 6, n, |r, k| {
            if r < 6 {
                jac[(r, k)]
            } else {
                ((r * 7 + k * 3) as f64 * 0.1).sin()
            }
        });
        group.bench_with_input(BenchmarkId::new("nalgebra-dynamic-svd", n), &n, |b, _| {
            b.iter(|| black_box(&a).clone().svd(false, true))
        });
        let af = faer::Mat::<f64>::from_fn(n + 6, n, |r, k| a[(r, k)]);
        group.bench_with_input(BenchmarkId::new("faer-svd", n), &n, |b, _| {
            b.iter(|| black_box(&af).thin_svd().unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, gp_step, projection, stacked_svd);
criterion_main!(benches);
