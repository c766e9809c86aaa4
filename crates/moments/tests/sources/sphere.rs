use std::f64::consts::PI;

use faultline_moments::{Solid, Source, Sphere};
use nalgebra::{Isometry3, Matrix3, Vector3};

use crate::common::{assert_close, qmc_solid};

#[test]
fn closed_form() {
    let m = Sphere::new(2.0).unwrap().moments(0.5);
    let mass = 0.5 * 4.0 / 3.0 * PI * 8.0;
    assert!((m.m - mass).abs() < 1e-13);
    assert!((m.inertia - Matrix3::identity() * (0.4 * mass * 4.0)).norm() < 1e-12);
}

#[test]
fn posed_sphere_matches_qmc() {
    let c = Vector3::new(0.3, -0.1, 0.2);
    let s = Sphere::new(0.25).unwrap().with_pose(Isometry3::new(c, Vector3::new(1.0, 2.0, 3.0))).unwrap();
    let q = qmc_solid(
        |r| (r - c).norm() <= 0.25,
        |_| 2.0,
        c - Vector3::repeat(0.25),
        c + Vector3::repeat(0.25),
        400_000,
    );
    assert_close(&s.moments(2.0), &q, 2e-3);
}

#[test]
fn fine_tessellation_converges() {
    let s = Sphere::new(0.4).unwrap();
    let exact = s.moments(1.0);
    let d = Solid::new(&s.mesh(256)).unwrap().moments(1.0).relative_difference(&exact);
    assert!(d < 5e-4, "{d:e}");
}
