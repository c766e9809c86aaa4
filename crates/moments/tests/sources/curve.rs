use faultline_moments::{Curve, MomentsError, Polynomial, Quadrature, Source};
use nalgebra::{Point3, Vector3};

use crate::common::{assert_close, qmc_segments};

#[test]
fn segment_closed_form() {
    // rod of length L from the origin along x: I_yy = I_zz = L³/3, centroid L/2
    let c = Curve::segment(Point3::origin(), Point3::new(2.0, 0.0, 0.0)).unwrap();
    let m = c.moments(1.5);
    assert!((m.m - 3.0).abs() < 1e-15);
    assert!((m.h.x - 3.0).abs() < 1e-15);
    assert!((m.inertia[(1, 1)] - 1.5 * 8.0 / 3.0).abs() < 1e-14 && m.inertia[(0, 0)].abs() < 1e-15);
    assert!((m.inertia_centroid().unwrap()[(2, 2)] - 3.0 * 4.0 / 12.0).abs() < 1e-14);
}

#[test]
fn polyline_matches_qmc_and_varying_density() {
    let pts = [
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(0.5, 0.2, 0.1),
        Point3::new(0.3, 0.9, -0.2),
        Point3::new(1.0, 1.0, 1.0),
    ];
    let c = Curve::polyline(&pts).unwrap();
    let segs: Vec<[Vector3<f64>; 2]> = pts.windows(2).map(|w| [w[0].coords, w[1].coords]).collect();
    assert_close(&c.moments(1.0), &qmc_segments(&segs, |_| 1.0, 20_000), 1e-7);
    let rho = |r: &Point3<f64>| 1.0 / (1.0 + r.coords.norm_squared());
    let m = c.moments_with(&rho, Quadrature::new(9, 2)).unwrap();
    assert_close(&m, &qmc_segments(&segs, |r| 1.0 / (1.0 + r.norm_squared()), 20_000), 1e-7);
    // polynomial: exact
    let p = Polynomial::new(vec![(1.0, [3, 0, 0])]);
    let e = Curve::segment(Point3::origin(), Point3::new(1.0, 0.0, 0.0))
        .unwrap()
        .moments_with(&p, Quadrature::for_density(&p))
        .unwrap();
    assert!((e.m - 0.25).abs() < 1e-15 && (e.h.x - 0.2).abs() < 1e-15);
}

#[test]
fn bad_points_and_density() {
    assert!(matches!(
        Curve::segment(Point3::origin(), Point3::new(f64::NAN, 0.0, 0.0)),
        Err(faultline_moments::MomentsError::InvalidShape {
            shape: "curve",
            problem: faultline_moments::ShapeProblem::PointNotFinite { .. }
        })
    ));
    assert_eq!(Curve::polyline(&[Point3::origin()]).unwrap().moments(1.0).m, 0.0);
    let c = Curve::segment(Point3::origin(), Point3::new(1.0, 0.0, 0.0)).unwrap();
    let nan = |_: &Point3<f64>| f64::NAN;
    assert!(matches!(c.moments_with(&nan, Quadrature::default()), Err(MomentsError::NonFinite { .. })));
}
