//! The wide-vector build of forward kinematics against the baseline one: the same IEEE
//! operations in the same order, so every frame, axis and Jacobian entry is the same to the
//! last bit (on a CPU without AVX2 both runs take the baseline path and agree trivially).

use faultline_kinematics::strategies::{dh_chain_of, joint_chain_of};
use faultline_kinematics::trig::half_angle_block;
use faultline_kinematics::vector::{scalar, vectorized};
use faultline_kinematics::{Chain, Frames};
use nalgebra::{Matrix6xX, Point3};
use proptest::prelude::*;

/// Every number in `frames` and the tool Jacobian, as bits.
fn bits(frames: &Frames) -> Vec<u64> {
    let mut out = Vec::new();
    for pose in frames.link_poses() {
        out.extend(pose.translation.vector.iter().chain(pose.rotation.coords.iter()).map(|v| v.to_bits()));
    }
    for r in frames.link_rotations() {
        out.extend(r.iter().map(|v| v.to_bits()));
    }
    for axis in frames.axes() {
        out.extend(axis.point.coords.iter().chain(axis.direction.iter()).map(|v| v.to_bits()));
    }
    let tool = &frames.tool_pose();
    out.extend(tool.translation.vector.iter().chain(tool.rotation.coords.iter()).map(|v| v.to_bits()));
    let mut jacobian = Matrix6xX::zeros(frames.dof());
    let p = Point3::from(tool.translation.vector);
    frames.jacobian_into(frames.dof(), &p, &mut jacobian).unwrap();
    out.extend(jacobian.iter().map(|v| v.to_bits()));
    out
}

/// A chain in either form (D-H, or general joints with URDF-like and arbitrary placements)
/// and a configuration, some joints beyond ±4.7 rad so that both trigonometry branches run.
fn chain_and_wide_q() -> impl Strategy<Value = (Chain, Vec<f64>)> {
    prop_oneof![dh_chain_of(1, 20), joint_chain_of(1, 20)].prop_flat_map(|chain| {
        let n = chain.dof();
        (Just(chain), proptest::collection::vec(-8.0..8.0f64, n))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// FK and the tool Jacobian, baseline against wide, bit for bit.
    #[test]
    fn frames_are_the_same_bits_either_way((chain, q) in chain_and_wide_q()) {
        let wide = bits(&Frames::at(&chain, &q).unwrap());
        // the Jacobian inside `bits` is computed in each mode too
        let baseline = scalar(|| bits(&Frames::at(&chain, &q).unwrap()));
        prop_assert_eq!(wide, baseline);
    }

    /// The half-angle block (the branch-free polynomials and libm's fallback) either way.
    #[test]
    fn half_angles_are_the_same_bits_either_way(q in proptest::collection::vec(-8.0..8.0f64, 1..20), from in 0usize..20) {
        let (s, c) = half_angle_block(&q, from);
        let (bs, bc) = scalar(|| half_angle_block(&q, from));
        let as_bits = |a: [f64; 8]| a.map(f64::to_bits);
        prop_assert_eq!((as_bits(s), as_bits(c)), (as_bits(bs), as_bits(bc)));
    }
}

/// `vectorized` hands back what its closure returns, in either mode.
#[test]
fn vectorized_returns_the_closures_value() {
    let v: Vec<f64> = (1..=9).map(f64::from).collect();
    let dot = || v.iter().zip(&v).map(|(a, b)| a * b).sum::<f64>();
    assert_eq!(vectorized(dot), 285.0);
    assert_eq!(scalar(|| vectorized(dot)), 285.0);
}
