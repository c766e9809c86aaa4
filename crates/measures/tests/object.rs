//! o_i(Ω_k): the paper's (14) written out literally equals (6) by direct summation, and
//! o_i vanishes beyond its link (16).

mod common;

use common::{brute_e2, close, cloud_moments, scene};
use faultline_kinematics::{Frames, JointKind};
use faultline_measures::{
    object_gradients, object_measures, EuclideanDistance, JointErrors, Measures, PathLength, Phi, Workspace,
};
use proptest::prelude::*;

proptest! {
    /// (14): ∫ρ‖r*‖² = m‖p × z‖² + 2 z × (p × z)·h + z·I z (p from o_{i-1} to o_k, h and I
    /// in world axes about o_k), times φ — against (6), direct summation over the points.
    #[test]
    fn equation_14_equals_equation_6((chain, q, clouds, bounds) in scene(1, 10), pick in 0usize..100) {
        let n = q.len();
        let k = 1 + pick % n;
        let frames = Frames::at(&chain, &q).unwrap();
        let m = cloud_moments(&clouds[k - 1]);
        let errors = JointErrors::calibration(&bounds.iter().map(|b| b.abs()).collect::<Vec<_>>()).unwrap();
        let mut ws = Workspace::new(n);
        let mut out = Measures::new(n);
        for (phi, euclid) in [(&EuclideanDistance as &dyn Phi, true), (&PathLength as &dyn Phi, false)] {
            object_measures(&frames, k, &m, phi, &errors, &mut ws, &mut out).unwrap();
            let pose = frames.link_poses[k];
            let r = pose.rotation.to_rotation_matrix();
            let hw = r * m.h;
            let iw = r.matrix() * m.inertia * r.matrix().transpose();
            for i in 0..n {
                let qe = errors.value[i];
                let eq6: f64 = if i < k {
                    clouds[k - 1].iter().map(|(p, w)| w * brute_e2(&frames, i, qe, &(pose * p), euclid)).sum()
                } else {
                    0.0
                };
                let expected = if i >= k {
                    0.0
                } else {
                    match frames.kinds[i] {
                        JointKind::Revolute => {
                            let z = frames.axes[i].direction.into_inner();
                            let p = pose.translation.vector - frames.axes[i].point.coords;
                            let eq14 = m.m * p.cross(&z).norm_squared() + 2.0 * z.cross(&p.cross(&z)).dot(&hw) + z.dot(&(iw * z));
                            phi.value(qe) * eq14
                        }
                        JointKind::Prismatic => qe * qe * m.m, // (15)
                    }
                };
                prop_assert!(close(out.value[i], expected, 1e-12, 1e-13), "joint {}: {} vs (14) {}", i + 1, out.value[i], expected);
                prop_assert!(close(expected, eq6, 1e-10, 1e-12), "joint {}: (14) {} vs (6) {}", i + 1, expected, eq6);
            }
        }
    }

    /// (16), (18): ∂o_i/∂q_j vanishes unless i < j ≤ k (calibration errors, no φ′ term).
    #[test]
    fn gradient_zero_pattern((chain, q, clouds, bounds) in scene(2, 10), pick in 0usize..100) {
        let n = q.len();
        let k = 1 + pick % n;
        let frames = Frames::at(&chain, &q).unwrap();
        let m = cloud_moments(&clouds[k - 1]);
        let errors = JointErrors::calibration(&bounds.iter().map(|b| b.abs()).collect::<Vec<_>>()).unwrap();
        let mut ws = Workspace::new(n);
        let mut out = Measures::new(n);
        object_gradients(&frames, k, &m, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        for i in 1..=n {
            for j in 1..=n {
                if !(i < j && j <= k) {
                    prop_assert_eq!(out.gradient_of(i)[j - 1], 0.0, "d o_{}/dq_{} with k = {}", i, j, k);
                }
            }
        }
    }
}
