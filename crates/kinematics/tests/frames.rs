//! Forward kinematics and Jacobians: closed forms and finite differences.

use std::f64::consts::FRAC_PI_2;

#[cfg(feature = "dh-file")]
use faultline_kinematics::load_dh_file;
use faultline_kinematics::strategies::chain_and_q;
use faultline_kinematics::{dh_chain, DhLink, Frames, JointKind};
use nalgebra::{Matrix6xX, Point3, Vector3};
use proptest::prelude::*;

#[cfg(feature = "dh-file")]
fn fixture(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots").join(name)
}

/// Hand-computed planar poses: link k ends at Σ (cos Σθ, sin Σθ) of the unit links.
#[cfg(feature = "dh-file")]
#[test]
fn planar_arm_matches_hand_computed_poses() {
    let robot = load_dh_file(&fixture("planar3.toml")).unwrap();
    for q in [[0.0, 0.0, 0.0], [FRAC_PI_2, 0.0, 0.0], [0.3, -1.1, 2.0], [-2.5, 0.7, 0.1]] {
        let f = Frames::at(&robot.chain, &q).unwrap();
        let (mut x, mut y, mut th) = (0.0, 0.0, 0.0);
        for k in 0..3 {
            let axis = f.axes()[k];
            assert!((axis.point.coords - Vector3::new(x, y, 0.0)).norm() < 1e-12, "axis {k} point");
            assert!((axis.direction.into_inner() - Vector3::z()).norm() < 1e-12);
            th += q[k];
            x += th.cos();
            y += th.sin();
            let pose = f.link_poses()[k + 1];
            assert!((pose.translation.vector - Vector3::new(x, y, 0.0)).norm() < 1e-12, "link {k}");
            assert!(
                (pose.rotation.angle() - th.rem_euclid(std::f64::consts::TAU)).abs() < 1e-9
                    || (pose.rotation.angle()
                        - (std::f64::consts::TAU - th.rem_euclid(std::f64::consts::TAU)))
                    .abs()
                        < 1e-9
            );
        }
        assert!((f.tool_pose().translation.vector - Vector3::new(x, y, 0.0)).norm() < 1e-12);
    }
}

/// Paul's convention written out element by element for one link.
#[test]
fn dh_transform_matches_paul_matrix() {
    let (a, d, alpha, theta) = (0.3, -0.2, 0.7, 0.0);
    let q = 1.1;
    let t = DhLink { a, d, alpha, theta, kind: JointKind::Revolute }.transform(q).to_homogeneous();
    let (ct, st, ca, sa) = (q.cos(), q.sin(), alpha.cos(), alpha.sin());
    let expect = nalgebra::Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct,
        st,
        ct * ca,
        -ct * sa,
        a * st,
        0.0,
        sa,
        ca,
        d,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    assert!((t - expect).norm() < 1e-14, "{t} vs {expect}");
}

/// The K-1207i at q = 0 from Table I, by multiplying the printed matrices.
#[cfg(feature = "dh-file")]
#[test]
fn k1207i_zero_pose_matches_matrix_product() {
    let robot = load_dh_file(&fixture("k1207i.toml")).unwrap();
    let a = [-0.1016, 0.1016, -0.0857, 0.0857, -0.0591, 0.0591, 0.0];
    let d = [0.0, 0.0, 0.5461, 0.0, 0.5461, 0.0, 0.1778];
    let al = [-FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, 0.0];
    let q: [f64; 7] = [0.1, -1.0, -0.5, -1.2, 0.4, -0.3, 0.9];
    let mut t = nalgebra::Matrix4::identity();
    for i in 0..7 {
        let (ct, st, ca, sa) = (q[i].cos(), q[i].sin(), al[i].cos(), al[i].sin());
        t *= nalgebra::Matrix4::new(
            ct,
            -st * ca,
            st * sa,
            a[i] * ct,
            st,
            ct * ca,
            -ct * sa,
            a[i] * st,
            0.0,
            sa,
            ca,
            d[i],
            0.0,
            0.0,
            0.0,
            1.0,
        );
    }
    let f = Frames::at(&robot.chain, &q).unwrap();
    assert!((f.tool_pose().to_homogeneous() - t).norm() < 1e-12);
}

fn fk_point(
    chain: &faultline_kinematics::Chain,
    q: &[f64],
    link: usize,
    local: &Point3<f64>,
) -> (Vector3<f64>, nalgebra::UnitQuaternion<f64>) {
    let f = Frames::at(chain, q).unwrap();
    let pose = f.link_poses()[link];
    ((pose * local).coords, pose.rotation)
}

proptest! {
    /// The geometric Jacobian of any point of any link equals central finite differences
    /// of forward kinematics (linear rows) and of the link rotation (angular rows).
    #[test]
    fn jacobian_equals_finite_differences((chain, q) in chain_and_q(1, 12), lx in -1.0..1.0f64, ly in -1.0..1.0f64, lz in -1.0..1.0f64, pick in 0usize..100) {
        let n = chain.dof();
        let link = 1 + pick % n;
        let local = Point3::new(lx, ly, lz);
        let f = Frames::at(&chain, &q).unwrap();
        let world = f.link_poses()[link] * local;
        // NaN-filled: every entry must be written (zero for joints beyond `link`)
        let mut jac = Matrix6xX::from_element(n, f64::NAN);
        f.jacobian_into(link, &world, &mut jac).unwrap();
        let h = 1e-6;
        for j in 0..n {
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[j] += h;
            qm[j] -= h;
            let (pp, rp) = fk_point(&chain, &qp, link, &local);
            let (pm, rm) = fk_point(&chain, &qm, link, &local);
            let dv = (pp - pm) / (2.0 * h);
            let dw = (rp * rm.inverse()).scaled_axis() / (2.0 * h);
            let scale = 1.0 + jac.column(j).norm();
            prop_assert!((jac.fixed_view::<3, 1>(0, j) - dv).norm() < 1e-7 * scale, "linear column {}", j + 1);
            prop_assert!((jac.fixed_view::<3, 1>(3, j) - dw).norm() < 1e-7 * scale, "angular column {}", j + 1);
        }
    }

    /// Updating frames in place gives the same result as building them anew.
    #[test]
    fn update_in_place_equals_fresh((chain, q) in chain_and_q(1, 8)) {
        let mut f = Frames::new(&chain);
        f.update(&chain, &q).unwrap();
        prop_assert_eq!(f, Frames::at(&chain, &q).unwrap());
    }

    /// Moving the base moves every frame rigidly and leaves relative poses unchanged.
    #[test]
    fn moving_the_base_moves_everything_rigidly((chain, q) in chain_and_q(1, 8), t in proptest::array::uniform3(-2.0..2.0f64), r in proptest::array::uniform3(-3.0..3.0f64)) {
        let base = nalgebra::Isometry3::new(Vector3::from(t), Vector3::from(r));
        let f0 = Frames::at(&chain, &q).unwrap();
        let f1 = Frames::at(&chain.clone().with_base(base), &q).unwrap();
        for (a, b) in f0.link_poses().iter().zip(f1.link_poses()) {
            prop_assert!(((base * a).to_homogeneous() - b.to_homogeneous()).norm() < 1e-10);
        }
        for (a, b) in f0.axes().iter().zip(f1.axes()) {
            prop_assert!(((base * a.point) - b.point).norm() < 1e-10);
            prop_assert!(((base.rotation * a.direction.into_inner()) - b.direction.into_inner()).norm() < 1e-10);
        }
    }
}

/// A two-link chain with a prismatic joint: the Jacobian column of the slider is its axis.
#[test]
fn prismatic_column_is_the_axis() {
    let chain =
        dh_chain("rp", &[DhLink::revolute(0.5, 0.0, FRAC_PI_2), DhLink::prismatic(0.0, 0.2, 0.0, 0.0)])
            .unwrap();
    let f = Frames::at(&chain, &[0.4, 0.3]).unwrap();
    let jac = f.tool_jacobian();
    let z1 = f.axes()[1].direction.into_inner();
    assert!((jac.fixed_view::<3, 1>(0, 1) - z1).norm() < 1e-14);
    assert!(jac.fixed_view::<3, 1>(3, 1).norm() < 1e-14);
}

/// `Frames::update` refreshes the joint kinds too: frames made for one chain and updated
/// for another of the same size gave the old chain's Jacobian columns (kinds were copied
/// only by `Frames::new`).
#[test]
fn update_for_another_chain_uses_its_joint_kinds() {
    let revolute =
        dh_chain("rr", &[DhLink::revolute(0.5, 0.0, FRAC_PI_2), DhLink::revolute(0.3, 0.1, 0.0)]).unwrap();
    let prismatic =
        dh_chain("pp", &[DhLink::prismatic(0.5, 0.0, FRAC_PI_2, 0.0), DhLink::prismatic(0.3, 0.1, 0.0, 0.2)])
            .unwrap();
    let q = [0.4, 0.3];
    let mut f = Frames::new(&revolute);
    f.update(&prismatic, &q).unwrap();
    let fresh = Frames::at(&prismatic, &q).unwrap();
    assert_eq!(f.kinds(), fresh.kinds());
    assert_eq!(f.tool_jacobian(), fresh.tool_jacobian());
}

/// `point_in_world` indexed the link poses directly and panicked for a link beyond n.
#[test]
fn point_in_world_out_of_range_is_an_error_not_a_panic() {
    let chain = dh_chain("r", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    let f = Frames::at(&chain, &[FRAC_PI_2]).unwrap();
    let p = f.point_in_world(1, &Point3::new(1.0, 0.0, 0.0)).unwrap();
    assert!((p.coords - Vector3::new(0.0, 2.0, 0.0)).norm() < 1e-12);
    assert!(matches!(
        f.point_in_world(2, &Point3::origin()),
        Err(faultline_kinematics::KinematicsError::LinkOutOfRange { link: 2, n: 1 })
    ));
}

proptest! {
    /// Frames rebuilt from their own parts by `Frames::from_parts` (a user's own FK handing
    /// over its link poses and joint axes) equal forward kinematics' frames exactly,
    /// rotation matrices included, so every pass reading them computes the same numbers.
    #[test]
    fn frames_from_their_parts_equal_forward_kinematics((chain, q) in chain_and_q(1, 10)) {
        let fk = Frames::at(&chain, &q).unwrap();
        let rebuilt = Frames::from_parts(
            fk.q().to_vec(),
            fk.link_poses().to_vec(),
            fk.axes().to_vec(),
            fk.kinds().to_vec(),
            *fk.tool_pose(),
        )
        .unwrap();
        prop_assert_eq!(&rebuilt, &fk);
        for (r, p) in rebuilt.link_rotations().iter().zip(fk.link_poses()) {
            prop_assert_eq!(*r, p.rotation.to_rotation_matrix().into_inner());
        }
    }
}

/// `Frames::from_parts` refuses parts that do not describe one chain, each with a typed
/// error naming the link or joint: wrong lengths, a non-finite pose, value or axis, an axis
/// direction that is not unit.
#[test]
fn frames_from_inconsistent_parts_are_typed_errors() {
    use faultline_kinematics::{Axis, FramesProblem, KinematicsError};
    use nalgebra::{Isometry3, UnitVector3};
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let fk = Frames::at(&chain, &[0.3, -0.4]).unwrap();
    let (q, poses, axes, kinds, tool) =
        (fk.q().to_vec(), fk.link_poses().to_vec(), fk.axes().to_vec(), fk.kinds().to_vec(), *fk.tool_pose());
    let build = |q: Vec<f64>, poses: Vec<Isometry3<f64>>, axes: Vec<Axis>, kinds: Vec<JointKind>, tool| {
        Frames::from_parts(q, poses, axes, kinds, tool)
    };
    let wrong = |e: Result<Frames, KinematicsError>, want: usize, have: usize| matches!(e, Err(KinematicsError::WrongLength { expected, got }) if expected == want && got == have);
    assert!(wrong(build(q[..1].to_vec(), poses.clone(), axes.clone(), kinds.clone(), tool), 2, 1));
    assert!(wrong(build(q.clone(), poses[..2].to_vec(), axes.clone(), kinds.clone(), tool), 2, 1));
    assert!(wrong(build(q.clone(), poses.clone(), axes.clone(), kinds[..1].to_vec(), tool), 2, 1));
    let problem = |e: Result<Frames, KinematicsError>| match e {
        Err(KinematicsError::InvalidFrames { problem }) => Some(problem),
        _ => None,
    };
    let mut nan_pose = poses.clone();
    nan_pose[2].translation.vector.y = f64::NAN;
    assert_eq!(
        problem(build(q.clone(), nan_pose, axes.clone(), kinds.clone(), tool)),
        Some(FramesProblem::LinkPose { link: 2 })
    );
    let nan_tool = Isometry3::translation(f64::INFINITY, 0.0, 0.0);
    assert_eq!(
        problem(build(q.clone(), poses.clone(), axes.clone(), kinds.clone(), nan_tool)),
        Some(FramesProblem::ToolPose)
    );
    assert_eq!(
        problem(build(vec![0.3, f64::NAN], poses.clone(), axes.clone(), kinds.clone(), tool)),
        Some(FramesProblem::NotFinite { joint: 2 })
    );
    let mut long = axes.clone();
    long[0].direction = UnitVector3::new_unchecked(Vector3::new(0.0, 0.0, 2.0));
    assert_eq!(
        problem(build(q.clone(), poses.clone(), long, kinds.clone(), tool)),
        Some(FramesProblem::NotUnit { joint: 1, norm: 2.0 })
    );
    let e = build(q, poses, axes, kinds, nan_tool).unwrap_err();
    assert_eq!(e.to_string(), "frames: the tool pose is not finite");
}
