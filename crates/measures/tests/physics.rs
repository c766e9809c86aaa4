//! The physics identity: with ρ the mass density, path length and q̃ = 1, δ̂_i is M_ii,
//! the joint-space inertia matrix's diagonal (the outboard pass itself is tested in
//! faultline-composite).

mod common;

use faultline_kinematics::Frames;
use faultline_measures::{multi_object_measures, MeasureScratch, Measures, PathLength};
use faultline_moments::Moments;
use nalgebra::{DMatrix, Matrix3, Matrix6xX, Point3, Vector3};
use proptest::prelude::*;

/// M(q) by the textbook sum over links of m J_vᵀJ_v + J_ωᵀ I J_ω at each centre of mass —
/// an oracle independent of the outboard recursion.
fn mass_matrix(frames: &Frames, inertials: &[(f64, Vector3<f64>, Matrix3<f64>)]) -> DMatrix<f64> {
    let n = frames.dof();
    let mut m = DMatrix::zeros(n, n);
    let mut jac = Matrix6xX::zeros(n);
    for (k, (mass, com, ic)) in inertials.iter().enumerate() {
        let pose = frames.link_poses()[k + 1];
        let c = pose * Point3::from(*com);
        frames.jacobian_into(k + 1, &c, &mut jac).unwrap();
        let r = pose.rotation.to_rotation_matrix();
        let iw = r.matrix() * ic * r.matrix().transpose();
        let jv = jac.rows(0, 3);
        let jw = jac.rows(3, 3);
        m += jv.transpose() * jv * *mass + jw.transpose() * iw * jw;
    }
    m
}

proptest! {
    /// Identity 5 on random D-H chains (revolute and prismatic): δ̂_i = M_ii.
    #[test]
    fn physical_measure_is_mass_matrix_diagonal(
        (chain, q) in faultline_kinematics::strategies::chain_and_q(1, 12),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 12),
    ) {
        let n = chain.dof();
        let inertials = &inertials[..n];
        let frames = Frames::at(&chain, &q).unwrap();
        // The base (frame 0) carries a mass too, which moves with no joint and must not count.
        let base = Moments::from_inertial(3.0, Vector3::new(0.1, 0.2, 0.3), Matrix3::identity());
        let moments: Vec<Moments> = std::iter::once(base).chain(inertials.iter().map(|(m, c, i)| Moments::from_inertial(*m, *c, *i))).collect();
        let mut ws = MeasureScratch::new(n);
        let mut out = Measures::new(n);
        multi_object_measures(&frames, &moments, &PathLength, &common::constant_errors(&vec![1.0; n]).unwrap(), &mut ws, &mut out).unwrap();
        let m = mass_matrix(&frames, inertials);
        for i in 0..n {
            prop_assert!((out.value[i] - m[(i, i)]).abs() <= 1e-10 * m[(i, i)].abs().max(1e-9), "joint {}: {} vs M_ii {}", i + 1, out.value[i], m[(i, i)]);
        }
    }
}
