use faultline_moments::{Cuboid, Polynomial, Quadrature, Source, Surface, TriangleMesh};
use nalgebra::{Point3, Vector3};

use crate::common::{assert_close, qmc_triangles};

fn tri() -> [Vector3<f64>; 3] {
    [Vector3::new(0.1, 0.2, 0.3), Vector3::new(0.9, -0.1, 0.2), Vector3::new(0.3, 0.7, -0.4)]
}

fn surface_of(t: &[[Vector3<f64>; 3]]) -> Surface {
    let v = t.iter().flatten().map(|p| Point3::from(*p)).collect();
    let idx = (0..t.len()).map(|i| [3 * i, 3 * i + 1, 3 * i + 2]).collect();
    Surface::new(TriangleMesh::new(v, idx).unwrap())
}

#[test]
fn triangle_closed_form() {
    // right triangle (0,0,0), (1,0,0), (0,1,0): A = 1/2, ∫x = 1/6, ∫x² = 1/12, ∫xy = 1/24
    let s = surface_of(&[[Vector3::zeros(), Vector3::x(), Vector3::y()]]);
    let m = s.moments(1.0);
    assert!((m.m - 0.5).abs() < 1e-15);
    assert!((m.h - Vector3::new(1.0 / 6.0, 1.0 / 6.0, 0.0)).norm() < 1e-15);
    let c = m.second_moment();
    assert!((c[(0, 0)] - 1.0 / 12.0).abs() < 1e-15 && (c[(0, 1)] - 1.0 / 24.0).abs() < 1e-15);
}

#[test]
fn triangle_matches_qmc_constant_and_varying() {
    let t = [tri()];
    let s = surface_of(&t);
    assert_close(&s.moments(2.0), &qmc_triangles(&t, |_| 2.0, 200_000), 1e-3);
    let rho = |r: &Point3<f64>| (r.x + 2.0 * r.y).exp();
    let m = s.moments_with(&rho, Quadrature::new(9, 1)).unwrap();
    assert_close(&m, &qmc_triangles(&t, |r| (r.x + 2.0 * r.y).exp(), 200_000), 1e-3);
}

#[test]
fn box_surface_closed_form() {
    // surface of the unit cube: area 6, I_zz = ∫(x²+y²) dA = 2·(1/6)... computed per face
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let m = Surface::new(cube).moments(1.0);
    assert!((m.m - 6.0).abs() < 1e-14);
    // faces ⊥ z (2): ∫(x²+y²) = 1/6 each; faces ⊥ x (2): ∫(1/4 + y²) = 1/4 + 1/12; same ⊥ y
    let izz = 2.0 / 6.0 + 4.0 * (0.25 + 1.0 / 12.0);
    assert!((m.inertia[(2, 2)] - izz).abs() < 1e-14);
    let p = Polynomial::constant(1.0);
    let q = Surface::new(Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh())
        .moments_with(&p, Quadrature::for_density(&p))
        .unwrap();
    assert_close(&q, &m, 1e-14);
}
