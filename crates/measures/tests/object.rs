//! o_i(Ω_k): the paper's (14) written out literally equals (6) by direct summation, and
//! o_i vanishes beyond its link (16).

mod common;

use common::{brute_e2, close, cloud_moments, scene};
use faultline_kinematics::{Frames, JointKind};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, EuclideanDistance, MeasureScratch, Measures, Object,
    PathLength, Phi,
};
use proptest::prelude::*;

/// One case's inputs: the object on link k = 1 + pick mod n (its cloud's moments), the
/// frames at q, constant errors |bounds|, and a fresh workspace and output.
struct Setup {
    n: usize,
    k: usize,
    frames: Frames,
    m: faultline_moments::Moments,
    errors: faultline_composite::JointErrors,
    ws: MeasureScratch,
    out: Measures,
}

impl Setup {
    fn new(
        chain: &faultline_kinematics::Chain,
        q: &[f64],
        clouds: &[common::Cloud],
        bounds: &[f64],
        pick: usize,
    ) -> Self {
        let n = q.len();
        let k = 1 + pick % n;
        let errors = common::constant_errors(&bounds.iter().map(|b| b.abs()).collect::<Vec<_>>()).unwrap();
        Setup {
            n,
            k,
            frames: Frames::at(chain, q).unwrap(),
            m: cloud_moments(&clouds[k - 1]),
            errors,
            ws: MeasureScratch::new(n),
            out: Measures::new(n),
        }
    }
}

proptest! {
    /// (14): ∫ρ‖r*‖² = m‖p × z‖² + 2 z × (p × z)·h + z·I z (p from o_{i-1} to o_k, h and I
    /// in world axes about o_k), times φ — against (6), direct summation over the points.
    #[test]
    fn equation_14_equals_equation_6((chain, q, clouds, bounds) in scene(1, 10), pick in 0usize..100) {
        let Setup { n, k, frames, m, errors, mut ws, mut out } = Setup::new(&chain, &q, &clouds, &bounds, pick);
        for (phi, euclid) in [(&EuclideanDistance as &dyn Phi, true), (&PathLength as &dyn Phi, false)] {
            multi_object_measures(&frames, &Object { link: k, moments: &m }, phi, &errors, &mut ws, &mut out).unwrap();
            let pose = frames.link_poses()[k];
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
                // (14) and the size of its terms: they can cancel, so the comparison is
                // relative to the largest term, not to the (possibly much smaller) sum.
                let (expected, size) = if i >= k {
                    (0.0, 0.0)
                } else {
                    match frames.kinds()[i] {
                        JointKind::Revolute => {
                            let z = frames.axes()[i].direction.into_inner();
                            let p = pose.translation.vector - frames.axes()[i].point.coords;
                            let terms = [
                                m.m * p.cross(&z).norm_squared(),
                                2.0 * z.cross(&p.cross(&z)).dot(&hw),
                                z.dot(&(iw * z)),
                            ];
                            let f = phi.value(qe);
                            (f * terms.iter().sum::<f64>(), f * terms.iter().map(|t| t.abs()).fold(0.0, f64::max))
                        }
                        JointKind::Prismatic => (qe * qe * m.m, qe * qe * m.m), // (15)
                    }
                };
                prop_assert!(
                    (out.value[i] - expected).abs() <= 1e-12 * size.max(1e-13),
                    "joint {}: {} vs (14) {}",
                    i + 1,
                    out.value[i],
                    expected
                );
                prop_assert!(close(expected, eq6, 1e-10, 1e-12), "joint {}: (14) {} vs (6) {}", i + 1, expected, eq6);
            }
        }
    }

    /// (16), (18): ∂o_i/∂q_j vanishes unless i < j ≤ k (calibration errors, no φ′ term).
    #[test]
    fn gradient_zero_pattern((chain, q, clouds, bounds) in scene(2, 10), pick in 0usize..100) {
        let Setup { n, k, frames, m, errors, mut ws, mut out } = Setup::new(&chain, &q, &clouds, &bounds, pick);
        multi_object_gradients(&frames, &Object { link: k, moments: &m }, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        for i in 1..=n {
            for j in 1..=n {
                if !(i < j && j <= k) {
                    prop_assert_eq!(out.gradient_row(i - 1)[j - 1], 0.0, "d o_{}/dq_{} with k = {}", i, j, k);
                }
            }
        }
    }
}

proptest! {
    /// (38): for a fixed error, o_i ≥ φ·λ_min(I_c) with I_c = I − (1/m)HᵀH the object's
    /// inertia about its centroid, with equality exactly when joint i's axis passes through
    /// the centroid along I_c's smallest-eigenvalue eigenvector.
    #[test]
    fn equation_38_global_minimum(cloud in common::cloud(), t in proptest::array::uniform3(-1.0..1.0f64), r in proptest::array::uniform3(-3.0..3.0f64), qe in 0.05..1.0f64) {
        use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
        let m = cloud_moments(&cloud);
        let c = m.h / m.m;
        let hh = {
            let h = m.h;
            Matrix3::new(0.0, -h.z, h.y, h.z, 0.0, -h.x, -h.y, h.x, 0.0)
        };
        let ic = m.inertia - hh.transpose() * hh / m.m;
        let eig = ic.symmetric_eigen();
        let (kmin, lmin) = eig.eigenvalues.iter().enumerate().fold((0, f64::INFINITY), |b, (i, &v)| if v < b.1 { (i, v) } else { b });
        let v3 = eig.eigenvectors.column(kmin).into_owned();
        let bound = EuclideanDistance.value(qe) * lmin;
        // One revolute joint with a zero-length link, so link 1's frame is frame 0 turned by q.
        let chain = faultline_kinematics::dh_chain("one", &[faultline_kinematics::DhLink::revolute(0.0, 0.0, 0.0)]).unwrap();
        let errors = common::constant_errors(&[qe]).unwrap();
        let mut ws = MeasureScratch::new(1);
        let mut out = Measures::new(1);
        // Any axis placement: the measure is at least the bound.
        let any = chain.clone().with_base(Isometry3::new(Vector3::from(t), Vector3::from(r)));
        let f = Frames::at(&any, &[0.0]).unwrap();
        // The object is given in link frame 1; express it in that frame for this base.
        multi_object_measures(&f, &Object { link: 1, moments: &m }, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        prop_assert!(out.value[0] >= bound * (1.0 - 1e-9) - 1e-15, "{} < bound {}", out.value[0], bound);
        // The axis through the centroid along v3 (in link-1 coordinates, which at q = 0 and
        // base = identity are the world's): place frame 0 there, so z_0 = v3 through c.
        let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::rotation_between(&Vector3::z(), &v3).unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)));
        let place = Isometry3::from_parts(Translation3::from(c), rot);
        // Re-express the object in the new link frame so it stays where it was in the world.
        let m_local = m.transformed(&place.inverse());
        let f = Frames::at(&chain.clone().with_base(place), &[0.0]).unwrap();
        multi_object_measures(&f, &Object { link: 1, moments: &m_local }, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        prop_assert!((out.value[0] - bound).abs() <= 1e-9 * bound.max(1e-12) + 1e-14, "{} vs bound {}", out.value[0], bound);
    }
}
