//! Tests of `src/quadrature.rs`: exactness of the Grundmann–Möller rules on monomials,
//! refinement, and convergence for a non-polynomial weighting with its measured error.

use faultline_moments::{
    Cuboid, Curve, Moments, Polynomial, Quadrature, Solid, Source, Surface, TriangleMesh,
};
use nalgebra::{Matrix3, Point3, Vector3};

fn fact(n: u32) -> f64 {
    (1..=n).fold(1.0, |a, b| a * b as f64)
}

fn unit_tet() -> Solid {
    let v = vec![
        Point3::origin(),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(0.0, 1.0, 0.0),
        Point3::new(0.0, 0.0, 1.0),
    ];
    Solid::new(&TriangleMesh::new(v, vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]).unwrap()).unwrap()
}

/// ∫ over the unit simplex of x^a y^b z^c = a! b! c! / (a+b+c+n)! (Dirichlet), for n = 1, 2, 3
/// (segment [0, e₁], triangle (0, e₁, e₂), tetrahedron (0, e₁, e₂, e₃)), for every monomial up
/// to each rule's degree.
#[test]
fn rules_are_exact_to_their_degree() {
    let tet = unit_tet();
    let tri = Surface::new(
        TriangleMesh::new(
            vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
            vec![[0, 1, 2]],
        )
        .unwrap(),
    );
    let seg = Curve::segment(Point3::origin(), Point3::new(1.0, 0.0, 0.0)).unwrap();
    for degree in [1u32, 3, 5, 7, 9, 13, 21] {
        let q = Quadrature::new(degree, 0);
        // relative to the integral for the low rules; the high rules' negative weights cost
        // digits, so for them the error is bounded relative to ∫|f| ≤ the measure (≤ 1)
        let ok = |m: f64, exact: f64| {
            if degree <= 9 {
                (m - exact).abs() <= 1e-12 * exact
            } else {
                (m - exact).abs() <= 1e-12
            }
        };
        for a in 0..=degree {
            for b in 0..=(degree - a) {
                for c in 0..=(degree - a - b) {
                    let p = Polynomial::new(vec![(1.0, [a, b, c])]);
                    let m = tet.moments_with(&p, q).unwrap().m;
                    let exact = fact(a) * fact(b) * fact(c) / fact(a + b + c + 3);
                    assert!(ok(m, exact), "tet deg {degree} x^{a} y^{b} z^{c}: {m} vs {exact}");
                    if c == 0 {
                        let m = tri.moments_with(&p, q).unwrap().m;
                        let exact = fact(a) * fact(b) / fact(a + b + 2);
                        assert!(ok(m, exact), "tri deg {degree} x^{a} y^{b}");
                    }
                    if b == 0 && c == 0 {
                        let m = seg.moments_with(&p, q).unwrap().m;
                        assert!(ok(m, 1.0 / (a as f64 + 1.0)), "seg deg {degree} x^{a}");
                    }
                }
            }
        }
    }
}

#[test]
fn refinement_keeps_polynomials_exact() {
    let tet = unit_tet();
    let p = Polynomial::new(vec![(1.0, [1, 2, 0]), (0.5, [0, 0, 2])]);
    let base = tet.moments_with(&p, Quadrature::for_density(&p)).unwrap();
    for splits in 1..=3 {
        let r = tet.moments_with(&p, Quadrature::new(p_degree(&p) + 2, splits)).unwrap();
        assert!(r.relative_difference(&base) < 1e-13, "splits {splits}");
    }
}

fn p_degree(p: &Polynomial) -> u32 {
    faultline_moments::Density::degree(p).unwrap_or(0)
}

/// ∫ t^k e^{ct} over [-a/2, a/2] for k = 0, 1, 2.
fn exp_moments(c: f64, a: f64) -> [f64; 3] {
    let f = |t: f64| {
        let e = (c * t).exp();
        [e / c, e * (t / c - 1.0 / (c * c)), e * (t * t / c - 2.0 * t / (c * c) + 2.0 / c.powi(3))]
    };
    let (hi, lo) = (f(a / 2.0), f(-a / 2.0));
    [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
}

/// The exact moments of the centred box `size` under ρ′ = exp(g·r) (separable).
fn exact_exp_box(size: Vector3<f64>, g: Vector3<f64>) -> Moments {
    let e: Vec<[f64; 3]> = (0..3).map(|k| exp_moments(g[k], size[k])).collect();
    let mono = |p: [usize; 3]| e[0][p[0]] * e[1][p[1]] * e[2][p[2]];
    let m = mono([0, 0, 0]);
    let h = Vector3::new(mono([1, 0, 0]), mono([0, 1, 0]), mono([0, 0, 1]));
    let mut c = Matrix3::zeros();
    for i in 0..3 {
        for j in 0..3 {
            let mut p = [0usize; 3];
            p[i] += 1;
            p[j] += 1;
            c[(i, j)] = mono(p);
        }
    }
    Moments::from_second_moment(m, h, c)
}

/// Convergence for ρ′ = exp(2x + y − 3z) on a 0.5 × 0.4 × 0.3 m box (12 fan tetrahedra):
/// the error falls with the degree (p-convergence) and as h^(degree+1) under refinement
/// (h-convergence). Prints the measured errors.
#[test]
fn converges_for_a_smooth_weighting() {
    let size = Vector3::new(0.5, 0.4, 0.3);
    let g = Vector3::new(2.0, 1.0, -3.0);
    let exact = exact_exp_box(size, g);
    let cube = Cuboid::new(size).unwrap();
    let rho = move |r: &Point3<f64>| g.dot(&r.coords).exp();
    let mut last = f64::INFINITY;
    for degree in [1u32, 3, 5, 7, 9, 11] {
        let e = cube.moments_with(&rho, Quadrature::new(degree, 0)).unwrap().relative_difference(&exact);
        println!("degree {degree:2}, splits 0: relative error {e:.3e}");
        assert!(e < last || e < 1e-14, "degree {degree}: {e:e} !< {last:e}");
        last = e;
    }
    assert!(last < 1e-12);
    let mut last = f64::INFINITY;
    for splits in 0..=3u32 {
        let e = cube.moments_with(&rho, Quadrature::new(3, splits)).unwrap().relative_difference(&exact);
        println!("degree  3, splits {splits}: relative error {e:.3e}");
        if splits > 0 {
            // order 4 (h^(3+1)): each halving divides the error by ≈ 16
            assert!(e < last / 8.0, "splits {splits}: {e:e} vs {last:e}");
        }
        last = e;
    }
    // the default rule (degree 7)
    let e = cube.moments_with(&rho, Quadrature::default()).unwrap().relative_difference(&exact);
    println!("default (degree 7, splits 0): relative error {e:.3e}");
    assert!(e < 2e-7);
}

#[test]
fn degree_and_splits_are_clamped() {
    let q = Quadrature::new(100, 100);
    assert_eq!(
        (q.degree, q.splits),
        (faultline_moments::quadrature::MAX_DEGREE, faultline_moments::quadrature::MAX_SPLITS)
    );
    assert_eq!(Quadrature::new(0, 0).degree, 1);
    // a polynomial above the maximum degree falls back to the default rule
    let p = Polynomial::new(vec![(1.0, [30, 0, 0])]);
    assert_eq!(Quadrature::for_density(&p), Quadrature::default());
}
