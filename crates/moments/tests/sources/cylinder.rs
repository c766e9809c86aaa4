use std::f64::consts::PI;

use faultline_moments::{Cylinder, Solid, Source};
use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use crate::common::{assert_close, qmc_solid};

#[test]
fn closed_form() {
    let c = Cylinder::new(0.5, 2.0).unwrap();
    let m = c.moments(1.0);
    let mass = PI * 0.25 * 2.0;
    assert!((m.m - mass).abs() < 1e-14);
    let ixx = mass * (3.0 * 0.25 + 4.0) / 12.0;
    let expect = Matrix3::from_diagonal(&Vector3::new(ixx, ixx, mass * 0.25 / 2.0));
    assert!((m.inertia - expect).norm() < 1e-14);
}

#[test]
fn posed_cylinder_matches_qmc() {
    let pose = Isometry3::new(Vector3::new(0.1, 0.2, -0.1), Vector3::new(0.0, 0.9, 0.3));
    let c = Cylinder::new(0.2, 0.5).unwrap().with_pose(pose).unwrap();
    let inv = pose.inverse();
    let inside = |r: &Vector3<f64>| {
        let l = inv * Point3::from(*r);
        l.x * l.x + l.y * l.y <= 0.04 && l.z.abs() <= 0.25
    };
    let t = pose.translation.vector;
    let q = qmc_solid(inside, |_| 1.0, t - Vector3::repeat(0.33), t + Vector3::repeat(0.33), 400_000);
    assert_close(&c.moments(1.0), &q, 3e-3);
}

/// The mesh is the inscribed regular n-gon prism, whose moments have a closed form:
/// area A = n r² sin(2π/n)/2, polar moment J = A r² (2 + cos(2π/n))/6.
#[test]
fn mesh_is_the_exact_prism() {
    let (r, l) = (0.3, 0.8);
    let cyl = Cylinder::new(r, l).unwrap();
    for n in [3usize, 6, 17, 64] {
        let solid = Solid::new(&cyl.mesh(n)).unwrap();
        let m = solid.moments(1.0);
        let t = 2.0 * PI / n as f64;
        let area = n as f64 * r * r * t.sin() / 2.0;
        let j = area * r * r * (2.0 + t.cos()) / 6.0;
        assert!((m.m - area * l).abs() < 1e-14, "n = {n}");
        assert!((m.inertia[(2, 2)] - j * l).abs() < 1e-14, "n = {n}");
        // about x: J/2 per unit length (n ≥ 3 regular polygon is isotropic) + A l³/12
        assert!((m.inertia[(0, 0)] - (j / 2.0 * l + area * l.powi(3) / 12.0)).abs() < 1e-14, "n = {n}");
        assert!(m.h.norm() < 1e-15);
    }
}

#[test]
fn fine_tessellation_converges_to_closed_form() {
    let cyl = Cylinder::new(0.3, 0.8)
        .unwrap()
        .with_pose(Isometry3::new(Vector3::new(1.0, 0.0, 0.5), Vector3::new(0.3, 0.2, 0.1)))
        .unwrap();
    let exact = cyl.moments(1.0);
    let mut last = f64::INFINITY;
    for n in [16usize, 64, 256, 1024] {
        let d = Solid::new(&cyl.mesh(n)).unwrap().moments(1.0).relative_difference(&exact);
        // inscribed polygon: error ≈ (2π/n)²/6
        assert!(d < 0.5 * (2.0 * PI / n as f64).powi(2), "n = {n}: {d:e}");
        assert!(d < last);
        last = d;
    }
    assert!(last < 1e-5);
}
