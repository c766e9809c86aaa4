//! δ̂_i and ∇δ̂_i: brute force, the plain sum (22), finite differences, invariance.

mod common;

use common::{brute_e2, chain_moments, close, cloud, scene, Cloud};
use faultline_composite::{JointErrors, LinkMoments, Links, LocalChain};
use faultline_kinematics::{dh_chain, Chain, DhLink, Frames, JointKind};
use faultline_measures::{
    multi_object_gradient_row, multi_object_gradients, multi_object_measures, multi_object_measures_from_q,
    EuclideanDistance, MeasureScratch, Measures, Object, PathLength, Phi,
};
use faultline_moments::Moments;
use nalgebra::Point3;
use proptest::prelude::*;

fn values(frames: &Frames, moments: &[Moments], phi: &dyn Phi, errors: &JointErrors) -> Vec<f64> {
    let n = frames.dof();
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    multi_object_measures(frames, moments, phi, errors, &mut ws, &mut out).unwrap();
    out.value
}

/// A configuration-dependent joint error with a known gradient, to exercise the φ′·∇q̃ terms:
/// q̃_i(q) = b_i + 0.3 sin(Σ_j c_ij q_j), c_ij = ((i + 2j) mod 5 − 2) / 3.
fn synthetic_errors(bounds: &[f64], q: &[f64]) -> JointErrors {
    let n = q.len();
    let mut e = JointErrors::zeros(n);
    for i in 0..n {
        let c: Vec<f64> = (0..n).map(|j| (((i + 2 * j) % 5) as f64 - 2.0) / 3.0).collect();
        let s: f64 = c.iter().zip(q).map(|(a, b)| a * b).sum();
        e.value[i] = bounds[i] + 0.3 * s.sin();
        for j in 0..n {
            e.gradient[i * n + j] = 0.3 * s.cos() * c[j];
        }
    }
    e
}

/// A chain of the general joint form, a configuration, per-link clouds and error magnitudes.
fn general_scene(min: usize, max: usize) -> impl Strategy<Value = (Chain, Vec<f64>, Vec<Cloud>, Vec<f64>)> {
    faultline_kinematics::strategies::joint_chain_of(min, max).prop_flat_map(|chain| {
        let n = chain.dof();
        (
            Just(chain),
            proptest::collection::vec(-3.1..3.1f64, n),
            proptest::collection::vec(cloud(), n),
            proptest::collection::vec(-1.5..1.5f64, n),
        )
    })
}

/// An all-revolute D-H chain of `min..=max` joints, a configuration, clouds and errors.
fn revolute_scene(min: usize, max: usize) -> impl Strategy<Value = (Chain, Vec<f64>, Vec<Cloud>, Vec<f64>)> {
    let link =
        faultline_kinematics::strategies::dh_link().prop_map(|l| DhLink { kind: JointKind::Revolute, ..l });
    proptest::collection::vec(link, min..=max).prop_flat_map(|links| {
        let chain = dh_chain("revolute", &links).expect("finite random D-H parameters");
        let n = chain.dof();
        (
            Just(chain),
            proptest::collection::vec(-3.1..3.1f64, n),
            proptest::collection::vec(cloud(), n),
            proptest::collection::vec(-1.5..1.5f64, n),
        )
    })
}

proptest! {
    /// Identity 1: δ̂_i equals direct summation of ρ·e_i² over the points, the points moved
    /// by the true rotation/translation of joint i (exact for point clouds), both φ.
    #[test]
    fn equals_brute_force((chain, q, clouds, bounds) in scene(1, 12)) {
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = chain_moments(&clouds);
        let errors = JointErrors { value: bounds.clone(), gradient: vec![0.0; q.len() * q.len()] };
        for (phi, euclid) in [(&EuclideanDistance as &dyn Phi, true), (&PathLength as &dyn Phi, false)] {
            let got = values(&frames, &moments, phi, &errors);
            for i in 0..q.len() {
                let mut brute = 0.0;
                for (k, cloud) in clouds.iter().enumerate().skip(i) {
                    for (p, w) in cloud {
                        let x = frames.link_poses()[k + 1] * p;
                        brute += w * brute_e2(&frames, i, bounds[i], &x, euclid);
                    }
                }
                prop_assert!(close(got[i], brute, 1e-10, 1e-12), "joint {}: {} vs brute {}", i + 1, got[i], brute);
            }
        }
    }

    /// Identity 1 for the values straight from q ([`multi_object_measures_from_q`], no frames):
    /// brute force over chains of every joint form (right-angle and arbitrary placements,
    /// any axis, `after` the identity or not), both φ.
    #[test]
    fn values_straight_from_q_equal_brute_force((chain, q, clouds, bounds) in general_scene(1, 10)) {
        let n = chain.dof();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = chain_moments(&clouds);
        let errors = JointErrors { value: bounds.clone(), gradient: vec![0.0; n * n] };
        let local = LocalChain::new(&chain);
        let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
        for (phi, euclid) in [(&EuclideanDistance as &dyn Phi, true), (&PathLength as &dyn Phi, false)] {
            multi_object_measures_from_q(&local, &q, &moments, phi, &errors, &mut ws, &mut out).unwrap();
            for i in 0..n {
                let mut brute = 0.0;
                for (k, cloud) in clouds.iter().enumerate().skip(i) {
                    for (p, w) in cloud {
                        let x = frames.link_poses()[k + 1] * p;
                        brute += w * brute_e2(&frames, i, bounds[i], &x, euclid);
                    }
                }
                prop_assert!(close(out.value[i], brute, 1e-10, 1e-12), "joint {}: {} vs brute {}", i + 1, out.value[i], brute);
            }
        }
    }

    /// Identity 2: the O(n) recursion equals the plain sum (22) of single-object measures.
    #[test]
    fn recursion_equals_plain_sum((chain, q, clouds, bounds) in scene(1, 12)) {
        let frames = Frames::at(&chain, &q).unwrap();
        let n = q.len();
        let moments = chain_moments(&clouds);
        let errors = JointErrors { value: bounds, gradient: vec![0.0; n * n] };
        let multi = values(&frames, &moments, &EuclideanDistance, &errors);
        let mut sum = vec![0.0; n];
        let mut ws = MeasureScratch::new(n);
        let mut out = Measures::new(n);
        for (k, m) in moments.iter().enumerate() {
            multi_object_measures(&frames, &Object { link: k, moments: m }, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
            for i in 0..n {
                sum[i] += out.value[i];
            }
        }
        for i in 0..n {
            prop_assert!(close(multi[i], sum[i], 1e-12, 1e-14), "joint {}: {} vs {}", i + 1, multi[i], sum[i]);
        }
    }

    /// Identity 3: every ∂δ̂_i/∂q_j equals central finite differences of δ̂_i (with q̃(q)
    /// configuration-dependent, so the φ′·∇q̃ term is checked too), both φ.
    #[test]
    fn gradients_equal_finite_differences((chain, q, clouds, bounds) in scene(1, 12)) {
        let n = q.len();
        let moments = chain_moments(&clouds);
        let frames = Frames::at(&chain, &q).unwrap();
        for phi in [&EuclideanDistance as &dyn Phi, &PathLength] {
            let errors = synthetic_errors(&bounds, &q);
            let mut ws = MeasureScratch::new(n);
            let mut out = Measures::new(n);
            multi_object_gradients(&frames, &moments, phi, &errors, &mut ws, &mut out).unwrap();
            let h = 1e-5;
            let scale = out.gradient.iter().fold(out.value.iter().fold(0.0f64, |a, v| a.max(v.abs())), |a, v| a.max(v.abs()));
            for j in 0..n {
                let mut qp = q.clone();
                let mut qm = q.clone();
                qp[j] += h;
                qm[j] -= h;
                let vp = values(&Frames::at(&chain, &qp).unwrap(), &moments, phi, &synthetic_errors(&bounds, &qp));
                let vm = values(&Frames::at(&chain, &qm).unwrap(), &moments, phi, &synthetic_errors(&bounds, &qm));
                for i in 0..n {
                    let fd = (vp[i] - vm[i]) / (2.0 * h);
                    let g = out.gradient[i * n + j];
                    prop_assert!((fd - g).abs() <= 1e-7 * scale.max(1e-3), "{} d{}/dq{}: analytic {} vs fd {}", phi.name(), i + 1, j + 1, g, fd);
                }
            }
        }
    }

    /// Identity 3 on all-revolute chains of 13 to 24 joints, long enough for the rows' pair
    /// terms to take the column layout (the expanded pair product of `multi.rs`).
    #[test]
    fn long_revolute_gradients_equal_finite_differences((chain, q, clouds, bounds) in revolute_scene(13, 24)) {
        let n = q.len();
        let moments = chain_moments(&clouds);
        let frames = Frames::at(&chain, &q).unwrap();
        let errors = synthetic_errors(&bounds, &q);
        let mut ws = MeasureScratch::new(n);
        let mut out = Measures::new(n);
        multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        let h = 1e-5;
        let scale = out.gradient.iter().fold(out.value.iter().fold(0.0f64, |a, v| a.max(v.abs())), |a, v| a.max(v.abs()));
        for j in 0..n {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[j] += h;
            qm[j] -= h;
            let vp = values(&Frames::at(&chain, &qp).unwrap(), &moments, &EuclideanDistance, &synthetic_errors(&bounds, &qp));
            let vm = values(&Frames::at(&chain, &qm).unwrap(), &moments, &EuclideanDistance, &synthetic_errors(&bounds, &qm));
            for i in 0..n {
                let fd = (vp[i] - vm[i]) / (2.0 * h);
                let g = out.gradient[i * n + j];
                prop_assert!((fd - g).abs() <= 1e-7 * scale.max(1e-3), "d{}/dq{}: analytic {} vs fd {}", i + 1, j + 1, g, fd);
            }
        }
    }

    /// Regression: one row of a long all-revolute chain chose its layout from its own
    /// joints j > i (the records near the chain's end) while the all-joint pass took the
    /// columns, so the two forms of the pair term gave rows that differed in the last bits.
    #[test]
    fn one_row_of_a_long_chain_takes_the_all_joint_layout((chain, q, clouds, bounds) in revolute_scene(13, 30)) {
        let n = q.len();
        let moments = chain_moments(&clouds);
        let frames = Frames::at(&chain, &q).unwrap();
        let errors = synthetic_errors(&bounds, &q);
        let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
        multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut out).unwrap();
        let mut row = vec![0.0; n];
        for i in 0..n {
            let v = multi_object_gradient_row(&frames, &moments, &EuclideanDistance, i, errors.value[i], errors.gradient_row(i), &mut ws, &mut row).unwrap();
            prop_assert_eq!(v, out.value[i]);
            prop_assert_eq!(&row[..], out.gradient_row(i), "row {}", i);
        }
    }

    /// Identity 4: moving the base by any rigid transform changes no value or gradient.
    #[test]
    fn invariant_under_base_motion((chain, q, clouds, bounds) in scene(1, 10), t in proptest::array::uniform3(-3.0..3.0f64), r in proptest::array::uniform3(-3.0..3.0f64)) {
        let n = q.len();
        let moments = chain_moments(&clouds);
        let errors = synthetic_errors(&bounds, &q);
        let base = nalgebra::Isometry3::new(t.into(), r.into());
        let mut a = Measures::new(n);
        let mut b = Measures::new(n);
        let mut ws = MeasureScratch::new(n);
        multi_object_gradients(&Frames::at(&chain, &q).unwrap(), &moments, &EuclideanDistance, &errors, &mut ws, &mut a).unwrap();
        multi_object_gradients(&Frames::at(&chain.clone().with_base(base), &q).unwrap(), &moments, &EuclideanDistance, &errors, &mut ws, &mut b).unwrap();
        let scale = a.value.iter().chain(&a.gradient).fold(1e-6f64, |m, v| m.max(v.abs()));
        for (x, y) in a.value.iter().chain(&a.gradient).zip(b.value.iter().chain(&b.gradient)) {
            prop_assert!((x - y).abs() <= 1e-10 * scale, "{} vs {}", x, y);
        }
    }
}

#[test]
fn bad_input_gets_typed_errors() {
    use faultline_composite::{Input, InputError, Quantity};
    use faultline_measures::MeasuresError;
    let wrong = |r: faultline_measures::Result<()>, which: Input| matches!(r, Err(MeasuresError::Input(InputError::WrongLength { input, .. })) if input == which);
    let chain =
        faultline_kinematics::dh_chain("two", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0); 2])
            .unwrap();
    let frames = Frames::at(&chain, &[0.1, 0.2]).unwrap();
    let m = Moments { m: 1.0, h: nalgebra::Vector3::zeros(), inertia: nalgebra::Matrix3::zeros() };
    let mut ws = MeasureScratch::new(2);
    let mut out = Measures::new(2);
    let ok = common::constant_errors(&[0.1, 0.1]).unwrap();
    // n moments where n + 1 (base, links 1..n) are needed.
    let r = multi_object_measures(&frames, &[m, m], &PathLength, &ok, &mut ws, &mut out);
    assert!(matches!(
        r,
        Err(MeasuresError::Input(InputError::WrongLength { input: Input::LinkMoments, expected: 3, got: 2 }))
    ));
    let one = common::constant_errors(&[0.1]).unwrap();
    assert!(wrong(
        multi_object_measures(&frames, &[m; 3], &PathLength, &one, &mut ws, &mut out),
        Input::JointErrors
    ));
    assert!(matches!(
        common::constant_errors(&[f64::NAN, 0.2]),
        Err(InputError::NonFinite { quantity: Quantity::JointError, joint: 1, .. })
    ));
    let nan = JointErrors { value: vec![0.1, f64::NAN], gradient: vec![0.0; 4] };
    assert!(matches!(
        multi_object_measures(&frames, &[m; 3], &PathLength, &nan, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFinite { quantity: Quantity::JointError, joint: 2, .. }))
    ));
    let nan_gradient = JointErrors { value: vec![0.1, 0.1], gradient: vec![0.0, 0.0, f64::NAN, 0.0] };
    assert!(multi_object_measures(&frames, &[m; 3], &PathLength, &nan_gradient, &mut ws, &mut out).is_ok());
    assert!(matches!(
        multi_object_gradients(&frames, &[m; 3], &PathLength, &nan_gradient, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFinite {
            quantity: Quantity::JointErrorGradient,
            joint: 2,
            ..
        }))
    ));
    // an infinite entry (not only NaN) in one row is found by the rows' finiteness probe
    let infinite_gradient =
        JointErrors { value: vec![0.1, 0.1], gradient: vec![0.0, f64::NEG_INFINITY, 0.0, 0.0] };
    assert!(matches!(
        multi_object_gradients(&frames, &[m; 3], &PathLength, &infinite_gradient, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFinite {
            quantity: Quantity::JointErrorGradient,
            joint: 1,
            ..
        }))
    ));
    let bad = Moments { m: f64::INFINITY, ..m };
    assert!(matches!(
        multi_object_measures(&frames, &[m, m, bad], &PathLength, &ok, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFiniteMoments { link: 2 }))
    ));
    assert!(matches!(
        multi_object_measures(&frames, &Object { link: 3, moments: &m }, &PathLength, &ok, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::LinkOutOfRange { link: 3, n: 2 }))
    ));
    let mut small = MeasureScratch::new(1);
    assert!(wrong(
        multi_object_measures(&frames, &[m; 3], &PathLength, &ok, &mut small, &mut out),
        Input::Scratch
    ));
    let mut short = Measures::new(1);
    assert!(wrong(
        multi_object_measures(&frames, &[m; 3], &PathLength, &ok, &mut ws, &mut short),
        Input::MeasureValues
    ));
    // Frames out of shape, or holding a NaN pose, cannot be built: `Frames::from_parts`
    // refuses them (regression: a hand-edited pose holding NaN once gave NaN measures).
    let parts = |poses: Vec<nalgebra::Isometry3<f64>>| {
        Frames::from_parts(
            frames.q().to_vec(),
            poses,
            frames.axes().to_vec(),
            frames.kinds().to_vec(),
            *frames.tool_pose(),
        )
    };
    assert!(parts(frames.link_poses().to_vec()).is_ok());
    assert!(parts(frames.link_poses()[..2].to_vec()).is_err());
    let mut nan_pose = frames.link_poses().to_vec();
    nan_pose[2].translation.vector.x = f64::NAN;
    assert!(parts(nan_pose).is_err());
    // The values straight from q: the same checks at the door, and q's own.
    let local = LocalChain::new(&chain);
    let at = |q: &[f64],
              moments: &[Moments],
              errors: &JointErrors,
              ws: &mut MeasureScratch,
              out: &mut Measures| {
        multi_object_measures_from_q(&local, q, moments, &PathLength, errors, ws, out)
    };
    assert!(at(&[0.1, 0.2], &[m; 3], &ok, &mut ws, &mut out).is_ok());
    assert!(wrong(at(&[0.1], &[m; 3], &ok, &mut ws, &mut out), Input::Configuration));
    assert!(matches!(
        at(&[0.1, f64::INFINITY], &[m; 3], &ok, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFinite { quantity: Quantity::JointValue, joint: 2, .. }))
    ));
    assert!(matches!(
        at(&[0.1, -3e6], &[m; 3], &ok, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::TooLarge { quantity: Quantity::JointValue, joint: 2, .. }))
    ));
    assert!(wrong(at(&[0.1, 0.2], &[m, m], &ok, &mut ws, &mut out), Input::LinkMoments));
    assert!(matches!(
        at(&[0.1, 0.2], &[m, m, bad], &ok, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFiniteMoments { link: 2 }))
    ));
    assert!(wrong(at(&[0.1, 0.2], &[m; 3], &one, &mut ws, &mut out), Input::JointErrors));
    assert!(matches!(
        at(&[0.1, 0.2], &[m; 3], &nan, &mut ws, &mut out),
        Err(MeasuresError::Input(InputError::NonFinite { quantity: Quantity::JointError, joint: 2, .. }))
    ));
    assert!(wrong(at(&[0.1, 0.2], &[m; 3], &ok, &mut small, &mut out), Input::Scratch));
    assert!(wrong(at(&[0.1, 0.2], &[m; 3], &ok, &mut ws, &mut short), Input::MeasureValues));
    // finite inputs whose product overflows: a typed error, not an infinite value
    let huge = Moments { m: 1e308, ..m };
    assert!(matches!(
        at(&[0.1, 0.2], &[m, huge, huge], &ok, &mut ws, &mut out),
        Err(MeasuresError::NonFiniteResult { joint: 1 })
    ));
}

/// A hand-computed case: two unit links in a plane, unit point masses at the link ends,
/// path length, q̃ = 1: δ̂_1 = 1² + (distance of the second mass)², δ̂_2 = 1.
#[test]
fn planar_two_masses_by_hand() {
    let chain =
        faultline_kinematics::dh_chain("two", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0); 2])
            .unwrap();
    let q = [0.0, std::f64::consts::FRAC_PI_2];
    let frames = Frames::at(&chain, &q).unwrap();
    let m = Moments { m: 1.0, h: nalgebra::Vector3::zeros(), inertia: nalgebra::Matrix3::zeros() };
    let errors = common::constant_errors(&[1.0, 1.0]).unwrap();
    let v = values(&frames, &[Moments::default(), m, m], &PathLength, &errors);
    assert!((v[0] - 3.0).abs() < 1e-14, "{v:?}"); // 1 + (√2)²
    assert!((v[1] - 1.0).abs() < 1e-14, "{v:?}");
}

proptest! {
    /// One joint's δ̂_i and ∇δ̂_i in O(n) memory equal row i of the all-joint pass, both φ,
    /// configuration-dependent q̃.
    #[test]
    fn one_row_equals_the_all_joint_row((chain, q, clouds, bounds) in scene(1, 12)) {
        let n = q.len();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = chain_moments(&clouds);
        let errors = synthetic_errors(&bounds, &q);
        for phi in [&EuclideanDistance as &dyn Phi, &PathLength as &dyn Phi] {
            let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
            multi_object_gradients(&frames, &moments, phi, &errors, &mut ws, &mut out).unwrap();
            for i in 0..n {
                let mut row = vec![0.0; n];
                let v = multi_object_gradient_row(&frames, &moments, phi, i, errors.value[i], errors.gradient_row(i), &mut MeasureScratch::new(n), &mut row).unwrap();
                prop_assert_eq!(v, out.value[i]);
                prop_assert_eq!(&row[..], out.gradient_row(i));
            }
        }
    }
}

/// Above `PARALLEL_FROM` joints the rows run on rayon's threads: the same numbers as the
/// serial one-row pass, row for row, bit for bit (n = 2·PARALLEL_FROM, random chain) — for
/// link moments as a slice and as a `LinkMoments`, whose split both paths rotate.
#[test]
fn parallel_rows_equal_serial_rows() {
    use faultline_kinematics::{dh_chain, DhLink};
    fn check<L: Links + ?Sized>(frames: &Frames, moments: &L, errors: &JointErrors) -> Measures {
        let n = frames.dof();
        let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
        multi_object_gradients(frames, moments, &EuclideanDistance, errors, &mut ws, &mut out).unwrap();
        let mut row = vec![0.0; n];
        for i in [0, 1, n / 2, n - 2, n - 1] {
            let (e, de) = (errors.value[i], errors.gradient_row(i));
            let v =
                multi_object_gradient_row(frames, moments, &EuclideanDistance, i, e, de, &mut ws, &mut row)
                    .unwrap();
            assert_eq!(v, out.value[i]);
            assert_eq!(&row[..], out.gradient_row(i), "row {i}");
        }
        out
    }
    let n = 2 * MeasureScratch::PARALLEL_FROM;
    let links: Vec<DhLink> = (0..n)
        .map(|i| DhLink::revolute(0.1 + 0.01 * (i % 7) as f64, 0.05 * (i % 3) as f64, 0.3 * i as f64))
        .collect();
    let chain = dh_chain("long", &links).unwrap();
    let q: Vec<f64> = (0..n).map(|i| (0.7 * i as f64).sin()).collect();
    let frames = Frames::at(&chain, &q).unwrap();
    let bob = Moments::from_inertial(
        1.0,
        nalgebra::Vector3::new(0.01, 0.02, 0.0),
        nalgebra::Matrix3::new(0.01, 0.001, 0.0, 0.001, 0.02, 0.002, 0.0, 0.002, 0.03),
    );
    let moments = vec![bob; n + 1];
    let errors = synthetic_errors(&vec![0.1; n], &q);
    let plain = check(&frames, &moments, &errors);
    let checked = LinkMoments::new(moments.clone()).unwrap();
    assert!(checked.split().is_some());
    let split = check(&frames, &checked, &errors);
    assert_ne!(plain, split, "the split path is the one under test");
}

proptest! {
    /// The moments checked once ([`LinkMoments`], also through an `Arc`) rotate each link's
    /// split inertia (`SplitMoments`) in every frames-given pass: their values and gradients
    /// agree with the slice's to rounding, and every route to them agrees bit for bit —
    /// `LinkMoments` and an `Arc` of it, the values alone and the values of a
    /// gradient call (for the slice too), one row and the all-joint row. Straight from q
    /// (no rotation of link moments) the two are bit for bit the same.
    #[test]
    fn checked_moments_equal_the_slice((chain, q, clouds, bounds) in scene(1, 12)) {
        let n = q.len();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = chain_moments(&clouds);
        let links = LinkMoments::new(moments.clone()).unwrap();
        prop_assert!(links.split().is_some(), "the split path is the one under test");
        let errors = synthetic_errors(&bounds, &q);
        let local = LocalChain::new(&chain);
        let close = |x: &[f64], y: &[f64], what: &str| -> Result<(), TestCaseError> {
            let largest = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (k, (u, v)) in x.iter().zip(y).enumerate() {
                prop_assert!((u - v).abs() <= 1e-12 * largest, "{} [{}]: {} vs {} (largest {})", what, k, u, v, largest);
            }
            Ok(())
        };
        for phi in [&EuclideanDistance as &dyn Phi, &PathLength as &dyn Phi] {
            let ws = || MeasureScratch::new(n);
            let m = || Measures::new(n);
            let (mut slice, mut checked, mut through) = (m(), m(), m());
            multi_object_gradients(&frames, &moments, phi, &errors, &mut ws(), &mut slice).unwrap();
            multi_object_gradients(&frames, &links, phi, &errors, &mut ws(), &mut checked).unwrap();
            // through a smart pointer: the split is still found
            let shared = std::sync::Arc::new(links.clone());
            multi_object_gradients(&frames, &shared, phi, &errors, &mut ws(), &mut through).unwrap();
            prop_assert_eq!(&checked, &through);
            close(&slice.value, &checked.value, "gradient call's values")?;
            close(&slice.gradient, &checked.gradient, "gradients")?;
            let (mut slice_values, mut checked_values, mut through_values) = (m(), m(), m());
            multi_object_measures(&frames, &moments, phi, &errors, &mut ws(), &mut slice_values).unwrap();
            multi_object_measures(&frames, &links, phi, &errors, &mut ws(), &mut checked_values).unwrap();
            multi_object_measures(&frames, &shared, phi, &errors, &mut ws(), &mut through_values).unwrap();
            prop_assert_eq!(&checked_values.value, &through_values.value);
            prop_assert_eq!(&slice_values.value, &slice.value);
            prop_assert_eq!(&checked_values.value, &checked.value);
            let (mut a, mut d) = (m(), m());
            multi_object_measures_from_q(&local, &q, &moments, phi, &errors, &mut ws(), &mut a).unwrap();
            multi_object_measures_from_q(&local, &q, &links, phi, &errors, &mut ws(), &mut d).unwrap();
            prop_assert_eq!(&a.value, &d.value);
            let (mut r1, mut r2) = (vec![0.0; n], vec![0.0; n]);
            let i = n - 1;
            let v1 = multi_object_gradient_row(&frames, &moments, phi, i, errors.value[i], errors.gradient_row(i), &mut ws(), &mut r1).unwrap();
            let v2 = multi_object_gradient_row(&frames, &links, phi, i, errors.value[i], errors.gradient_row(i), &mut ws(), &mut r2).unwrap();
            prop_assert_eq!((v1, &r1[..]), (slice.value[i], slice.gradient_row(i)));
            prop_assert_eq!((v2, &r2[..]), (checked.value[i], checked.gradient_row(i)));
        }
    }
}

/// Moments checked once for another chain are refused by length, as a slice is.
#[test]
fn checked_moments_for_another_chain_are_refused() {
    let chain =
        faultline_kinematics::dh_chain("two", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0); 2])
            .unwrap();
    let frames = Frames::at(&chain, &[0.1, 0.2]).unwrap();
    let links = LinkMoments::new(vec![Moments::default(); 4]).unwrap(); // for n = 3
    let errors = JointErrors::zeros(2);
    let (mut ws, mut out) = (MeasureScratch::new(2), Measures::new(2));
    let e = multi_object_measures(&frames, &links, &PathLength, &errors, &mut ws, &mut out).unwrap_err();
    assert!(e.to_string().contains("link moments"), "{e}");
    let e = multi_object_gradients(&frames, &links, &PathLength, &errors, &mut ws, &mut out).unwrap_err();
    assert!(e.to_string().contains("link moments"), "{e}");
}

/// Regression: the gradient rows computed inside the backward pass chose their layout from
/// the joint kinds before the pass had checked the frames' shape, which indexed out of
/// bounds on a long chain whose frames were short of a kind. Such frames cannot be built
/// now: `Frames::from_parts` refuses kinds shorter than the axes.
#[test]
fn frames_short_of_a_kind_cannot_be_built() {
    use faultline_kinematics::{dh_chain, DhLink, KinematicsError};
    let n = 40;
    let chain = dh_chain("long", &vec![DhLink::revolute(0.1, 0.0, 0.3); n]).unwrap();
    let frames = Frames::at(&chain, &vec![0.2; n]).unwrap();
    let kinds = frames.kinds()[..n - 1].to_vec();
    let e = Frames::from_parts(
        frames.q().to_vec(),
        frames.link_poses().to_vec(),
        frames.axes().to_vec(),
        kinds,
        *frames.tool_pose(),
    );
    assert!(matches!(e, Err(KinematicsError::WrongLength { expected: 40, got: 39 })), "{e:?}");
}

/// Regression: the φ batch ran over every joint's error, a prismatic joint's (metres)
/// too, which φ is not defined for; a φ that refuses angles beyond ±π then panicked. The
/// measures pass a prismatic joint's entry as 0, and its value (q̃²·U) never reads φ.
#[test]
fn phi_sees_no_prismatic_error() {
    struct Strict;
    impl Phi for Strict {
        fn value(&self, q: f64) -> f64 {
            assert!(q.abs() <= std::f64::consts::PI, "φ given {q}");
            q * q
        }
        fn derivative(&self, q: f64) -> f64 {
            assert!(q.abs() <= std::f64::consts::PI, "φ′ given {q}");
            2.0 * q
        }
        fn name(&self) -> &str {
            "strict"
        }
    }
    use faultline_kinematics::{dh_chain, DhLink};
    let chain =
        dh_chain("rp", &[DhLink::revolute(0.5, 0.0, 0.0), DhLink::prismatic(0.3, 0.0, 0.0, 0.0)]).unwrap();
    let q = [0.2, 0.4];
    let frames = Frames::at(&chain, &q).unwrap();
    let bob = Moments::from_inertial(1.0, nalgebra::Vector3::new(0.1, 0.0, 0.0), nalgebra::Matrix3::zeros());
    let moments = [bob; 3];
    let errors = JointErrors::new(vec![0.1, 5.0], vec![0.0; 4]).unwrap();
    let (mut ws, mut out) = (MeasureScratch::new(2), Measures::new(2));
    multi_object_gradients(&frames, &moments, &Strict, &errors, &mut ws, &mut out).unwrap();
    let mut values = Measures::new(2);
    multi_object_measures(&frames, &moments, &Strict, &errors, &mut ws, &mut values).unwrap();
    multi_object_measures_from_q(
        &LocalChain::new(&chain),
        &q,
        &moments,
        &Strict,
        &errors,
        &mut ws,
        &mut values,
    )
    .unwrap();
    // the prismatic joint's value is q̃²·U, with U its outboard mass (1 kg)
    assert!((out.value[1] - 25.0).abs() < 1e-12, "{}", out.value[1]);
}

/// 3q̃²: a φ of its own, whose numbers differ from every built-in φ's.
struct ThreeSquares;

impl Phi for ThreeSquares {
    fn value(&self, q: f64) -> f64 {
        3.0 * q * q
    }
    fn derivative(&self, q: f64) -> f64 {
        6.0 * q
    }
    fn name(&self) -> &str {
        "three-squares"
    }
}

proptest! {
    /// A workspace told to keep φ(q̃) from one call to the next (`MeasureScratch::memoize`, of any
    /// of the φ at any step): whatever came before — other errors, another φ, the values
    /// alone (no φ′), another route — each call on a reused workspace gives a fresh
    /// workspace's numbers, bit for bit.
    #[test]
    fn a_reused_workspace_gives_a_fresh_ones_numbers(
        (chain, q, clouds, bounds) in scene(1, 9),
        steps in proptest::collection::vec((0..3usize, 0..3usize, 0..3usize, 0..5usize), 1..12),
    ) {
        let n = q.len();
        let frames = Frames::at(&chain, &q).unwrap();
        let local = LocalChain::new(&chain);
        let links = LinkMoments::new(chain_moments(&clouds)).unwrap();
        let first = synthetic_errors(&bounds, &q);
        let mut second = first.clone();
        second.value[n - 1] *= 0.5; // one joint's error changed, the rest bit for bit the same
        let third = JointErrors::new(bounds.iter().map(|b| -b).collect(), vec![0.0; n * n]).unwrap();
        let phis: [&'static dyn Phi; 3] = [&EuclideanDistance, &PathLength, &ThreeSquares];
        let mut reused = MeasureScratch::new(n);
        for (route, phi, errors, remember) in steps {
            if remember < 3 {
                reused.memoize(phis[remember]);
            }
            let (phi, errors) = (phis[phi], [&first, &second, &third][errors]);
            let run = |ws: &mut MeasureScratch| {
                let mut out = Measures::new(n);
                match route {
                    0 => multi_object_measures(&frames, &links, phi, errors, ws, &mut out).unwrap(),
                    1 => multi_object_measures_from_q(&local, &q, &links, phi, errors, ws, &mut out).unwrap(),
                    _ => multi_object_gradients(&frames, &links, phi, errors, ws, &mut out).unwrap(),
                }
                out
            };
            let got = run(&mut reused);
            let fresh = run(&mut MeasureScratch::new(n));
            prop_assert_eq!(got, fresh, "route {} φ {}", route, phi.name());
        }
    }
}

/// The memo does skip φ: a remembered φ (`MeasureScratch::memoize`) is evaluated once for
/// repeated errors, again when an error changes or φ′ is wanted too; any other φ is
/// evaluated on every call.
#[test]
fn a_keyed_phi_is_evaluated_once_per_errors() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    struct Counting {
        values: AtomicUsize,
        with_derivatives: AtomicUsize,
    }
    impl Phi for Counting {
        fn value(&self, q: f64) -> f64 {
            q * q
        }
        fn derivative(&self, q: f64) -> f64 {
            2.0 * q
        }
        fn values(&self, q: &[f64], value: &mut [f64]) {
            self.values.fetch_add(1, Ordering::Relaxed);
            for (v, q) in value.iter_mut().zip(q) {
                *v = q * q;
            }
        }
        fn values_and_derivatives(&self, q: &[f64], value: &mut [f64], derivative: &mut [f64]) {
            self.with_derivatives.fetch_add(1, Ordering::Relaxed);
            for ((v, d), q) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
                (*v, *d) = (q * q, 2.0 * q);
            }
        }
        fn name(&self) -> &str {
            "counting"
        }
    }
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let frames = Frames::at(&chain, &[0.3, -0.2]).unwrap();
    let bob = Moments::from_inertial(1.0, nalgebra::Vector3::zeros(), nalgebra::Matrix3::zeros());
    let links = LinkMoments::new(vec![Moments::default(), bob, bob]).unwrap();
    let mut errors = JointErrors::new(vec![0.1, 0.2], vec![0.0; 4]).unwrap();
    let (mut ws, mut out) = (MeasureScratch::new(2), Measures::new(2));
    static KEYED: Counting = Counting { values: AtomicUsize::new(0), with_derivatives: AtomicUsize::new(0) };
    let keyed = &KEYED;
    ws.memoize(keyed);
    let counts =
        |phi: &Counting| (phi.values.load(Ordering::Relaxed), phi.with_derivatives.load(Ordering::Relaxed));
    for _ in 0..3 {
        multi_object_measures(&frames, &links, keyed, &errors, &mut ws, &mut out).unwrap();
    }
    assert_eq!(counts(keyed), (1, 0), "the same errors: evaluated once");
    errors.value[1] = 0.25;
    multi_object_measures(&frames, &links, keyed, &errors, &mut ws, &mut out).unwrap();
    assert_eq!(counts(keyed), (2, 0), "one error changed in place: evaluated again");
    multi_object_gradients(&frames, &links, keyed, &errors, &mut ws, &mut out).unwrap();
    multi_object_gradients(&frames, &links, keyed, &errors, &mut ws, &mut out).unwrap();
    assert_eq!(counts(keyed), (2, 1), "φ′ wanted: evaluated once more, then kept");
    multi_object_measures(&frames, &links, keyed, &errors, &mut ws, &mut out).unwrap();
    assert_eq!(counts(keyed), (3, 1), "the values alone come from `values`, not φ′'s call");
    let unkeyed = Counting { values: AtomicUsize::new(0), with_derivatives: AtomicUsize::new(0) };
    for _ in 0..3 {
        multi_object_measures(&frames, &links, &unkeyed, &errors, &mut ws, &mut out).unwrap();
    }
    assert_eq!(counts(&unkeyed), (3, 0), "not remembered: evaluated every call");
    multi_object_measures(&frames, &links, keyed, &errors, &mut ws, &mut out).unwrap();
    assert_eq!(counts(keyed), (4, 1), "another φ came between: evaluated again");
}

/// Regression (review of the φ memo): a remembered φ that panicked part-way through a call left
/// the memo describing the errors before it, over φ values the aborted call had partly
/// overwritten; the next call at those errors returned them (δ̂₁ 1.24 for 0.0496).
#[test]
fn a_phi_that_panics_leaves_no_memo_behind() {
    struct BelowOne;
    impl Phi for BelowOne {
        fn value(&self, q: f64) -> f64 {
            assert!(q < 1.0, "φ given {q}");
            q * q
        }
        fn derivative(&self, q: f64) -> f64 {
            2.0 * q
        }
        fn name(&self) -> &str {
            "below-one"
        }
    }
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let frames = Frames::at(&chain, &[0.3, -0.2]).unwrap();
    let bob = Moments::from_inertial(1.0, nalgebra::Vector3::zeros(), nalgebra::Matrix3::zeros());
    let links = LinkMoments::new(vec![Moments::default(), bob, bob]).unwrap();
    let good = JointErrors::new(vec![0.1, 0.2], vec![0.0; 4]).unwrap();
    let bad = JointErrors::new(vec![0.5, 2.0], vec![0.0; 4]).unwrap();
    let (mut ws, mut out) = (MeasureScratch::new(2), Measures::new(2));
    ws.memoize(&BelowOne);
    multi_object_measures(&frames, &links, &BelowOne, &good, &mut ws, &mut out).unwrap();
    let first = out.value.clone();
    let aborted = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        multi_object_measures(&frames, &links, &BelowOne, &bad, &mut ws, &mut Measures::new(2))
    }));
    assert!(aborted.is_err(), "φ panics at 2.0");
    multi_object_measures(&frames, &links, &BelowOne, &good, &mut ws, &mut out).unwrap();
    assert_eq!(out.value, first);
}

/// Regression (review of the φ memo): after a gradient call, the values alone at the same
/// errors were served from `values_and_derivatives`, which a user's φ may round otherwise
/// than `values`; the values then depended on what the workspace had done before.
#[test]
fn the_values_alone_come_from_phi_values() {
    struct TwoRoundings;
    impl Phi for TwoRoundings {
        fn value(&self, q: f64) -> f64 {
            2.0 * (1.0 - q.cos())
        }
        fn derivative(&self, q: f64) -> f64 {
            2.0 * q.sin()
        }
        fn value_and_derivative(&self, q: f64) -> (f64, f64) {
            let s = (0.5 * q).sin();
            (4.0 * s * s, 2.0 * q.sin())
        }
        fn name(&self) -> &str {
            "two-roundings"
        }
    }
    let chain = dh_chain("three", &[DhLink::revolute(0.7, 0.3, 0.0); 3]).unwrap();
    let frames = Frames::at(&chain, &[0.3, -0.2, 0.9]).unwrap();
    let bob = Moments::from_inertial(1.3, nalgebra::Vector3::new(0.1, 0.0, 0.0), nalgebra::Matrix3::zeros());
    let links = LinkMoments::new(vec![bob; 4]).unwrap();
    let errors = JointErrors::new(vec![0.1, 0.2, 0.3], vec![0.0; 9]).unwrap();
    let fresh = |gradients_first: bool| {
        let (mut ws, mut out) = (MeasureScratch::new(3), Measures::new(3));
        ws.memoize(&TwoRoundings);
        if gradients_first {
            multi_object_gradients(&frames, &links, &TwoRoundings, &errors, &mut ws, &mut out).unwrap();
        }
        multi_object_measures(&frames, &links, &TwoRoundings, &errors, &mut ws, &mut out).unwrap();
        out.value.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    let (alone, after_gradients) = (fresh(false), fresh(true));
    assert_eq!(alone, after_gradients);
    let rounded_otherwise = (0..3).any(|i| {
        let q = errors.value[i];
        TwoRoundings.value(q).to_bits() != TwoRoundings.value_and_derivative(q).0.to_bits()
    });
    assert!(rounded_otherwise, "the test's φ rounds its two methods otherwise");
}

/// Regression guard: a NaN axis point at the innermost joint, which is also its link's
/// origin, once reached a frames-given pass by a hand-edited `Frames` and had to be an
/// error there (a bit-pattern test for the "no shift needed" skip returned a finite δ̂).
/// Such frames cannot be built now: `Frames::from_parts` refuses a non-finite axis point.
#[test]
fn a_nan_axis_point_at_the_link_origin_cannot_be_built() {
    let chain = dh_chain("one", &[DhLink::revolute(0.5, 0.0, 0.0)]).unwrap();
    let frames = Frames::at(&chain, &[0.3]).unwrap();
    let mut poses = frames.link_poses().to_vec();
    poses[1].translation.x = f64::NAN;
    let mut axes = frames.axes().to_vec();
    axes[0].point = Point3::from(poses[1].translation.vector);
    assert!(Frames::from_parts(
        frames.q().to_vec(),
        poses,
        axes,
        frames.kinds().to_vec(),
        *frames.tool_pose()
    )
    .is_err());
}

proptest! {
    /// The values alone equal a gradient call's values bit for bit (`to_bits`, so a zero's
    /// sign counts too), with frames given, for D-H chains (each link shifted to its
    /// joint's axis point) and chains of the general joint form, both φ, slices and
    /// checked moments.
    #[test]
    fn the_values_alone_are_a_gradient_calls_bit_for_bit(
        dh in scene(1, 10),
        general in general_scene(1, 10),
    ) {
        for (chain, q, clouds, bounds) in [dh, general] {
            let n = q.len();
            let frames = Frames::at(&chain, &q).unwrap();
            let moments = chain_moments(&clouds);
            let links = LinkMoments::new(moments.clone()).unwrap();
            let errors = synthetic_errors(&bounds, &q);
            let bits = |m: &Measures| m.value.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            for phi in [&EuclideanDistance as &dyn Phi, &PathLength as &dyn Phi] {
                let (mut alone, mut with) = (Measures::new(n), Measures::new(n));
                multi_object_measures(&frames, &moments[..], phi, &errors, &mut MeasureScratch::new(n), &mut alone).unwrap();
                multi_object_gradients(&frames, &moments[..], phi, &errors, &mut MeasureScratch::new(n), &mut with).unwrap();
                prop_assert_eq!(bits(&alone), bits(&with), "slice, φ {}", phi.name());
                multi_object_measures(&frames, &links, phi, &errors, &mut MeasureScratch::new(n), &mut alone).unwrap();
                multi_object_gradients(&frames, &links, phi, &errors, &mut MeasureScratch::new(n), &mut with).unwrap();
                prop_assert_eq!(bits(&alone), bits(&with), "checked, φ {}", phi.name());
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Every route of the multi-object measure compiled for the CPU's wide vector
    /// instructions (AVX2 where it has them) gives the baseline build's numbers bit for bit:
    /// the values with frames given (slice and checked moments) and from q, the all-joint
    /// gradients in both pair layouts (the all-revolute chains of 13 to 30 joints take the
    /// column layout, the others the records) and one joint's row, for both φ. (Rows above `PARALLEL_FROM` joints run on rayon's
    /// threads, where `scalar` does not reach; they are the same row code.)
    #[test]
    fn every_route_is_the_same_bits_with_wide_vectors(
        (chain, q, clouds, bounds) in prop_oneof![scene(1, 12), revolute_scene(13, 30), general_scene(1, 12)],
    ) {
        let n = q.len();
        let frames = Frames::at(&chain, &q).unwrap();
        let moments = chain_moments(&clouds);
        let links = LinkMoments::new(moments.clone()).unwrap();
        let local = LocalChain::new(&chain);
        let errors = synthetic_errors(&bounds, &q);
        let routes = || {
            let mut bits = Vec::new();
            let mut keep = |v: &[f64]| bits.extend(v.iter().map(|x| x.to_bits()));
            for phi in [&EuclideanDistance as &dyn Phi, &PathLength as &dyn Phi] {
                let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
                multi_object_measures(&frames, &moments[..], phi, &errors, &mut ws, &mut out).unwrap();
                keep(&out.value);
                multi_object_measures(&frames, &links, phi, &errors, &mut ws, &mut out).unwrap();
                keep(&out.value);
                multi_object_measures_from_q(&local, &q, &links, phi, &errors, &mut ws, &mut out).unwrap();
                keep(&out.value);
                multi_object_gradients(&frames, &moments[..], phi, &errors, &mut ws, &mut out).unwrap();
                keep(&out.value);
                keep(&out.gradient);
                multi_object_gradients(&frames, &links, phi, &errors, &mut ws, &mut out).unwrap();
                keep(&out.value);
                keep(&out.gradient);
                let mut row = vec![0.0; n];
                let i = n / 2;
                let value = multi_object_gradient_row(
                    &frames, &links, phi, i, errors.value[i], &errors.gradient[i * n..(i + 1) * n], &mut ws, &mut row,
                ).unwrap();
                keep(&[value]);
                keep(&row);
            }
            bits
        };
        let wide = routes();
        prop_assert_eq!(wide, faultline_kinematics::vector::scalar(routes));
    }
}
