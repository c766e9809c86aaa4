//! The outboard pass (25)-(30) against direct sums of each link's moments moved to the
//! world and shifted to the joint's axis point, and its typed input errors.

mod common;

use common::{any_chain_and_q, links_from, with_base, WithSplit};
use faultline_composite::{
    outboard_axial_moments, outboard_mass_moments, outboard_moments, outboard_moments_each, AxialMoments,
    Input, InputError, LinkMoments, Outboard, OutboardMass,
};
use faultline_kinematics::Frames;
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

proptest! {
    /// The outboard pass equals summing each link's shifted moments directly — over the
    /// link moments as they are and over their split ([`LinkMoments::split`]), whose
    /// visiting form hands each joint what its slice form writes, bit for bit, joint n first.
    #[test]
    fn outboard_equals_direct_sums(
        (chain, q) in faultline_kinematics::strategies::chain_and_q(1, 10),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 10),
    ) {
        let n = chain.dof();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = with_base(&inertials[..n]);
        let (mut plain, mut split) = (vec![Outboard::ZERO; n], vec![Outboard::ZERO; n]);
        outboard_moments(&frames, &moments, &mut plain).unwrap();
        let links = LinkMoments::new(moments.clone()).unwrap();
        outboard_moments(&frames, &links, &mut split).unwrap();
        let mut seen = Vec::new();
        outboard_moments_each(&frames, &links, |i, o| seen.push((i, *o))).unwrap();
        let expected: Vec<(usize, Outboard)> = split.iter().copied().enumerate().rev().collect();
        prop_assert_eq!(seen, expected);
        for (i, out) in (0..n).flat_map(|i| [(i, &plain), (i, &split)]) {
            let p = frames.axes()[i].point.coords;
            let mut mass = 0.0;
            let mut h = Vector3::zeros();
            let mut inertia = Matrix3::zeros();
            for (k, mk) in moments.iter().enumerate().skip(i + 1) {
                let w = mk.transformed(&frames.link_poses()[k]);
                mass += w.m;
                h += w.h - p * w.m;
                inertia += w.inertia_about(&p);
            }
            prop_assert!((out[i].mass - mass).abs() < 1e-12 * mass.max(1.0));
            prop_assert!((out[i].first_moment - h).norm() < 1e-10 * (1.0 + h.norm()));
            prop_assert!((out[i].inertia - inertia).norm() < 1e-10 * (1.0 + inertia.norm()));
        }
    }

    /// The mass-only pass: U and h* bit for bit the full pass's, and the polar moment the
    /// direct sum Σ ∫ρ‖x − p_i‖² = Σ ½ tr of each link's inertia about p_i (= ½ tr I*).
    #[test]
    fn mass_pass_equals_the_full_pass_and_direct_polar_sums(
        (chain, q) in faultline_kinematics::strategies::chain_and_q(1, 10),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 10),
    ) {
        let n = chain.dof();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = with_base(&inertials[..n]);
        let mut full = vec![Outboard::ZERO; n];
        outboard_moments(&frames, &moments, &mut full).unwrap();
        let mut light = vec![OutboardMass::ZERO; n];
        outboard_mass_moments(&frames, &moments, &mut light).unwrap();
        for i in 0..n {
            prop_assert_eq!(light[i].mass, full[i].mass);
            prop_assert_eq!(light[i].first_moment, full[i].first_moment);
            let p = frames.axes()[i].point.coords;
            let polar: f64 = moments.iter().enumerate().skip(i + 1)
                .map(|(k, mk)| 0.5 * mk.transformed(&frames.link_poses()[k]).inertia_about(&p).trace())
                .sum();
            prop_assert!((light[i].polar - polar).abs() < 1e-10 * (1.0 + polar), "{} vs {}", light[i].polar, polar);
        }
    }

    /// With every link but one empty, the pass sees that link alone (what the
    /// single-object measure uses).
    #[test]
    fn one_link_alone(
        (chain, q) in faultline_kinematics::strategies::chain_and_q(1, 8),
        (m, c, i) in faultline_moments::strategies::inertial(),
        pick in 0usize..100,
    ) {
        let n = chain.dof();
        let k = 1 + pick % n;
        let frames = Frames::at(&chain, &q).unwrap();
        let mk = Moments::from_inertial(m, c, i);
        let mut out = vec![Outboard::ZERO; n];
        outboard_moments(&frames, &links_from(|l| (l == k).then_some(&mk)), &mut out).unwrap();
        for j in 0..n {
            if j + 1 > k {
                prop_assert_eq!(out[j], Outboard::ZERO);
            } else {
                let p = frames.axes()[j].point.coords;
                let w = mk.transformed(&frames.link_poses()[k]);
                prop_assert!((out[j].mass - m).abs() < 1e-12 * m);
                prop_assert!((out[j].first_moment - (w.h - p * w.m)).norm() < 1e-10 * (1.0 + w.h.norm()));
            }
        }
    }
}

#[test]
fn bad_shapes_are_typed_errors() {
    let chain =
        faultline_kinematics::dh_chain("two", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0); 2])
            .unwrap();
    let frames = Frames::at(&chain, &[0.1, 0.2]).unwrap();
    let m = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
    let mut out = [Outboard::ZERO; 2];
    assert_eq!(
        outboard_moments(&frames, &[m, m], &mut out),
        Err(InputError::WrongLength { input: Input::LinkMoments, expected: 3, got: 2 })
    );
    assert_eq!(
        outboard_moments(&frames, &[m, m, Moments { m: f64::NAN, ..m }], &mut out),
        Err(InputError::NonFiniteMoments { link: 2 })
    );
    assert_eq!(
        outboard_moments(&frames, &[m; 3], &mut out[..1]),
        Err(InputError::WrongLength { input: Input::Outboard, expected: 2, got: 1 })
    );
    let mut light = [OutboardMass::ZERO; 2];
    assert_eq!(
        outboard_mass_moments(&frames, &[m, m, Moments { m: f64::NAN, ..m }], &mut light),
        Err(InputError::NonFiniteMoments { link: 2 })
    );
    assert_eq!(
        outboard_mass_moments(&frames, &[m; 3], &mut light[..1]),
        Err(InputError::WrongLength { input: Input::Outboard, expected: 2, got: 1 })
    );
    // frames cannot be edited out of shape or given a NaN q by hand: `Frames`' constructors
    // refuse both, so what the passes check at the door always holds
    assert!(faultline_composite::check::frames_and_q(&frames).is_ok());
    assert!(Frames::at(&chain, &[f64::NAN, 0.0]).is_err());
}

proptest! {
    /// `outboard_moments_each` hands each joint the set the slice form writes, bit for
    /// bit, joint n first, each joint once.
    #[test]
    fn each_joint_is_handed_what_the_slice_pass_writes(
        (chain, q) in faultline_kinematics::strategies::chain_and_q(1, 10),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 10),
    ) {
        let n = chain.dof();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = with_base(&inertials[..n]);
        let mut out = vec![Outboard::ZERO; n];
        outboard_moments(&frames, &moments, &mut out).unwrap();
        let mut seen = Vec::new();
        outboard_moments_each(&frames, &links_from(|k| moments.get(k)), |i, o| seen.push((i, *o))).unwrap();
        let expected: Vec<(usize, Outboard)> = out.iter().copied().enumerate().rev().collect();
        prop_assert_eq!(seen, expected);
    }
}

proptest! {
    /// The values-only passes with frames given — link moments as they are, and split for
    /// rotation ([`LinkMoments::split`]) — against direct sums of each link's second moment
    /// about joint i's axis line, ẑ_i·I_k(p_i)ẑ_i; the tolerance scales with the size of
    /// the terms that cancel, Σ_{k≥i} (tr I_k + m_k|o_k − p_i|² + 2|h_k||o_k − p_i|). Also
    /// any joint form (`joint_chain_of`: URDF-like, prismatic, axes anywhere), where a
    /// link's origin need not be on its joint's axis.
    #[test]
    fn axial_moments_in_frames_equal_direct_sums(
        (dh, dh_q) in faultline_kinematics::strategies::chain_and_q(1, 10),
        general in faultline_kinematics::strategies::joint_chain_of(1, 10),
        general_q in proptest::collection::vec(-3.1..3.1f64, 10),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 10),
        points in proptest::collection::vec(faultline_moments::strategies::moments(), 11),
    ) {
        let n = general.dof();
        for (chain, q, moments) in [
            (&dh, &dh_q[..], with_base(&inertials[..dh.dof()])),
            (&general, &general_q[..n], points[..=n].to_vec()),
        ] {
            let n = chain.dof();
            let frames = Frames::at(chain, q).unwrap();
            let links = LinkMoments::new(moments.clone()).unwrap();
            let (mut plain, mut split) = (vec![AxialMoments::ZERO; n], vec![AxialMoments::ZERO; n]);
            outboard_axial_moments(&frames, &links_from(|k| moments.get(k)), &mut plain).unwrap();
            outboard_axial_moments(&frames, &links, &mut split).unwrap();
            for i in 0..n {
                let (p, z) = (frames.axes()[i].point, frames.axes()[i].direction);
                let (mut mass, mut about, mut scale) = (0.0, 0.0, 0.0);
                for (k, mk) in moments.iter().enumerate().skip(i + 1) {
                    let w = mk.transformed(&frames.link_poses()[k]);
                    mass += w.m;
                    about += z.dot(&(w.inertia_about(&p.coords) * z.into_inner()));
                    let d = (frames.link_poses()[k].translation.vector - p.coords).norm();
                    scale += mk.inertia.trace() + mk.m * d * d + 2.0 * mk.h.norm() * d;
                }
                for (name, got) in [("plain", &plain[i]), ("split", &split[i])] {
                    prop_assert!((got.about_axis - about).abs() <= 1e-12 * scale, "{} joint {}: {} vs {} (scale {})", name, i + 1, got.about_axis, about, scale);
                    prop_assert!((got.mass - mass).abs() <= 1e-13 * mass, "{} joint {} mass", name, i + 1);
                }
            }
        }
    }
}

/// The split pass checks what it is handed: one split per frame (n + 1) and one output
/// per joint.
#[test]
fn split_pass_refuses_wrong_lengths() {
    let chain =
        faultline_kinematics::dh_chain("two", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0); 2])
            .unwrap();
    let frames = Frames::at(&chain, &[0.1, 0.2]).unwrap();
    let links = LinkMoments::new(with_base(&[(1.0, Vector3::x(), Matrix3::identity()); 2])).unwrap();
    let split = links.split().unwrap();
    let mut out = vec![AxialMoments::ZERO; 2];
    assert!(matches!(
        outboard_axial_moments(&frames, &WithSplit { moments: &links, split: &split[..2] }, &mut out),
        Err(InputError::WrongLength { input: Input::LinkMoments, expected: 3, got: 2 })
    ));
    assert!(matches!(
        outboard_axial_moments(&frames, &WithSplit { moments: &links, split }, &mut out[..1]),
        Err(InputError::WrongLength { input: Input::Outboard, expected: 2, got: 1 })
    ));
    assert!(matches!(
        outboard_axial_moments(&frames, &links_from(|k| links.get(k)), &mut out[..1]),
        Err(InputError::WrongLength { input: Input::Outboard, expected: 2, got: 1 })
    ));
    assert!(outboard_axial_moments(&frames, &WithSplit { moments: &links, split }, &mut out).is_ok());
}

/// Regression: the backward pass skipped the accumulator's shift whenever its mass was 0,
/// so a massless link with a first moment (a signed weighting: m = 0, h ≠ 0) was seen from
/// the wrong point by every inboard joint (joint 1 read 1.2 instead of 2.121 here). Every
/// pass against the direct sum.
#[test]
fn a_massless_link_with_a_first_moment_is_shifted() {
    use faultline_kinematics::{dh_chain, DhLink};
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let frames = Frames::at(&chain, &[0.3, 0.4]).unwrap();
    let odd = Moments {
        m: 0.0,
        h: Vector3::new(0.5, 0.0, 0.0),
        inertia: Matrix3::from_diagonal(&Vector3::new(0.0, 0.2, 0.2)),
    };
    let moments = vec![Moments::default(), Moments::default(), odd];
    let links = LinkMoments::new(moments.clone()).unwrap();
    let mut world = vec![Outboard::ZERO; 2];
    outboard_moments(&frames, &moments, &mut world).unwrap();
    let (mut plain, mut split) = (vec![AxialMoments::ZERO; 2], vec![AxialMoments::ZERO; 2]);
    outboard_axial_moments(&frames, &links_from(|k| moments.get(k)), &mut plain).unwrap();
    outboard_axial_moments(&frames, &links, &mut split).unwrap();
    let mut mass = vec![OutboardMass::ZERO; 2];
    outboard_mass_moments(&frames, &moments, &mut mass).unwrap();
    for i in 0..2 {
        let (p, z) = (frames.axes()[i].point.coords, frames.axes()[i].direction.into_inner());
        let w = odd.transformed(&frames.link_poses()[2]);
        let (about, h, polar) =
            (z.dot(&(w.inertia_about(&p) * z)), w.h - p * w.m, 0.5 * w.inertia_about(&p).trace());
        for got in [world[i].about_axis(&z), plain[i].about_axis, split[i].about_axis] {
            assert!((got - about).abs() < 1e-12, "joint {}: {got} vs {about}", i + 1);
        }
        assert!((world[i].first_moment - h).norm() < 1e-12 && (mass[i].first_moment - h).norm() < 1e-12);
        assert!((mass[i].polar - polar).abs() < 1e-12, "joint {}: polar {} vs {polar}", i + 1, mass[i].polar);
    }
}

/// Every number of an outboard set, as bits.
fn outboard_bits(sets: &[Outboard]) -> Vec<u64> {
    let entries = |o: &Outboard| {
        let mut v = vec![o.mass];
        v.extend(o.first_moment.iter().chain(o.inertia.iter()));
        v
    };
    sets.iter().flat_map(entries).map(f64::to_bits).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Each world-axes pass compiled for the CPU's wide vector instructions (AVX2 where it
    /// has them) gives the baseline build's numbers bit for bit: the full pass over a slice
    /// and over split moments, its visiting form, the axial values and the mass pass — on
    /// D-H chains (every link shifted to its joint's axis point) and general ones.
    #[test]
    fn every_pass_is_the_same_bits_with_wide_vectors(
        (chain, q) in any_chain_and_q(1, 16),
        inertials in proptest::collection::vec(faultline_moments::strategies::inertial(), 16),
    ) {
        let n = chain.dof();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = with_base(&inertials[..n]);
        let links = LinkMoments::new(moments.clone()).unwrap();
        let passes = || {
            let (mut plain, mut split) = (vec![Outboard::ZERO; n], vec![Outboard::ZERO; n]);
            outboard_moments(&frames, &moments, &mut plain).unwrap();
            outboard_moments(&frames, &links, &mut split).unwrap();
            let mut seen = Vec::new();
            outboard_moments_each(&frames, &links_from(|k| moments.get(k)), |_, o| seen.push(*o)).unwrap();
            let (mut axial, mut axial_split) = (vec![AxialMoments::ZERO; n], vec![AxialMoments::ZERO; n]);
            outboard_axial_moments(&frames, &links_from(|k| moments.get(k)), &mut axial).unwrap();
            outboard_axial_moments(&frames, &links, &mut axial_split).unwrap();
            let mut mass = vec![OutboardMass::ZERO; n];
            outboard_mass_moments(&frames, &moments, &mut mass).unwrap();
            let mut bits = outboard_bits(&plain);
            bits.extend(outboard_bits(&split));
            bits.extend(outboard_bits(&seen));
            for a in axial.iter().chain(&axial_split) {
                bits.extend([a.mass.to_bits(), a.about_axis.to_bits()]);
            }
            for m in &mass {
                bits.extend([m.mass, m.first_moment.x, m.first_moment.y, m.first_moment.z, m.polar].map(f64::to_bits));
            }
            bits
        };
        let wide = passes();
        let baseline = faultline_kinematics::vector::scalar(passes);
        prop_assert_eq!(wide, baseline);
    }
}
