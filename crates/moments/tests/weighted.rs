//! Tests of `src/weighted.rs`: the decomposition (5) reduced once by (8)-(10) and combined
//! by (11)-(13) equals reducing the combined weighting directly.

use faultline_moments::strategies::isometry;
use faultline_moments::{
    Cuboid, Density, Moments, MomentsError, Polynomial, Quadrature, Solid, Source, TriangleMesh,
    WeightedMoments,
};
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

mod common;
use common::{assert_close, voxel_mesh, L_CELLS};

fn l_solid() -> Solid {
    let (v, t) = voxel_mesh(&L_CELLS, 0.06);
    Solid::new(&TriangleMesh::new(v, t).unwrap()).unwrap()
}

fn densities() -> Vec<Polynomial> {
    vec![
        Polynomial::constant(1.0),
        Polynomial::affine(0.0, Vector3::new(0.0, 0.0, 10.0)),
        Polynomial::new(vec![(100.0, [2, 0, 0]), (-50.0, [0, 1, 1])]),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// at(ρ″(t)) = reduce(Σ ρ″ᵢ(t) ρ′ᵢ) for random factors, with no re-integration.
    #[test]
    fn online_sum_equals_direct_reduction(f in prop::collection::vec(-2.0..2.0f64, 3), pose in isometry()) {
        let solid = l_solid();
        let d = densities();
        let refs: Vec<&dyn Density> = d.iter().map(|p| p as &dyn Density).collect();
        let w = WeightedMoments::reduce(&solid, &refs, None).unwrap();
        let online = w.at(&f).unwrap();
        let combined = Polynomial::new(
            d.iter().zip(&f).flat_map(|(p, fi)| p.terms.iter().map(move |(c, e)| (c * fi, *e))).collect(),
        );
        let direct = solid.moments_with(&combined, Quadrature::for_density(&combined)).unwrap();
        assert_close(&online, &direct, 1e-12);
        // frames: transforming the terms then combining = combining then transforming
        assert_close(&w.transformed(&pose).at(&f).unwrap(), &online.transformed(&pose), 1e-11);
    }
}

#[test]
fn closure_terms_and_constant_term() {
    let b = Cuboid::new(Vector3::new(0.2, 0.3, 0.4)).unwrap();
    let one = |_: &Point3<f64>| 1.0;
    let w = WeightedMoments::reduce(&b, &[&one as &dyn Density], Some(Quadrature::new(3, 0))).unwrap();
    assert_close(&w.at(&[2.5]).unwrap(), &b.moments(2.5), 1e-13);
}

#[test]
fn wrong_factors_are_errors() {
    let w = WeightedMoments::new(vec![Moments::point(1.0, Vector3::x()); 2]);
    assert!(matches!(w.at(&[1.0]), Err(MomentsError::WrongLength { expected: 2, got: 1, .. })));
    assert!(matches!(w.at(&[1.0, f64::NAN]), Err(MomentsError::NonFinite { .. })));
    assert_eq!(WeightedMoments::default().at(&[]).unwrap(), Moments::zero());
}
