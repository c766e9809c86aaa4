use faultline_moments::{Cuboid, Polynomial, Quadrature, Solid, Source};
use nalgebra::{Isometry3, Matrix3, Vector3};

use crate::common::{assert_close, qmc_solid};

fn pose() -> Isometry3<f64> {
    Isometry3::new(Vector3::new(0.3, -0.2, 0.5), Vector3::new(0.4, -0.7, 0.2))
}

#[test]
fn closed_form_centred() {
    let b = Cuboid::new(Vector3::new(1.0, 2.0, 3.0)).unwrap();
    let m = b.moments(2.0);
    assert_eq!(m.m, 12.0);
    assert_eq!(m.h, Vector3::zeros());
    let expect = Matrix3::from_diagonal(&Vector3::new(13.0, 10.0, 5.0)); // m/12 (b²+c², a²+c², a²+b²)
    assert!((m.inertia - expect).norm() < 1e-13);
}

#[test]
fn posed_box_matches_qmc() {
    let b = Cuboid::new(Vector3::new(0.4, 0.2, 0.3)).unwrap().with_pose(pose()).unwrap();
    let inv = pose().inverse();
    let inside = |r: &Vector3<f64>| {
        let l = inv * nalgebra::Point3::from(*r);
        l.x.abs() <= 0.2 && l.y.abs() <= 0.1 && l.z.abs() <= 0.15
    };
    let q = qmc_solid(
        inside,
        |_| 1.5,
        Vector3::repeat(-0.4) + pose().translation.vector,
        Vector3::repeat(0.4) + pose().translation.vector,
        400_000,
    );
    assert_close(&b.moments(1.5), &q, 2e-3);
}

#[test]
fn mesh_of_box_equals_closed_form() {
    let b = Cuboid::new(Vector3::new(0.4, 0.2, 0.3)).unwrap().with_pose(pose()).unwrap();
    let solid = Solid::new(&b.mesh()).unwrap();
    assert_close(&solid.moments(3.0), &b.moments(3.0), 1e-13);
}

#[test]
fn varying_density_on_box_is_exact_for_polynomials() {
    // ρ′ = x² on [-a/2, a/2] × [-b/2, b/2] × [-c/2, c/2]: m = a³bc/12
    let (a, b, c) = (0.4, 0.2, 0.3);
    let bx = Cuboid::new(Vector3::new(a, b, c)).unwrap();
    let rho = Polynomial::new(vec![(1.0, [2, 0, 0])]);
    let m = bx.moments_with(&rho, Quadrature::for_density(&rho)).unwrap();
    assert!((m.m - a * a * a * b * c / 12.0).abs() < 1e-15);
    // I_xx = ∫x²(y²+z²) = (a³/12)(b³c + bc³)/12
    let ixx = a.powi(3) / 12.0 * (b.powi(3) * c + b * c.powi(3)) / 12.0;
    assert!((m.inertia[(0, 0)] - ixx).abs() < 1e-15);
}

#[test]
fn invalid_sizes_are_errors() {
    for s in [Vector3::new(0.0, 1.0, 1.0), Vector3::new(-1.0, 1.0, 1.0), Vector3::new(f64::NAN, 1.0, 1.0)] {
        assert!(matches!(
            Cuboid::new(s),
            Err(faultline_moments::MomentsError::InvalidShape {
                shape: "box",
                problem: faultline_moments::ShapeProblem::NotPositive { parameter: "size.x", .. }
            })
        ));
    }
    let b = Cuboid::new(Vector3::repeat(1.0)).unwrap();
    assert!(matches!(
        b.with_pose(Isometry3::translation(f64::NAN, 0.0, 0.0)),
        Err(faultline_moments::MomentsError::InvalidShape {
            problem: faultline_moments::ShapeProblem::PoseNotFinite,
            ..
        })
    ));
}
