//! The free-swinging model: the planar arm of Sec. V by hand, an independent damped-pendulum
//! simulation, finite differences of ∇q̃, stops, neutral and near-neutral cases, bad input,
//! and δ̂_i / ∇δ̂_i end to end through the measures crate.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{
    cases, close, evaluate, fd4, fd_row, fixture, loads, outboard, scene, simulate_revolute, spread,
    with_point_masses, Masses,
};
use faultline_composite::JointErrors;
use faultline_composite::{Input, InputError};
use faultline_failures::{
    FailureModel, FailureScratch, FailuresError, FreeSwinging, Neutral, Status, Stop, DEFAULT_TOLERANCE,
};
use faultline_kinematics::strategies::run_counted;
use faultline_kinematics::{dh_chain, DhLink, Frames, JointKind, Limits};
use faultline_measures::{multi_object_gradients, EuclideanDistance, Measures, PathLength, Phi};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use nalgebra::Vector3;
use proptest::prelude::*;

fn planar(q: &[f64]) -> (JointErrors, FailureScratch) {
    let robot = fixture("planar3.toml");
    evaluate(&robot.chain, q, &robot.gravity)
}

/// Wraps an angle difference into (−π, π].
fn wrapped(a: f64) -> f64 {
    let mut a = a % (2.0 * PI);
    if a <= -PI {
        a += 2.0 * PI;
    }
    if a > PI {
        a -= 2.0 * PI;
    }
    a
}

/// Sec. V arm stretched along +x, gravity −y: every outboard centre of mass lies on +x of
/// its joint, so each joint swings −π/2 to hang straight down.
#[test]
fn planar3_stretched_swings_down_a_quarter_turn() {
    let (e, ws) = planar(&[0.0, 0.0, 0.0]);
    for i in 0..3 {
        assert!((e.value[i] + FRAC_PI_2).abs() < 1e-12, "joint {}: {}", i + 1, e.value[i]);
        assert_eq!(ws.status[i], Status::Settled);
    }
    // Outboard masses 1 kg each: U = 3, 2, 1; the gravity load is U·|c|·g.
    for (i, (u, c)) in [(3.0, 1.5), (2.0, 1.0), (1.0, 0.5)].iter().enumerate() {
        assert!((loads(&ws)[i] - u * c * 9.81).abs() < 1e-9);
    }
}

/// Hand gradients at q = 0. Joint 1: h*_1 = (4.5, 0); turning joint 2 moves h by
/// z × h*_2 = (0, 2), so the centroid's angle rises by 4.5·2/4.5² = 4/9 and q̃_1 falls by
/// 4/9; joint 3 likewise by 0.5·4.5/4.5² = 1/9. Joint 2: h*_2 = (2, 0), joint 3 gives
/// 0.5·2/4 = 1/4. Every j ≤ i turns the whole outboard set with the axis: −1.
#[test]
fn planar3_hand_gradients_at_zero() {
    let (e, _) = planar(&[0.0, 0.0, 0.0]);
    let expected = [[-1.0, -4.0 / 9.0, -1.0 / 9.0], [-1.0, -1.0, -0.25], [-1.0, -1.0, -1.0]];
    for (i, row) in expected.iter().enumerate() {
        for (j, want) in row.iter().enumerate() {
            assert!((e.gradient_row(i)[j] - want).abs() < 1e-12, "∂q̃_{}/∂q_{}", i + 1, j + 1);
        }
    }
}

/// Already hanging straight down: q̃ = 0 everywhere, with a finite gradient that matches
/// finite differences.
#[test]
fn planar3_hanging_is_at_rest_with_finite_gradient() {
    let robot = fixture("planar3.toml");
    let q = [-FRAC_PI_2, 0.0, 0.0];
    let (e, ws) = evaluate(&robot.chain, &q, &robot.gravity);
    for i in 0..3 {
        assert!(e.value[i].abs() < 1e-12);
        assert_eq!(ws.status[i], Status::Settled);
        let fd = fd_row(&robot.chain, &q, &robot.gravity, i, 1e-4).unwrap();
        for j in 0..3 {
            assert!(e.gradient_row(i)[j].is_finite());
            assert!(close(e.gradient_row(i)[j], fd[j], 1e-7, 1.0));
        }
    }
}

/// Link 1 down, links 2-3 along +x from (0, −1): joints 2 and 3 swing −π/2; joint 1's
/// outboard centroid (2, −2.5)/3 sits atan2(−2.5, 2) from +x, so q̃_1 = −π/2 + atan2(2.5, 2).
/// Link 1 along +x, links 2-3 straight up: joint 1's centroid (2.5, 2)/3 gives
/// q̃_1 = −π/2 − atan2(2, 2.5); joints 2 and 3 are upside down, |q̃| = π.
#[test]
fn planar3_hand_values_bent() {
    let (e, _) = planar(&[-FRAC_PI_2, FRAC_PI_2, 0.0]);
    assert!((e.value[0] - (-FRAC_PI_2 + 2.5f64.atan2(2.0))).abs() < 1e-12);
    assert!((e.value[1] + FRAC_PI_2).abs() < 1e-12);
    assert!((e.value[2] + FRAC_PI_2).abs() < 1e-12);

    let (e, ws) = planar(&[0.0, FRAC_PI_2, 0.0]);
    assert!((e.value[0] - (-FRAC_PI_2 - 2.0f64.atan2(2.5))).abs() < 1e-12);
    for i in 1..3 {
        assert!((e.value[i].abs() - PI).abs() < 1e-12, "joint {}: {}", i + 1, e.value[i]);
        assert_eq!(ws.status[i], Status::Settled);
        assert!(e.gradient_row(i).iter().all(|g| g.is_finite()));
    }
}

/// Exactly upside down gives +π (never −π): a one-link pendulum straight up.
#[test]
fn upside_down_gives_plus_pi() {
    let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    let chain = with_point_masses(chain, &vec![vec![(1.0, Vector3::zeros())]]);
    // Link along +x at q = 0; gravity along −x puts the mass straight above the axis.
    let (e, ws) = evaluate(&chain, &[0.0], &Vector3::new(-9.81, 0.0, 0.0));
    assert_eq!(e.value[0], PI);
    assert_eq!(ws.status[0], Status::Settled);
    assert_eq!(e.gradient, vec![-1.0]);
}

/// Planar arm with limits: a stop on the way is hit; q̃ = limit − q_i, ∂q̃_i/∂q_j = −δ_ij.
#[test]
fn planar3_stop_on_the_way() {
    let mut robot = fixture("planar3.toml");
    robot.chain.joints[1].limits = Some(Limits { lower: -0.3, upper: 1.0 });
    let (e, ws) = evaluate(&robot.chain, &[0.0, 0.0, 0.0], &robot.gravity);
    assert_eq!(ws.status[1], Status::Stop(Stop::Lower));
    assert!((e.value[1] + 0.3).abs() < 1e-15);
    assert_eq!(e.gradient_row(1), &[0.0, -1.0, 0.0]);
    // The stop on the far side is not on the way.
    robot.chain.joints[1].limits = Some(Limits { lower: -2.0, upper: 0.1 });
    let (e, ws) = evaluate(&robot.chain, &[0.0, 0.0, 0.0], &robot.gravity);
    assert_eq!(ws.status[1], Status::Settled);
    assert!((e.value[1] + FRAC_PI_2).abs() < 1e-12);
}

/// At a stop already: q̃ = 0 with slope −1 while q_i is at the limit; strictly past it,
/// q̃ = 0 and the gradient is zero (pressed against the stop).
#[test]
fn at_and_beyond_the_stop() {
    let mut robot = fixture("planar3.toml");
    robot.chain.joints[2].limits = Some(Limits { lower: 0.0, upper: 1.0 });
    let (e, ws) = evaluate(&robot.chain, &[0.0, 0.0, 0.0], &robot.gravity);
    assert_eq!(ws.status[2], Status::Stop(Stop::Lower));
    assert_eq!(e.value[2], 0.0);
    assert_eq!(e.gradient_row(2), &[0.0, 0.0, -1.0]);
    let (e, ws) = evaluate(&robot.chain, &[0.0, 0.0, -0.2], &robot.gravity);
    assert_eq!(ws.status[2], Status::Stop(Stop::Lower));
    assert_eq!(e.value[2], 0.0);
    assert_eq!(e.gradient_row(2), &[0.0, 0.0, 0.0]);
}

/// Neutral: axis parallel to gravity (the K-1207i's joint 1 under its file's gravity −z),
/// and the planar arm with gravity normal to its plane: q̃ = 0, ∇q̃ = 0, flagged.
#[test]
fn axis_along_gravity_is_neutral() {
    let robot = fixture("k1207i.toml");
    let q = robot.configurations["home"].clone();
    let (e, ws) = evaluate(&robot.chain, &q, &robot.gravity);
    assert_eq!(ws.status[0], Status::Neutral(Neutral::AxisAlongGravity));
    assert_eq!(e.value[0], 0.0);
    assert!(e.gradient_row(0).iter().all(|g| *g == 0.0));
    assert!(ws.status[0].is_neutral() && !ws.status[0].hit_stop());

    let planar = fixture("planar3.toml");
    let (e, ws) = evaluate(&planar.chain, &[0.3, 0.2, 0.1], &Vector3::new(0.0, 0.0, -9.81));
    assert!(ws.status.iter().all(|s| *s == Status::Neutral(Neutral::AxisAlongGravity)));
    assert!(e.value.iter().chain(&e.gradient).all(|v| *v == 0.0));
}

/// Neutral: the outboard centre of mass on the axis (a mass balanced about joint 2), no
/// masses at all (every joint), and no gravity.
#[test]
fn centre_on_axis_no_mass_and_no_gravity_are_neutral() {
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    // Joint 2 is at (1, 0) and link 2's frame at (2, 0): its masses at −1.5 and −0.5 m in
    // that frame sit at (0.5, 0) and (1.5, 0), balanced on joint 2's axis.
    let masses: Masses = vec![
        vec![(1.0, Vector3::new(-0.5, 0.0, 0.0))],
        vec![(1.0, Vector3::new(-1.5, 0.0, 0.0)), (1.0, Vector3::new(-0.5, 0.0, 0.0))],
    ];
    let balanced = with_point_masses(chain.clone(), &masses);
    let g = Vector3::new(0.0, -9.81, 0.0);
    let (e, ws) = evaluate(&balanced, &[0.0, 0.0], &g);
    assert_eq!(ws.status[1], Status::Neutral(Neutral::CentreOnAxis));
    assert_eq!(e.value[1], 0.0);
    assert!(e.gradient_row(1).iter().all(|v| *v == 0.0));
    assert_eq!(ws.status[0], Status::Settled);

    let (e, ws) = evaluate(&chain, &[0.3, -0.2], &g);
    assert!(ws.status.iter().all(|s| *s == Status::Neutral(Neutral::NoMass)));
    assert!(e.value.iter().chain(&e.gradient).all(|v| *v == 0.0));

    let (e, ws) = evaluate(&balanced, &[0.3, -0.2], &Vector3::zeros());
    assert!(ws.status.iter().all(|s| *s == Status::Neutral(Neutral::NoGravity)));
    assert!(e.value.iter().chain(&e.gradient).all(|v| *v == 0.0));
}

/// Near-neutral: a centroid just off the axis (relative offset 1e-6 ≫ the 1e-9 tolerance)
/// is settled with the exact rest angle and a large but finite gradient (∝ 1/offset)
/// that still matches finite differences; one inside the tolerance is neutral.
#[test]
fn near_neutral_is_exact_with_a_large_gradient() {
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let g = Vector3::new(0.0, -9.81, 0.0);
    for (offset, neutral) in [(1e-6, false), (1e-12, true)] {
        let masses: Masses = vec![
            vec![(1.0, Vector3::new(-0.5, 0.0, 0.0))],
            vec![(1.0, Vector3::new(-1.5, 0.0, 0.0)), (1.0, Vector3::new(-0.5 + offset, 0.0, 0.0))],
        ];
        let chain = with_point_masses(chain.clone(), &masses);
        let q = [0.0, 0.4];
        let (e, ws) = evaluate(&chain, &q, &g);
        if neutral {
            assert_eq!(ws.status[1], Status::Neutral(Neutral::CentreOnAxis));
            assert_eq!(e.value[1], 0.0);
            continue;
        }
        assert_eq!(ws.status[1], Status::Settled);
        // The centroid is on +x of link 2 (angle 0.4 from +x): rest at −π/2 − 0.4.
        assert!((e.value[1] - (-FRAC_PI_2 - 0.4)).abs() < 1e-9);
        assert!(loads(&ws)[1] < 1e-4);
        // ∂q̃_2/∂q_1 is −1 still (rigid); the gradient stays finite.
        assert!(e.gradient_row(1).iter().all(|v| v.is_finite()));
        assert!((e.gradient_row(1)[0] + 1.0).abs() < 1e-9);
    }
}

/// Prismatic joints slide to the stop in the sense of gravity along the axis, stay put
/// when the axis is horizontal, and are a typed error with no stop on that side.
#[test]
fn prismatic_slides_to_the_stop() {
    // One prismatic joint along z (D-H), a mass on it.
    let link = DhLink::prismatic(0.0, 0.0, 0.0, 0.0);
    let mut chain = dh_chain("slider", &[link]).unwrap();
    chain = with_point_masses(chain, &vec![vec![(2.0, Vector3::zeros())]]);
    chain.joints[0].limits = Some(Limits { lower: -0.5, upper: 0.7 });
    let (e, ws) = evaluate(&chain, &[0.1], &Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(ws.status[0], Status::Stop(Stop::Lower));
    assert!((e.value[0] + 0.6).abs() < 1e-15);
    assert_eq!(e.gradient, vec![-1.0]);
    assert!((loads(&ws)[0] - 2.0 * 9.81).abs() < 1e-12);
    let (e, ws) = evaluate(&chain, &[0.1], &Vector3::new(0.0, 0.3, 9.81));
    assert_eq!(ws.status[0], Status::Stop(Stop::Upper));
    assert!((e.value[0] - 0.6).abs() < 1e-15);
    let (e, ws) = evaluate(&chain, &[0.1], &Vector3::new(0.0, -9.81, 0.0));
    assert_eq!(ws.status[0], Status::Neutral(Neutral::AxisHorizontal));
    assert_eq!(e.value[0], 0.0);

    chain.joints[0].limits = None;
    let model = FreeSwinging::from_chain(&chain, Vector3::new(0.0, 0.0, -9.81)).unwrap();
    let frames = Frames::at(&chain, &[0.1]).unwrap();
    let err = model.joint_errors(&frames).unwrap_err();
    assert!(matches!(err, FailuresError::Unbounded { joint: 1, upward: false }), "{err}");
}

/// A robot file's gravity is in the base frame (frame 0; `Robot::gravity`, docs/robot-file.md)
/// while the frames are in world axes, which differ when the file places frame 0 with
/// `[base]`. Re-placing the base moves gravity with it, so q̃ and ∇q̃ from `from_robot` (and
/// so from the `free-swinging` spec) must not change; the world gravity is R_base·g.
#[test]
fn from_robot_takes_file_gravity_in_the_base_frame_not_world_axes() {
    let path =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/planar3.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let placed = text.replacen(
        "[configurations]",
        "[base]\nxyz = [0.4, -1.0, 2.0]\nrpy = [0.3, -0.2, 1.1]\n\n[configurations]",
        1,
    );
    let dir = std::env::temp_dir().join(format!("faultline-failures-base-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("planar3-placed.toml");
    std::fs::write(&file, placed).unwrap();
    let moved = faultline_kinematics::Robot::load(&file, &Default::default()).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert!(moved.chain.base.rotation.angle() > 0.1, "the file rotates frame 0");

    let plain = fixture("planar3.toml");
    let q = [0.3, -0.8, 1.2];
    let at = |robot: &faultline_kinematics::Robot, model: &dyn FailureModel| {
        model.joint_errors(&Frames::at(&robot.chain, &q).unwrap()).unwrap()
    };
    let (want, want_ws) = at(&plain, &FreeSwinging::from_robot(&plain).unwrap());
    let from_robot = FreeSwinging::from_robot(&moved).unwrap();
    let world = moved.chain.base.rotation * moved.gravity;
    assert!((from_robot.gravity() - world).norm() < 1e-12, "{:?} vs {world:?}", from_robot.gravity());
    let spec = faultline_failures::parse_failure("free-swinging", &moved).unwrap();
    for (e, ws) in [at(&moved, &from_robot), at(&moved, spec.as_ref())] {
        assert_eq!(ws.status, want_ws.status);
        for (a, b) in e.value.iter().zip(&want.value).chain(e.gradient.iter().zip(&want.gradient)) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }
}

/// The rest angle depends on gravity's direction only, so any finite, non-zero gravity
/// gives the same q̃, ∇q̃ and statuses as Earth's, with the gravity load in proportion.
/// |g| = 1e200 m/s² once overflowed |g|² and made every horizontal axis "along gravity";
/// |g| = 1e-200 m/s² underflowed it and reported "no gravity" for a non-zero vector.
#[test]
fn extreme_gravity_magnitudes_are_not_misread_as_neutral() {
    let robot = fixture("planar3.toml");
    let q = [0.3, -0.8, 1.2];
    let dir = Vector3::new(0.2, -1.0, 0.1).normalize();
    let (want, want_ws) = evaluate(&robot.chain, &q, &(dir * 9.81));
    assert!(want_ws.status.iter().all(|s| *s == Status::Settled));
    for scale in [1e200, 1e-200, 1e-300] {
        let (e, ws) = evaluate(&robot.chain, &q, &(dir * scale));
        assert_eq!(ws.status, want_ws.status, "|g| = {scale}");
        for (a, b) in e.value.iter().zip(&want.value).chain(e.gradient.iter().zip(&want.gradient)) {
            assert!((a - b).abs() < 1e-12, "|g| = {scale}: {a} vs {b}");
        }
        for i in 0..3 {
            let expected = loads(&want_ws)[i] * scale / 9.81;
            assert!((loads(&ws)[i] - expected).abs() <= 1e-12 * expected, "|g| = {scale}");
        }
    }
    // Finite components whose length is not representable: a typed error, not a guess.
    let err = FreeSwinging::from_chain(&robot.chain, Vector3::new(1.5e308, -1.5e308, 0.0)).unwrap_err();
    assert!(matches!(err, FailuresError::BadGravity { .. }), "{err}");
}

/// `values` (O(n), no gradient) gives the same values and statuses as `evaluate`; `only`
/// fails one joint and leaves the others healthy.
#[test]
fn values_and_only_agree_with_evaluate() {
    let robot = fixture("planar3.toml");
    let model = FreeSwinging::from_robot(&robot).unwrap();
    let frames = Frames::at(&robot.chain, &[0.2, -0.7, 1.1]).unwrap();
    let (e, ws) = model.joint_errors(&frames).unwrap();
    let mut ws2 = FailureScratch::new(3);
    let mut v = vec![0.0; 3];
    model.values(&frames, &mut ws2, &mut v).unwrap();
    assert_eq!(v, e.value);
    assert_eq!(ws2.status, ws.status);
    let only = model.clone().only(1).unwrap();
    let (e2, ws3) = only.joint_errors(&frames).unwrap();
    assert_eq!(ws3.status[0], Status::Healthy);
    assert_eq!(ws3.status[2], Status::Healthy);
    assert_eq!(e2.value, vec![0.0, e.value[1], 0.0]);
    assert_eq!(e2.gradient_row(1), e.gradient_row(1));
    assert!(e2.gradient_row(0).iter().chain(e2.gradient_row(2)).all(|g| *g == 0.0));
}

/// Bad input: NaN q, wrong lengths everywhere, joint numbers 0 and n + 1, bad moments,
/// non-finite gravity or tolerance — all typed errors, never panics.
#[test]
fn bad_input_is_a_typed_error() {
    let robot = fixture("planar3.toml");
    let model = FreeSwinging::from_robot(&robot).unwrap();
    let frames = Frames::at(&robot.chain, &[0.1, 0.2, 0.3]).unwrap();
    let mut ws = FailureScratch::new(3);
    let mut out = JointErrors::zeros(3);

    // a NaN q cannot reach the model: no Frames holds one (their constructors refuse it)
    assert!(Frames::at(&robot.chain, &[0.1, f64::NAN, 0.3]).is_err());

    let wrong = |e: &FailuresError, which: Input, want: usize, have: usize| {
        matches!(e, FailuresError::Input(InputError::WrongLength { input, expected, got })
            if *input == which && *expected == want && *got == have)
    };
    let err = model.evaluate(&frames, &mut FailureScratch::new(2), &mut out).unwrap_err();
    assert!(wrong(&err, Input::Scratch, 3, 2), "{err}");
    let err = model.evaluate(&frames, &mut ws, &mut JointErrors::zeros(4)).unwrap_err();
    assert!(wrong(&err, Input::JointErrors, 3, 4), "{err}");
    let other = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let err = model.evaluate(&Frames::at(&other, &[0.0, 0.0]).unwrap(), &mut ws, &mut out).unwrap_err();
    assert!(wrong(&err, Input::FramesQ, 3, 2), "{err}");
    let mut v = vec![0.0; 2];
    let err = model.values(&frames, &mut ws, &mut v).unwrap_err();
    assert!(wrong(&err, Input::JointErrors, 3, 2), "{err}");

    let err = model.clone().only(3).unwrap_err();
    assert!(
        matches!(err, FailuresError::Input(InputError::JointIndexOutOfRange { index: 3, n: 3 })),
        "{err}"
    );

    let (moments, _) = link_moments(&robot.chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
    let err = FreeSwinging::new(&robot.chain, moments[..3].to_vec(), robot.gravity).unwrap_err();
    assert!(wrong(&err, Input::LinkMoments, 4, 3), "{err}");
    let mut bad = moments.clone();
    bad[3].m = -1.0;
    assert!(matches!(
        FreeSwinging::new(&robot.chain, bad.clone(), robot.gravity),
        Err(FailuresError::BadMoments { link: 3 })
    ));
    // regression: massless with a first moment was taken for an empty link (`NoMass`)
    // although gravity pulls on it (z·(h × g) ≠ 0)
    bad[3].m = 0.0;
    bad[3].h = Vector3::new(0.5, 0.0, 0.0);
    assert!(matches!(
        FreeSwinging::new(&robot.chain, bad.clone(), robot.gravity),
        Err(FailuresError::BadMoments { link: 3 })
    ));
    bad[3].m = 1.0;
    bad[2].h.x = f64::INFINITY;
    assert!(matches!(
        FreeSwinging::new(&robot.chain, bad, robot.gravity),
        Err(FailuresError::BadMoments { link: 2 })
    ));
    assert!(matches!(
        FreeSwinging::from_robot(&robot).unwrap().with_tolerance(f64::NAN),
        Err(FailuresError::BadTolerance { .. })
    ));
    assert!(matches!(
        FreeSwinging::from_chain(&robot.chain, Vector3::new(0.0, f64::NAN, 0.0)),
        Err(FailuresError::BadGravity { .. })
    ));
    assert_eq!(model.tolerance(), DEFAULT_TOLERANCE);
}

/// The K-1207i at the paper's hand pose (37), one IK solution from `home`: q̃_i for every
/// joint (printed with `--nocapture`; values for the report), each finite, joint 1 neutral
/// (its axis is the base z, parallel to the file's gravity), gradients matching finite
/// differences for the four settled joints with a clean stencil.
#[test]
fn k1207i_at_the_paper_pose() {
    use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};
    let robot = fixture("k1207i.toml");
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    let target = Isometry3::from_parts(
        Translation3::new(-0.25, -0.60, 0.0),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    );
    let start = robot.configurations["home"].clone();
    let sol = faultline_kinematics::solve_ik(&robot.chain, &target, &start, &Default::default()).unwrap();
    let (e, ws) = evaluate(&robot.chain, &sol.q, &robot.gravity);
    println!("K-1207i pose (37): q = {:?}", sol.q);
    let mut checked = 0;
    for i in 0..7 {
        println!(
            "joint {}: q̃ = {:+.6} rad  status {}  gravity load {:.3} N·m",
            i + 1,
            e.value[i],
            ws.status[i].as_str(),
            loads(&ws)[i]
        );
        assert!(e.value[i].is_finite());
        if ws.status[i] == Status::Settled {
            if let Some(fd) = fd_row(&robot.chain, &sol.q, &robot.gravity, i, 1e-5) {
                for j in 0..7 {
                    assert!(close(e.gradient_row(i)[j], fd[j], 1e-7, 1.0), "∂q̃_{}/∂q_{}", i + 1, j + 1);
                }
                checked += 1;
            }
        }
    }
    assert_eq!(ws.status[0], Status::Neutral(Neutral::AxisAlongGravity));
    // Joint 1 is neutral; four of the other six are settled with a clean stencil and
    // have their gradient rows checked (the pose is fixed, so the count is exact).
    assert_eq!(checked, 4, "gradient rows checked against finite differences");
}

/// End to end: with free-swinging q̃(q), δ̂_i(q) = φ(q̃_i(q))·ẑ·I*ẑ (or q̃²U) and the
/// measures crate's ∇δ̂_i, including the dφ/dq̃ · ∇q̃_i term, against finite differences
/// of δ̂_i(q), on the planar arm and the K-1207i, both φ.
#[test]
fn delta_hat_end_to_end_on_fixtures() {
    let planar = fixture("planar3.toml");
    let k = fixture("k1207i.toml");
    let cases: [(&faultline_kinematics::Robot, Vec<f64>); 3] = [
        (&planar, vec![0.3, -0.8, 1.2]),
        (&planar, vec![-2.0, 0.5, 0.5]),
        (&k, k.configurations["home"].clone()),
    ];
    let mut checked = 0;
    for (robot, q) in cases {
        for phi in [&EuclideanDistance as &dyn Phi, &PathLength] {
            checked += check_delta_hat(&robot.chain, &q, &robot.gravity, phi, 1.0);
        }
    }
    // 2 φ × (3 + 3 + 7) rows, none with a status change within the stencil (fixed poses,
    // so the count is exact).
    assert_eq!(checked, 26, "rows checked against finite differences");
}

/// δ̂_i(q) with the model's q̃(q), the interest moments = the physical ones; `None` when a
/// status differs from `reference`.
fn delta_hat(
    chain: &faultline_kinematics::Chain,
    q: &[f64],
    gravity: &Vector3<f64>,
    phi: &dyn Phi,
    reference: Option<&[Status]>,
) -> Option<(Measures, Vec<Status>)> {
    let n = chain.dof();
    let (moments, _) = link_moments(chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
    let (e, ws) = evaluate(chain, q, gravity);
    if reference.is_some_and(|r| r != ws.status.as_slice()) {
        return None;
    }
    let frames = Frames::at(chain, q).unwrap();
    let mut mws = faultline_measures::MeasureScratch::new(n);
    let mut out = Measures::new(n);
    multi_object_gradients(&frames, &moments, phi, &e, &mut mws, &mut out).unwrap();
    Some((out, ws.status))
}

fn check_delta_hat(
    chain: &faultline_kinematics::Chain,
    q: &[f64],
    g: &Vector3<f64>,
    phi: &dyn Phi,
    floor: f64,
) -> usize {
    let (m, status) = delta_hat(chain, q, g, phi, None).unwrap();
    let mut checked = 0;
    for i in 0..chain.dof() {
        let fd = fd4(q, 1e-4, |x| delta_hat(chain, x, g, phi, Some(&status)).map(|(m, _)| m.value[i]));
        let Some(fd) = fd else { continue };
        let scale = m.gradient_row(i).iter().fold(floor, |a, b| a.max(b.abs()));
        for j in 0..chain.dof() {
            assert!(
                close(m.gradient_row(i)[j], fd[j], 1e-7, scale),
                "{} ∂δ̂_{}/∂q_{}: {} vs {} ({:?})",
                phi.name(),
                i + 1,
                j + 1,
                m.gradient_row(i)[j],
                fd[j],
                status[i]
            );
        }
        checked += 1;
    }
    checked
}

/// Whether joint i (0-based) of a scene is well away from the neutral and upside-down
/// cases, so that the pendulum simulation and finite differences are well conditioned.
fn well_conditioned(e: &JointErrors, ws: &FailureScratch, g: &Vector3<f64>, i: usize) -> bool {
    loads(ws)[i] > 0.05 * spread(ws, i) * g.norm() && e.value[i].abs() < PI - 0.05
}

/// The proptest configuration of this file: `PROPTEST_CASES` (default 32) cases.
fn config() -> ProptestConfig {
    ProptestConfig {
        source_file: Some(file!()),
        max_global_rejects: 1_000_000,
        ..ProptestConfig::with_cases(cases(32))
    }
}

/// At least `per_case` checks per generated case on average.
fn at_least(config: &ProptestConfig, per_case: f64) -> usize {
    (config.cases as f64 * per_case).ceil() as usize
}

/// The physical oracle: each revolute joint well away from neutral and upside down,
/// simulated alone as a heavily damped pendulum of the outboard point masses (RK4, hard
/// stops), comes to rest at q_i + q̃_i; whether it rests against a stop agrees with the
/// model's status. At least one joint per case on average is simulated.
#[test]
fn rest_angle_matches_damped_pendulum() {
    let config = config();
    let min = at_least(&config, 1.0);
    run_counted("rest_angle_matches_damped_pendulum", config, scene(1, 6), min, |(chain, q, g)| {
        let (e, ws) = evaluate(&chain, &q, &g);
        let mut checked = 0;
        for i in 0..chain.dof() {
            if chain.joints[i].kind != JointKind::Revolute || !well_conditioned(&e, &ws, &g, i) {
                continue;
            }
            let sim = simulate_revolute(&chain, &q, &g, i).expect("not neutral");
            prop_assert!(
                (sim.rest - e.value[i]).abs() < 1e-6,
                "joint {}: simulated {} vs model {} ({:?})",
                i + 1,
                sim.rest,
                e.value[i],
                ws.status[i]
            );
            prop_assert_eq!(sim.at_stop, ws.status[i].hit_stop());
            checked += 1;
        }
        Ok(checked)
    });
}

/// ∇q̃_i equals fourth-order central finite differences to 1e-7 relative, for settled
/// joints away from neutral and upside down (stops and statuses that change within the
/// stencil are skipped; their gradient is −δ_ij, checked above). At least one row per
/// case on average is compared.
#[test]
fn gradient_matches_finite_differences() {
    let config = config();
    let min = at_least(&config, 1.0);
    run_counted("gradient_matches_finite_differences", config, scene(1, 7), min, |(chain, q, g)| {
        let (e, ws) = evaluate(&chain, &q, &g);
        let mut checked = 0;
        for i in 0..chain.dof() {
            if ws.status[i] != Status::Settled || !well_conditioned(&e, &ws, &g, i) {
                continue;
            }
            let Some(fd) = fd_row(&chain, &q, &g, i, 1e-4) else { continue };
            for j in 0..chain.dof() {
                let a = e.gradient_row(i)[j];
                prop_assert!(close(a, fd[j], 1e-7, 1.0), "∂q̃_{}/∂q_{}: {} vs {}", i + 1, j + 1, a, fd[j]);
            }
            checked += 1;
        }
        Ok(checked)
    });
}

/// The rest value is where gravity's torque on the outboard set vanishes and the
/// potential is lowest: rotating the outboard centroid by q̃ puts c_⊥ along g_⊥
/// (checked for every settled revolute joint, by moving the configuration itself; at
/// least one joint per case on average).
#[test]
fn settled_centroid_points_down() {
    let config = config();
    let min = at_least(&config, 1.0);
    run_counted("settled_centroid_points_down", config, scene(1, 6), min, |(chain, q, g)| {
        let (e, ws) = evaluate(&chain, &q, &g);
        let mut checked = 0;
        for i in 0..chain.dof() {
            if ws.status[i] != Status::Settled || chain.joints[i].kind != JointKind::Revolute {
                continue;
            }
            let mut qa = q.clone();
            qa[i] += e.value[i];
            let (_, after) = evaluate(&chain, &qa, &g);
            let z = Frames::at(&chain, &qa).unwrap().axes()[i].direction.into_inner();
            let h = outboard(&after)[i].first_moment;
            let hp = h - z * h.dot(&z);
            let gp = g - z * g.dot(&z);
            let cos = hp.dot(&gp) / (hp.norm() * gp.norm());
            prop_assert!(cos > 1.0 - 1e-9, "joint {}: cos {}", i + 1, cos);
            checked += 1;
        }
        Ok(checked)
    });
}

/// δ̂_i and ∇δ̂_i end to end (measures crate, Euclidean φ) against finite differences of
/// δ̂_i(q) with q̃(q) recomputed, on random scenes whose settled joints are all well
/// conditioned (others are rejected and regenerated); rows whose statuses change within
/// the stencil are skipped, and at least one row per case on average is compared.
#[test]
fn delta_hat_gradient_end_to_end() {
    let config = config();
    let min = at_least(&config, 1.0);
    run_counted("delta_hat_gradient_end_to_end", config, scene(1, 5), min, |(chain, q, g)| {
        let (e, ws) = evaluate(&chain, &q, &g);
        let ok =
            (0..chain.dof()).all(|i| !ws.status[i].eq(&Status::Settled) || well_conditioned(&e, &ws, &g, i));
        prop_assume!(ok);
        Ok(check_delta_hat(&chain, &q, &g, &EuclideanDistance, 1.0))
    });
}

proptest! {
    #![proptest_config(config())]

    /// Stops forced on the way: with the limit put halfway to the free rest angle, the
    /// model stops there (q̃ = limit − q_i, ∂q̃_i/∂q_j = −δ_ij) and so does the pendulum.
    /// (Cases off the precondition are rejected and regenerated, so every one of the
    /// cases checks a joint.)
    #[test]
    fn stop_halfway_matches_damped_pendulum((chain, q, g) in scene(1, 5), pick in 0..6usize) {
        let mut chain = chain;
        let n = chain.dof();
        let i = pick % n;
        prop_assume!(chain.joints[i].kind == JointKind::Revolute);
        chain.joints[i].limits = None;
        let (free, ws) = evaluate(&chain, &q, &g);
        prop_assume!(well_conditioned(&free, &ws, &g, i) && free.value[i].abs() > 0.05);
        let half = q[i] + 0.5 * free.value[i];
        chain.joints[i].limits = Some(if free.value[i] > 0.0 {
            Limits { lower: q[i] - 4.0, upper: half }
        } else {
            Limits { lower: half, upper: q[i] + 4.0 }
        });
        let (e, ws) = evaluate(&chain, &q, &g);
        prop_assert!(ws.status[i].hit_stop());
        prop_assert!((e.value[i] - 0.5 * free.value[i]).abs() < 1e-12);
        for j in 0..n {
            prop_assert_eq!(e.gradient_row(i)[j], if j == i { -1.0 } else { 0.0 });
        }
        let sim = simulate_revolute(&chain, &q, &g, i).expect("not neutral");
        prop_assert!(sim.at_stop);
        prop_assert!((sim.rest - e.value[i]).abs() < 1e-12);
    }

    /// Neutral statuses give exactly q̃ = 0 and ∇q̃ = 0, and every output is finite.
    #[test]
    fn outputs_are_finite_and_neutral_is_zero((chain, q, g) in scene(1, 7)) {
        let (e, ws) = evaluate(&chain, &q, &g);
        prop_assert!(e.value.iter().chain(&e.gradient).all(|v| v.is_finite()));
        for i in 0..chain.dof() {
            if ws.status[i].is_neutral() {
                prop_assert_eq!(e.value[i], 0.0);
                prop_assert!(e.gradient_row(i).iter().all(|v| *v == 0.0));
            }
            prop_assert!(e.value[i] > -PI && e.value[i] <= PI || ws.status[i].hit_stop());
            prop_assert!(wrapped(e.value[i]) == e.value[i] || ws.status[i].hit_stop());
        }
    }
}

proptest! {
    #![proptest_config(config())]

    /// Regression: `settle` of one joint built the full n × n gradient (778 MB at n = 10⁴);
    /// `settle_one` gives joint i's value, gradient row, status and load in O(n), equal to
    /// what the all-joint evaluation gives for that joint, bit for bit — also from 12 joints
    /// on, where the all-joint rows read each joint's part from columns computed once.
    #[test]
    fn settle_one_equals_the_all_joint_row((chain, q, g) in scene(1, 20), pick in 0..20usize) {
        let n = chain.dof();
        let i = pick % n;
        let (all, ws_all) = evaluate(&chain, &q, &g);
        let model = FreeSwinging::from_chain(&chain, g).unwrap();
        let frames = Frames::at(&chain, &q).unwrap();
        let (mut ws, mut row) = (FailureScratch::new(n), vec![f64::NAN; n]);
        let value = model.settle_one(&frames, &mut ws, i, &mut row).unwrap();
        prop_assert_eq!(value, all.value[i]);
        prop_assert_eq!(&row[..], all.gradient_row(i));
        prop_assert_eq!(ws.status[i], ws_all.status[i]);
        prop_assert_eq!(loads(&ws)[i], loads(&ws_all)[i]);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// q̃, the statuses, the gravity loads and ∇q̃ compiled for the CPU's wide vector
    /// instructions (AVX2 where it has them) are the baseline build's bit for bit, on short
    /// chains and on chains long enough for the settled rows' column form.
    #[test]
    fn the_errors_are_the_same_bits_with_wide_vectors((chain, q, g) in prop_oneof![scene(1, 7), scene(12, 20)]) {
        let run = || {
            let (e, ws) = evaluate(&chain, &q, &g);
            let bits: Vec<u64> = e.value.iter().chain(&e.gradient).chain(loads(&ws)).map(|v| v.to_bits()).collect();
            (bits, ws.status.clone())
        };
        let wide = run();
        prop_assert_eq!(wide, faultline_kinematics::vector::scalar(run));
    }
}
