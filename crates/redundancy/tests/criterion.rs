//! Criteria: analytic gradients against central differences on random D-H chains
//! (proptest), the default Hessian against closed forms, typed errors.

mod common;

use common::{cases, fd_gradient, fd_gradient_richardson};
use faultline_kinematics::strategies::chain_and_q;
use faultline_kinematics::{dh_chain, DhLink, Frames, Limits};
use faultline_redundancy::{
    ClosureCriterion, Criterion, JointLimitCriterion, Manipulability, RedundancyError, TaskKind,
};
use nalgebra::DMatrix;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(48), max_global_rejects: 100_000, ..ProptestConfig::default() })]

    /// √det(JJᵀ)'s analytic gradient equals Richardson-extrapolated central differences to 1e-6
    /// relative to ‖∇w‖ + w, for every task kind, on random mixed revolute/prismatic chains.
    #[test]
    fn manipulability_gradient_matches_central_differences((chain, q) in chain_and_q(2, 9), kind in 0..3usize) {
        let task = [TaskKind::Plane, TaskKind::Position, TaskKind::Pose][kind];
        let c = Manipulability::new(task);
        let frames = Frames::at(&chain, &q).unwrap();
        let mut g = vec![0.0; chain.dof()];
        let w = c.gradient(&frames, &q, &mut g);
        prop_assume!(w > 1e-3);
        prop_assert!((w - c.value(&frames, &q)).abs() <= 1e-12 * w.max(1.0));
        // Near a singularity w's higher derivatives grow like powers of 1/σ: Richardson's
        // O(h⁴) differences keep the oracle accurate there.
        let fd = fd_gradient_richardson(&chain, &c, &q, 1e-4);
        let scale = g.iter().map(|x| x * x).sum::<f64>().sqrt() + w;
        for i in 0..q.len() {
            prop_assert!((g[i] - fd[i]).abs() <= 1e-6 * scale, "joint {}: analytic {} fd {} (w {})", i + 1, g[i], fd[i], w);
        }
    }

    /// The joint-limit criterion's gradient equals central differences.
    #[test]
    fn joint_limit_gradient_matches_central_differences((mut chain, q) in chain_and_q(1, 9)) {
        for (i, j) in chain.joints.iter_mut().enumerate() {
            j.limits = Some(Limits { lower: -1.0 - i as f64 * 0.3, upper: 0.5 + i as f64 * 0.1 });
        }
        let c = JointLimitCriterion::new(&chain).unwrap();
        let frames = Frames::at(&chain, &q).unwrap();
        let mut g = vec![0.0; chain.dof()];
        c.gradient(&frames, &q, &mut g);
        let fd = fd_gradient(&chain, &c, &q, 1e-5);
        for i in 0..q.len() {
            prop_assert!((g[i] - fd[i]).abs() <= 1e-8 * (1.0 + g[i].abs()));
        }
    }
}

/// f = Σ_i sin(q_i) q_{i+1}² with its closed-form gradient and Hessian.
fn wavy() -> ClosureCriterion {
    ClosureCriterion::new("wavy", |q: &[f64]| {
        (0..q.len() - 1).map(|i| q[i].sin() * q[i + 1] * q[i + 1]).sum()
    })
    .with_gradient(|q: &[f64], g: &mut [f64]| {
        g.iter_mut().for_each(|x| *x = 0.0);
        let mut f = 0.0;
        for i in 0..q.len() - 1 {
            f += q[i].sin() * q[i + 1] * q[i + 1];
            g[i] += q[i].cos() * q[i + 1] * q[i + 1];
            g[i + 1] += 2.0 * q[i].sin() * q[i + 1];
        }
        f
    })
}

fn wavy_hessian(q: &[f64]) -> DMatrix<f64> {
    let n = q.len();
    let mut h = DMatrix::zeros(n, n);
    for i in 0..n - 1 {
        h[(i, i)] += -q[i].sin() * q[i + 1] * q[i + 1];
        h[(i, i + 1)] += 2.0 * q[i].cos() * q[i + 1];
        h[(i + 1, i)] += 2.0 * q[i].cos() * q[i + 1];
        h[(i + 1, i + 1)] += 2.0 * q[i].sin();
    }
    h
}

#[test]
fn default_hessian_matches_closed_form_to_1e8() {
    let chain = dh_chain("chain5", &[DhLink::revolute(0.5, 0.1, 0.3); 5]).unwrap();
    let c = wavy();
    let mut checked = 0;
    for s in 0..20 {
        let q: Vec<f64> = (0..5).map(|i| ((s * 7 + i * 3) as f64 * 0.37).sin() * 2.5).collect();
        let mut h = DMatrix::zeros(5, 5);
        c.hessian(&chain, &q, &mut h).unwrap();
        let exact = wavy_hessian(&q);
        let err = (&h - &exact).norm() / exact.norm().max(1e-12);
        assert!(err < 1e-8, "relative Hessian error {err:e} at {q:?}");
        checked += 1;
    }
    assert!(checked >= 20);
}

#[test]
fn closure_fd_gradient_matches_analytic() {
    let analytic = wavy();
    let fd_only = ClosureCriterion::new("wavy-fd", |q: &[f64]| {
        (0..q.len() - 1).map(|i| q[i].sin() * q[i + 1] * q[i + 1]).sum()
    });
    let chain = dh_chain("chain5", &[DhLink::revolute(0.5, 0.1, 0.3); 5]).unwrap();
    let q = [0.3, -1.2, 2.0, 0.7, -0.4];
    let frames = Frames::at(&chain, &q).unwrap();
    let (mut a, mut b) = (vec![0.0; 5], vec![0.0; 5]);
    analytic.gradient(&frames, &q, &mut a);
    fd_only.gradient(&frames, &q, &mut b);
    for i in 0..5 {
        assert!((a[i] - b[i]).abs() < 1e-9, "{a:?} {b:?}");
    }
}

#[test]
fn joint_limit_criterion_without_limits_is_a_typed_error() {
    let chain = dh_chain("free", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
    assert!(matches!(JointLimitCriterion::new(&chain), Err(RedundancyError::ConstantCriterion { .. })));
}

#[test]
fn manipulability_of_planar_two_link_is_the_closed_form() {
    // Planar 2R with links a1, a2: w = a1 a2 |sin q2| (Yoshikawa).
    let chain = dh_chain("2r", &[DhLink::revolute(0.7, 0.0, 0.0), DhLink::revolute(0.4, 0.0, 0.0)]).unwrap();
    let c = Manipulability::new(TaskKind::Plane);
    for k in 0..30 {
        let q = [0.2 * k as f64 - 3.0, 0.21 * k as f64 - 3.1];
        let w = c.value(&Frames::at(&chain, &q).unwrap(), &q);
        assert!((w - 0.7 * 0.4 * q[1].sin().abs()).abs() < 1e-12, "{w}");
    }
}
