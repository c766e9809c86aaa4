//! The point error e_i (1)-(4) against the point's true motion.

mod common;

use common::{brute_e2, close};
use faultline_composite::{InputError, Quantity};
use faultline_kinematics::{strategies::chain_and_q, Frames};
use faultline_measures::{point_error_squared, EuclideanDistance, MeasuresError, PathLength, Phi};
use nalgebra::Point3;
use proptest::prelude::*;

proptest! {
    /// e_i² from (1)/(4) equals the squared distance the point really moves (Euclidean) or
    /// its squared arc length (path length), and 0 for joints beyond its link.
    #[test]
    fn equals_true_motion((chain, q) in chain_and_q(1, 10), local in proptest::array::uniform3(-1.0..1.0f64), qe in -3.0..3.0f64, pick in 0usize..100) {
        let n = q.len();
        let link = pick % (n + 1); // 0 (the base) ..= n
        let frames = Frames::at(&chain, &q).unwrap();
        let local = Point3::from(local);
        let x = frames.link_poses()[link] * local;
        for (phi, euclid) in [(&EuclideanDistance as &dyn Phi, true), (&PathLength as &dyn Phi, false)] {
            for joint in 0..n {
                let e2 = point_error_squared(&frames, link, &local, joint, qe, phi).unwrap();
                let expected = if joint + 1 > link { 0.0 } else { brute_e2(&frames, joint, qe, &x, euclid) };
                prop_assert!(close(e2, expected, 1e-10, 1e-12), "joint {}: {} vs {}", joint + 1, e2, expected);
            }
        }
    }
}

#[test]
fn bad_indices_and_values_are_errors() {
    let chain =
        faultline_kinematics::dh_chain("one", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0)])
            .unwrap();
    let f = Frames::at(&chain, &[0.0]).unwrap();
    let p = Point3::origin();
    assert!(matches!(
        point_error_squared(&f, 2, &p, 0, 0.1, &PathLength),
        Err(MeasuresError::Input(InputError::LinkOutOfRange { link: 2, n: 1 }))
    ));
    assert!(matches!(
        point_error_squared(&f, 1, &p, 1, 0.1, &PathLength),
        Err(MeasuresError::Input(InputError::JointIndexOutOfRange { index: 1, n: 1 }))
    ));
    assert!(matches!(
        point_error_squared(&f, 1, &p, 0, f64::NAN, &PathLength),
        Err(MeasuresError::Input(InputError::NonFinite { quantity: Quantity::JointError, joint: 1, .. }))
    ));
}
