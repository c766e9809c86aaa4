//! Extended and augmented Jacobians and algorithmic redundancy: critical points checked
//! against the closed-form self-motion and an independent SVD projection, singularities
//! reported (not blown up), the null space of [J; H] against its closed-form dimension.

mod common;

use std::f64::consts::PI;

use common::planar3;
use faultline_kinematics::{dh_chain, Chain, DhLink, Frames};
use faultline_redundancy::{
    algorithmic_null_space, optimize, solve_augmented, solve_extended, ClosureCriterion, Criterion,
    GpOptions, NewtonOptions, NewtonOutcome, Partition, Task, TaskKind,
};
use nalgebra::{DMatrix, DVector, Isometry3};

const END: (f64, f64) = (0.61, -1.92);

fn planar_q(q1: f64, elbow: f64, p: (f64, f64)) -> Option<[f64; 3]> {
    let (wx, wy) = (p.0 - q1.cos(), p.1 - q1.sin());
    let c3 = (wx * wx + wy * wy - 2.0) / 2.0;
    if !(-1.0 - 1e-9..=1.0 + 1e-9).contains(&c3) {
        return None;
    }
    let q3 = elbow * c3.clamp(-1.0, 1.0).acos();
    let q2 = wy.atan2(wx) - q1 - q3.sin().atan2(1.0 + q3.cos());
    Some([q1, q2, q3])
}

fn wave() -> ClosureCriterion {
    ClosureCriterion::new("wave", |q: &[f64]| {
        (q[0] - 0.3).cos() + 0.5 * q[1].sin() * q[2].cos() + 0.2 * (2.0 * q[2]).sin()
    })
    .with_gradient(|q: &[f64], g: &mut [f64]| {
        g.iter_mut().for_each(|x| *x = 0.0);
        g[0] = -(q[0] - 0.3).sin();
        g[1] = 0.5 * q[1].cos() * q[2].cos();
        g[2] = -0.5 * q[1].sin() * q[2].sin() + 0.4 * (2.0 * q[2]).cos();
        (q[0] - 0.3).cos() + 0.5 * q[1].sin() * q[2].cos() + 0.2 * (2.0 * q[2]).sin()
    })
}

fn plane(p: (f64, f64)) -> Task {
    Task::new(TaskKind::Plane, Isometry3::translation(p.0, p.1, 0.0))
}

/// ‖(I − J⁺J)∇f‖ with J⁺ from nalgebra's SVD (independent of the crate's linear algebra).
fn svd_projected_gradient(chain: &Chain, task: &Task, c: &dyn Criterion, q: &[f64]) -> f64 {
    let f = Frames::at(chain, q).unwrap();
    let full = f.tool_jacobian();
    let mask = task.kind.mask();
    let rows: Vec<usize> = (0..6).filter(|&r| mask[r] != 0.0).collect();
    let j = DMatrix::from_fn(rows.len(), chain.dof(), |r, k| full[(rows[r], k)]);
    let pinv = j.clone().svd(true, true).pseudo_inverse(1e-12).unwrap();
    let mut g = vec![0.0; chain.dof()];
    c.gradient(&f, q, &mut g);
    let g = DVector::from_vec(g);
    (&g - &pinv * (&j * &g)).norm()
}

#[test]
fn extended_newton_lands_on_critical_points_one_and_two_degrees_of_redundancy() {
    let c = wave();
    let mut checked = 0;
    // Planar 3R (r = 1): start near each GP optimum, perturb, solve.
    let chain = planar3();
    let task = plane(END);
    for q1 in [-0.9, -1.6, -0.3] {
        let start = planar_q(q1, 1.0, END).unwrap();
        let opt = optimize(&chain, &task, &c, &start, &GpOptions::default()).unwrap();
        let frames = Frames::at(&chain, &opt.q).unwrap();
        let j = faultline_redundancy::extended::task_rows(&task, &frames).unwrap();
        let p = Partition::choose(&j);
        let mut q = opt.q.clone();
        q[0] += 0.02;
        let out = solve_extended(&chain, &task, &c, &p, &mut q, &NewtonOptions::default()).unwrap();
        assert!(matches!(out, NewtonOutcome::Solved { .. }), "{out:?}");
        assert!(svd_projected_gradient(&chain, &task, &c, &q) < 1e-9);
        assert!(task.error_norm(&Frames::at(&chain, &q).unwrap()) < 1e-10);
        checked += 1;
    }
    // Planar 4R (r = 2).
    let chain4 = dh_chain("planar4", &[DhLink::revolute(1.0, 0.0, 0.0); 4]).unwrap();
    let c4 = ClosureCriterion::new("wave4", |q: &[f64]| {
        (q[0] - 0.3).cos() + 0.5 * q[1].sin() * q[2].cos() + 0.3 * q[3].sin() * q[1].cos()
    });
    let start = [-0.4, -0.9, 0.8, 0.6];
    let task4 = Task::at(TaskKind::Plane, &chain4, &start).unwrap();
    let opt = optimize(&chain4, &task4, &c4, &start, &GpOptions::default()).unwrap();
    let j = faultline_redundancy::extended::task_rows(&task4, &Frames::at(&chain4, &opt.q).unwrap()).unwrap();
    let p = Partition::choose(&j);
    assert_eq!(p.free.len(), 2);
    let mut q = opt.q.clone();
    q[1] += 0.01;
    let out = solve_extended(&chain4, &task4, &c4, &p, &mut q, &NewtonOptions::default()).unwrap();
    assert!(matches!(out, NewtonOutcome::Solved { .. }), "{out:?}");
    assert!(svd_projected_gradient(&chain4, &task4, &c4, &q) < 1e-8);
    checked += 1;
    assert!(checked >= 4);
}

#[test]
fn a_degenerate_critical_point_is_reported_as_an_algorithmic_singularity() {
    // f = (q1 − a)³ has a critical point with zero second derivative at q1 = a.
    let chain = planar3();
    let start = planar_q(-0.9, 1.0, END).unwrap();
    let a = start[0];
    let c = ClosureCriterion::new("cubic", move |q: &[f64]| (q[0] - a).powi(3)).with_gradient(
        move |q: &[f64], g: &mut [f64]| {
            g.iter_mut().for_each(|x| *x = 0.0);
            g[0] = 3.0 * (q[0] - a).powi(2);
            (q[0] - a).powi(3)
        },
    );
    let task = plane((END.0 + 1e-3, END.1));
    let j = faultline_redundancy::extended::task_rows(&task, &Frames::at(&chain, &start).unwrap()).unwrap();
    let mut q = start.to_vec();
    let out =
        solve_extended(&chain, &task, &c, &Partition::choose(&j), &mut q, &NewtonOptions::default()).unwrap();
    assert!(matches!(out, NewtonOutcome::AlgorithmicSingularity { .. }), "{out:?}");
    assert!(q.iter().all(|v| v.is_finite()));
}

#[test]
fn augmented_holds_a_criterion_and_reports_an_artificial_singularity() {
    let chain = planar3();
    let c = wave();
    let start = planar_q(-0.9, 1.0, END).unwrap();
    let f0 = c.value(&Frames::at(&chain, &start).unwrap(), &start);
    // Hold f while the end point moves a little.
    let mut q = start.to_vec();
    for k in 1..=10 {
        let p = (END.0 + 0.005 * k as f64, END.1 + 0.003 * k as f64);
        let task = plane(p);
        let out = solve_augmented(&chain, &task, &[&c], &[f0], &mut q, &NewtonOptions::default()).unwrap();
        assert!(matches!(out, NewtonOutcome::Solved { .. }), "{out:?}");
        let f = Frames::at(&chain, &q).unwrap();
        assert!((c.value(&f, &q) - f0).abs() < 1e-10);
        assert!(task.error_norm(&f) < 1e-10);
    }
    // f = q1 at the turning point of q1 on the loop (elbow straight): ∇f lies in J's row
    // space, so [J; ∇fᵀ] is singular although J is not.
    let np = (END.0 * END.0 + END.1 * END.1).sqrt();
    let q1_turn = END.1.atan2(END.0) + ((np * np - 3.0) / (2.0 * np)).acos();
    let mut q = planar_q(q1_turn, 1.0, END).unwrap().to_vec();
    let q1 = ClosureCriterion::new("q1", |q: &[f64]| q[0]);
    let opts = NewtonOptions { singular_ratio: 1e-6, ..NewtonOptions::default() };
    let out = solve_augmented(&chain, &plane(END), &[&q1], &[q1_turn + 0.01], &mut q, &opts).unwrap();
    assert!(matches!(out, NewtonOutcome::ArtificialSingularity { .. }), "{out:?}");
}

#[test]
fn null_space_of_j_and_hessian_has_the_closed_form_dimension() {
    let chain = dh_chain("planar4", &[DhLink::revolute(1.0, 0.0, 0.0); 4]).unwrap();
    let q = [0.3, -0.7, 0.9, 0.4];
    let task = Task::at(TaskKind::Plane, &chain, &q).unwrap();
    // f = (q1 − 0.3)²: H = diag(2, 0, 0, 0); null([J; H]) = {Jv = 0, v1 = 0}: dimension 1.
    let one = ClosureCriterion::new("q1", |q: &[f64]| (q[0] - 0.3).powi(2)).with_gradient(
        |q: &[f64], g: &mut [f64]| {
            g.iter_mut().for_each(|x| *x = 0.0);
            g[0] = 2.0 * (q[0] - 0.3);
            (q[0] - 0.3).powi(2)
        },
    );
    let r = algorithmic_null_space(&chain, &task, &one, &q, 1e4).unwrap();
    assert_eq!(r.dimension, 1, "singular values {}", r.singular_values);
    let f = Frames::at(&chain, &q).unwrap();
    let jfull = f.tool_jacobian();
    let v = r.basis.column(0);
    assert!(v[0].abs() < 1e-9);
    for row in 0..2 {
        let jv: f64 = (0..4).map(|k| jfull[(row, k)] * v[k]).sum();
        assert!(jv.abs() < 1e-9);
    }
    // f = (q1 − 0.3)² + (q4 − 0.1)²: J restricted to joints 2, 3 is regular here: dimension 0.
    let two = ClosureCriterion::new("q1q4", |q: &[f64]| (q[0] - 0.3).powi(2) + (q[3] - 0.1).powi(2))
        .with_gradient(|q: &[f64], g: &mut [f64]| {
            g.iter_mut().for_each(|x| *x = 0.0);
            g[0] = 2.0 * (q[0] - 0.3);
            g[3] = 2.0 * (q[3] - 0.1);
            (q[0] - 0.3).powi(2) + (q[3] - 0.1).powi(2)
        });
    assert_eq!(algorithmic_null_space(&chain, &task, &two, &q, 1e4).unwrap().dimension, 0);
    let _ = PI;
}
