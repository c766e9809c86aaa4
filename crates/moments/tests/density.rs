//! Tests of `src/density.rs`.

use faultline_moments::{Density, Polynomial};
use nalgebra::{Point3, Vector3};

#[test]
fn polynomial_value_and_degree() {
    let p = Polynomial::new(vec![(2.0, [1, 2, 3]), (-1.0, [0, 0, 0])]);
    assert_eq!(p.value(&Point3::new(2.0, 3.0, 1.0)), 2.0 * 2.0 * 9.0 - 1.0);
    assert_eq!(p.degree(), Some(6));
    assert_eq!(Polynomial::default().degree(), Some(0));
    assert_eq!(Polynomial::default().value(&Point3::origin()), 0.0);
    let a = Polynomial::affine(1.0, Vector3::new(1.0, 2.0, 3.0));
    assert_eq!(a.value(&Point3::new(1.0, 1.0, 1.0)), 7.0);
    assert_eq!(a.degree(), Some(1));
}

#[test]
fn closures_are_general_densities() {
    let f = |r: &Point3<f64>| r.x.exp();
    assert_eq!(f.degree(), None);
    assert_eq!(Density::value(&f, &Point3::origin()), 1.0);
    // huge exponents do not panic
    let p = Polynomial::new(vec![(1.0, [u32::MAX, u32::MAX, 0])]);
    let _ = p.value(&Point3::new(0.5, 2.0, 0.0));
    assert_eq!(p.degree(), Some(u32::MAX));
}
