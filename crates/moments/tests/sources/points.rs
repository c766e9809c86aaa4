use faultline_moments::{MomentsError, Points, Quadrature, Source};
use nalgebra::{Point3, Vector3};

#[test]
fn points_closed_form() {
    let p =
        Points::new(vec![Point3::new(1.0, 2.0, 3.0), Point3::new(-1.0, 0.0, 0.0)], vec![2.0, 1.0]).unwrap();
    let m = p.moments(0.5);
    assert_eq!(m.m, 1.5);
    assert_eq!(m.h, Vector3::new(0.5, 2.0, 3.0));
    // I_xx = Σ w ρ (y² + z²) = 1·13 + 0
    assert!((m.inertia[(0, 0)] - 13.0).abs() < 1e-15);
    assert!((m.inertia[(0, 1)] - (-2.0)).abs() < 1e-15);
    let d = |r: &Point3<f64>| r.x.abs();
    let v = p.moments_with(&d, Quadrature::default()).unwrap();
    assert_eq!(v.m, 3.0);
}

#[test]
fn mismatched_or_bad_weights() {
    assert!(matches!(Points::new(vec![Point3::origin()], vec![]), Err(MomentsError::WrongLength { .. })));
    assert!(matches!(
        Points::new(vec![Point3::origin()], vec![f64::NAN]),
        Err(MomentsError::NonFinite { what: "point weight", at: None, .. })
    ));
    assert!(matches!(
        Points::new(vec![Point3::new(f64::INFINITY, 0.0, 0.0)], vec![1.0]),
        Err(MomentsError::InvalidShape {
            shape: "points",
            problem: faultline_moments::ShapeProblem::PointNotFinite { .. }
        })
    ));
}
