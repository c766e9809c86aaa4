//! Tests of `src/moments.rs`: transform, sum, parallel-axis shift, centroid, principal axes,
//! including the invariance properties (proptest).

use faultline_moments::strategies::{cuboid, isometry, moments, points, vector};
use faultline_moments::{principal_of, Cuboid, Moments, Points, Source};
use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
use proptest::prelude::*;

mod common;
use common::assert_close;

#[test]
fn from_inertial_is_the_parallel_axis_theorem() {
    let c = Vector3::new(0.1, -0.2, 0.3);
    let ic = Matrix3::new(2.0, 0.1, 0.0, 0.1, 3.0, -0.2, 0.0, -0.2, 4.0);
    let m = Moments::from_inertial(2.0, c, ic);
    assert_eq!(m.h, c * 2.0);
    let expect = ic + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * 2.0;
    assert!((m.inertia - expect).norm() < 1e-15);
    assert!((m.inertia_centroid().unwrap() - ic).norm() < 1e-14);
    assert!((m.centroid().unwrap() - c).norm() < 1e-16);
}

#[test]
fn zero_mass_has_no_centroid() {
    assert!(Moments::zero().centroid().is_none());
    assert!(Moments::zero().principal().is_none());
    assert_eq!(Moments::zero().relative_difference(&Moments::zero()), 0.0);
}

#[test]
fn principal_axes_of_a_rotated_box() {
    let pose = Isometry3::new(Vector3::new(0.5, 0.0, 0.0), Vector3::new(0.3, 0.4, 0.5));
    let b = Cuboid::new(Vector3::new(1.0, 2.0, 3.0)).unwrap().with_pose(pose).unwrap();
    let p = b.moments(1.0).principal().unwrap();
    let m = 6.0;
    let expect = [m / 12.0 * 5.0, m / 12.0 * 10.0, m / 12.0 * 13.0]; // (a²+b²), (a²+c²), (b²+c²)
    for k in 0..3 {
        assert!((p.values[k] - expect[k]).abs() < 1e-12, "{:?}", p.values);
    }
    assert!((p.axes.matrix().determinant() - 1.0).abs() < 1e-12);
    // smallest moment about the box's z axis (its longest edge)
    let z = pose.rotation * Vector3::z();
    assert!((p.axes.matrix().column(0).dot(&z).abs() - 1.0).abs() < 1e-9);
    assert!(principal_of(&Matrix3::from_element(f64::NAN)).is_none());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Transforming the object then reducing equals reducing then transforming.
    #[test]
    fn reduce_commutes_with_transform(p in points(), b in cuboid(), pose in isometry()) {
        let moved = Points::new(p.points().iter().map(|q| pose * q).collect(), p.weights().to_vec()).unwrap();
        assert_close(&moved.moments(1.0), &p.moments(1.0).transformed(&pose), 1e-12);
        let moved_box = Cuboid { pose: pose * b.pose, ..b };
        assert_close(&moved_box.moments(2.0), &b.moments(2.0).transformed(&pose), 1e-12);
        let solid = faultline_moments::Solid::new(&b.mesh().transformed(&pose)).unwrap();
        assert_close(&solid.moments(2.0), &b.moments(2.0).transformed(&pose), 1e-12);
    }

    /// Transforms compose, and the inverse undoes.
    #[test]
    fn transforms_compose(m in moments(), a in isometry(), b in isometry()) {
        assert_close(&m.transformed(&a).transformed(&b), &m.transformed(&(b * a)), 1e-11);
        assert_close(&m.transformed(&a).transformed(&a.inverse()), &m, 1e-11);
    }

    /// Sums commute and associate, and Sum agrees with +.
    #[test]
    fn sums_commute(a in moments(), b in moments(), c in moments(), pose in isometry()) {
        assert_eq!(a + b, b + a);
        assert_close(&((a + b) + c), &(a + (b + c)), 1e-14);
        let s: Moments = [a, b, c].iter().sum();
        assert_close(&s, &(a + b + c), 1e-14);
        // transform is linear
        assert_close(&(a + b).transformed(&pose), &(a.transformed(&pose) + b.transformed(&pose)), 1e-12);
    }

    /// The parallel-axis shift round-trips and agrees with the centroid form.
    #[test]
    fn parallel_axis_round_trips(m in moments(), p in vector(2.0)) {
        assert_close(&m.shifted(&p).shifted(&-p), &m, 1e-12);
        let c = m.centroid().unwrap();
        let ic = m.inertia_centroid().unwrap();
        let d = c - p;
        let expect = ic + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m.m;
        prop_assert!((m.inertia_about(&p) - expect).norm() <= 1e-11 * expect.norm().max(1e-12));
        prop_assert!((m.inertia_about(&c) - ic).norm() <= 1e-11 * m.inertia.norm().max(1e-12));
    }

    /// Principal values/axes reconstruct the centroidal tensor.
    #[test]
    fn principal_reconstructs(m in moments()) {
        let p = m.principal().unwrap();
        let a = p.axes.matrix();
        let rebuilt = a * Matrix3::from_diagonal(&p.values) * a.transpose();
        let ic = m.inertia_centroid().unwrap();
        prop_assert!((rebuilt - ic).norm() <= 1e-10 * ic.norm().max(1e-12));
        prop_assert!(p.values[0] <= p.values[1] && p.values[1] <= p.values[2]);
        prop_assert!((a.determinant() - 1.0).abs() < 1e-9);
    }

    /// The second moment and the inertia are two views of one tensor.
    #[test]
    fn second_moment_round_trips(m in moments()) {
        let back = Moments::from_second_moment(m.m, m.h, m.second_moment());
        assert_close(&back, &m, 1e-14);
    }
}

#[test]
fn point_helper_matches_points_source() {
    let p = Points::new(vec![Point3::new(0.3, 0.4, 0.5)], vec![2.0]).unwrap();
    assert_close(&p.moments(1.0), &Moments::point(2.0, Vector3::new(0.3, 0.4, 0.5)), 1e-15);
}
