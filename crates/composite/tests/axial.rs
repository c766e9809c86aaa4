//! The axial pass (the outboard pass in the joints' own frames, straight from q) against
//! the world-axes outboard pass at `Frames::at(chain, q)` — itself checked against direct
//! sums in `outboard.rs` — on random chains of every joint form, and its typed errors.

mod common;

use common::{any_chain_and_q, links_from, with_base, Inertial};
use faultline_composite::{
    outboard_axial_moments_from_q, outboard_moments, AxialMoments, Input, InputError, LocalChain, Outboard,
    Quantity,
};
use faultline_kinematics::{dh_chain, Chain, DhLink, Frames};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

/// Checks every joint's U_i and ẑ_i·I*_i ẑ_i of the axial pass against the world pass; the
/// tolerance scales with Σ_{k≥i} (tr I_k + m_k |p_k − p_i|²), the size of the terms
/// that cancel. Returns the number of values compared.
fn compare(chain: &Chain, q: &[f64], moments: &[Moments]) -> usize {
    let n = chain.dof();
    let frames = Frames::at(chain, q).unwrap();
    let mut world = vec![Outboard::ZERO; n];
    outboard_moments(&frames, moments, &mut world).unwrap();
    let mut axial = vec![AxialMoments::ZERO; n];
    outboard_axial_moments_from_q(&LocalChain::new(chain), q, moments, &mut axial).unwrap();
    for i in 0..n {
        let axis = &frames.axes()[i];
        let expected = world[i].about_axis(&axis.direction);
        let scale: f64 = (i + 1..=n)
            .map(|k| {
                let m = &moments[k];
                let d = frames.link_poses()[k].translation.vector - axis.point.coords;
                m.inertia.trace() + m.m * d.norm_squared() + 2.0 * m.h.norm() * d.norm()
            })
            .sum();
        assert!(
            (axial[i].about_axis - expected).abs() <= 1e-12 * scale,
            "joint {}: axial {} vs world {expected} (scale {scale})",
            i + 1,
            axial[i].about_axis
        );
        assert!((axial[i].mass - world[i].mass).abs() <= 1e-13 * world[i].mass, "joint {} mass", i + 1);
    }
    n
}

proptest! {
    /// Any joint form (URDF-like `after` = identity or not, right-angle or arbitrary
    /// placements, axes along ±x, ±y, ±z or anywhere, revolute and prismatic).
    #[test]
    fn axial_pass_equals_world_pass_general_chains(
        chain in faultline_kinematics::strategies::joint_chain_of(1, 10),
        q in proptest::collection::vec(-3.1..3.1f64, 10),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 10),
    ) {
        let n = chain.dof();
        prop_assert_eq!(compare(&chain, &q[..n], &with_base(&inertials[..n])), n);
    }

    /// D-H chains: `before` the identity, the link transform in `after`.
    #[test]
    fn axial_pass_equals_world_pass_dh_chains(
        (chain, q) in faultline_kinematics::strategies::chain_and_q(1, 10),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 10),
    ) {
        let n = chain.dof();
        prop_assert_eq!(compare(&chain, &q, &with_base(&inertials[..n])), n);
    }

    /// Weighted-point moments (any h, not only a mass at a centroid), `None` links skipped
    /// by the unchecked form exactly as empty moments.
    #[test]
    fn axial_pass_skips_links_without_objects(
        chain in faultline_kinematics::strategies::joint_chain_of(2, 8),
        q in proptest::collection::vec(-3.1..3.1f64, 8),
        objects in proptest::collection::vec(faultline_moments::strategies::moments(), 9),
        keep in proptest::collection::vec(any::<bool>(), 9),
    ) {
        let n = chain.dof();
        let q = &q[..n];
        let local = LocalChain::new(&chain);
        let moments: Vec<Moments> =
            (0..=n).map(|k| if keep[k] { objects[k] } else { Moments::default() }).collect();
        compare(&chain, q, &moments);
        let (mut full, mut some) = (vec![AxialMoments::ZERO; n], vec![AxialMoments::ZERO; n]);
        outboard_axial_moments_from_q(&local, q, &moments, &mut full).unwrap();
        outboard_axial_moments_from_q(&local, q, &links_from(|k| keep[k].then(|| &objects[k])), &mut some).unwrap();
        for i in 0..n {
            prop_assert!((full[i].about_axis - some[i].about_axis).abs() <= 1e-12 * (1.0 + full[i].about_axis.abs()));
            prop_assert_eq!(full[i].mass, some[i].mass);
        }
    }
}

/// Right-angle placements take the permutation path: on a D-H chain with α ∈ {0, ±π/2, π}
/// every placement is a signed permutation, and the result still matches the world pass.
#[test]
fn right_angle_dh_placements_are_permutations() {
    use std::f64::consts::{FRAC_PI_2, PI};
    let links = [
        DhLink::revolute(0.0, 0.4, FRAC_PI_2),
        DhLink::revolute(0.5, 0.0, 0.0),
        DhLink::revolute(0.1, 0.0, -FRAC_PI_2),
        DhLink::revolute(0.0, 0.3, PI),
        DhLink::prismatic(0.2, 0.1, FRAC_PI_2, 0.0),
    ];
    let chain = dh_chain("right angles", &links).unwrap();
    let local = LocalChain::new(&chain);
    assert_eq!(local.permutations(), 2 * chain.dof() - 1);
    let inertials: Vec<Inertial> = (0..5)
        .map(|k| {
            (1.0 + k as f64, Vector3::new(0.1, -0.2, 0.05 * k as f64), Matrix3::from_diagonal_element(0.02))
        })
        .collect();
    for q in [[0.0; 5], [0.3, -1.2, 2.0, 0.7, 0.25], [3.0, 1.0, -2.5, -0.4, -0.6]] {
        assert_eq!(compare(&chain, &q, &with_base(&inertials)), 5);
    }
    // a general twist is not a permutation, and is still right: joint 1's α = 0.7 is in
    // link 1's placement in joint 1's frame only (joint 2's `before` is the identity)
    let twisted =
        dh_chain("twisted", &[DhLink::revolute(0.3, 0.1, 0.7), DhLink::revolute(0.2, 0.0, 0.0)]).unwrap();
    assert_eq!(LocalChain::new(&twisted).permutations(), 2);
    assert_eq!(compare(&twisted, &[0.4, -0.9], &with_base(&inertials[..2])), 2);
}

/// Regression: the turn of the joint frame onto the axis came from nalgebra's
/// `rotation_between`, whose acos(z·a) loses the angle near ±z (the identity for an axis
/// 10⁻⁸ rad off z), so a link with products of inertia was turned about the wrong line.
#[test]
fn axis_near_z_is_turned_onto_exactly() {
    use faultline_kinematics::{Joint, JointKind, LinkBody};
    use nalgebra::{Isometry3, Unit};
    for (ax, ay, az) in [(0.0, 1e-7, 1.0), (1e-9, 0.0, 1.0), (3e-8, -2e-8, -1.0), (1.0, 1e-8, 0.0)] {
        let joint = |name: &str, axis: Vector3<f64>| Joint {
            name: name.into(),
            kind: JointKind::Revolute,
            limits: None,
            before: Isometry3::translation(0.1, 0.2, 0.3),
            axis: Unit::new_normalize(axis),
            after: Isometry3::identity(),
        };
        let joints = vec![joint("a", Vector3::new(ax, ay, az)), joint("b", Vector3::new(ay, az, ax))];
        let bodies = (0..3).map(|k| LinkBody { name: format!("l{k}"), ..Default::default() }).collect();
        let chain = Chain::new("near z", joints, bodies, Isometry3::identity()).unwrap();
        let products = Matrix3::new(0.3, 0.1, -0.05, 0.1, 0.2, 0.04, -0.05, 0.04, 0.25);
        let inertials: Vec<Inertial> =
            vec![(2.0, Vector3::new(0.3, -0.1, 0.2), products), (1.0, Vector3::new(0.0, 0.4, 0.1), products)];
        assert_eq!(compare(&chain, &[0.4, -1.1], &with_base(&inertials)), 2, "axis ({ax}, {ay}, {az})");
    }
}

/// q of the wrong length, not finite or beyond ±10⁶, and non-finite moments, are typed
/// errors naming the input and the joint or link.
#[test]
fn axial_pass_rejects_bad_input() {
    let chain = LocalChain::new(&dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap());
    let good = vec![Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros()); 3];
    let mut out = [AxialMoments::ZERO; 2];
    assert_eq!(
        outboard_axial_moments_from_q(&chain, &[0.0], &good, &mut out),
        Err(InputError::WrongLength { input: Input::Configuration, expected: 2, got: 1 })
    );
    assert!(matches!(
        outboard_axial_moments_from_q(&chain, &[0.0, f64::NAN], &good, &mut out),
        Err(InputError::NonFinite { quantity: Quantity::JointValue, joint: 2, .. })
    ));
    assert!(matches!(
        outboard_axial_moments_from_q(&chain, &[2e6, 0.0], &good, &mut out),
        Err(InputError::TooLarge { quantity: Quantity::JointValue, joint: 1, .. })
    ));
    let mut bad = good.clone();
    bad[2].h.y = f64::INFINITY;
    assert_eq!(
        outboard_axial_moments_from_q(&chain, &[0.0, 0.0], &bad, &mut out),
        Err(InputError::NonFiniteMoments { link: 2 })
    );
    assert_eq!(
        outboard_axial_moments_from_q(&chain, &[0.0, 0.0], &good, &mut out[..1]),
        Err(InputError::WrongLength { input: Input::Outboard, expected: 2, got: 1 })
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The pass in the joints' own frames, compiled for the CPU's wide vector instructions
    /// (AVX2 where it has them), gives the baseline build's numbers bit for bit, on D-H and
    /// general chains (signed-permutation and general placements, both joint kinds).
    #[test]
    fn the_local_pass_is_the_same_bits_with_wide_vectors(
        (chain, q) in any_chain_and_q(1, 16),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 16),
    ) {
        let n = chain.dof();
        let moments = with_base(&inertials[..n]);
        let local = LocalChain::new(&chain);
        let pass = || {
            let mut out = vec![AxialMoments::ZERO; n];
            outboard_axial_moments_from_q(&local, &q, &moments, &mut out).unwrap();
            out.iter().flat_map(|a| [a.mass.to_bits(), a.about_axis.to_bits()]).collect::<Vec<u64>>()
        };
        let wide = pass();
        prop_assert_eq!(wide, faultline_kinematics::vector::scalar(pass));
    }
}
