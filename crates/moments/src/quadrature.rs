//! [`Quadrature`]: how a spatially varying ρ′(r) is integrated over the simplices
//! (segments, triangles, tetrahedra) of an object — a Grundmann–Möller rule of a stated
//! odd polynomial degree, optionally on a uniformly refined simplex.

use nalgebra::{Point3, Vector3};

use crate::density::Density;
use crate::error::{MomentsError, Result};
use crate::simplex::Accum;

/// Highest polynomial degree accepted (higher requests are clamped: the rule's negative
/// weights grow and cancellation takes over beyond it).
pub const MAX_DEGREE: u32 = 21;
/// Most refinement levels accepted (each level splits a tetrahedron into 8).
pub const MAX_SPLITS: u32 = 5;

/// A quadrature over simplices: a Grundmann–Möller rule exact for polynomials of total
/// degree `degree` in r (rounded up to odd) on each of the `2^(n·splits)` congruent pieces
/// of an n-simplex (n = 1, 2, 3). The integrand is ρ′(r)·{1, r, r rᵀ}, so a polynomial ρ′ of
/// degree p is integrated exactly when `degree ≥ p + 2`; for a smooth ρ′ the error falls as
/// `h^(degree+1)` with the piece size h.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quadrature {
    /// Polynomial degree of exactness (1..=21; even values round up).
    pub degree: u32,
    /// Uniform refinement levels (0..=5).
    pub splits: u32,
}

impl Default for Quadrature {
    /// Degree 7, no refinement.
    fn default() -> Self {
        Quadrature { degree: 7, splits: 0 }
    }
}

impl Quadrature {
    /// A rule exact to `degree` on each piece of `splits` uniform refinements (both clamped
    /// to [`MAX_DEGREE`] and [`MAX_SPLITS`]).
    ///
    /// ```
    /// let q = faultline_moments::Quadrature::new(5, 1);
    /// assert_eq!((q.degree, q.splits), (5, 1));
    /// ```
    pub fn new(degree: u32, splits: u32) -> Self {
        Quadrature { degree: degree.clamp(1, MAX_DEGREE), splits: splits.min(MAX_SPLITS) }
    }

    /// The rule for `density`: exact (degree p + 2, no refinement) when it is a polynomial
    /// of degree p ≤ 19, else the default (degree 7, no refinement).
    ///
    /// ```
    /// use faultline_moments::{Polynomial, Quadrature};
    /// let q = Quadrature::for_density(&Polynomial::constant(1.0));
    /// assert_eq!(q.degree, 2);
    /// ```
    pub fn for_density(density: &dyn Density) -> Self {
        match density.degree() {
            Some(p) if p + 2 <= MAX_DEGREE => Quadrature::new(p + 2, 0),
            _ => Quadrature::default(),
        }
    }

    /// The Grundmann–Möller rule of this degree on the n-simplex: (weight, barycentric
    /// coordinates), weights summing to 1.
    pub(crate) fn rule(&self, n: usize) -> Vec<(f64, Vec<f64>)> {
        grundmann_moeller(n, (self.degree.clamp(1, MAX_DEGREE) as usize).saturating_sub(1).div_ceil(2))
    }
}

/// Grundmann & Möller (1978): the degree 2s+1 rule on the n-simplex, normalised to
/// measure 1.
fn grundmann_moeller(n: usize, s: usize) -> Vec<(f64, Vec<f64>)> {
    let d = 2 * s + 1;
    let fact = |k: usize| (1..=k).fold(1.0_f64, |a, b| a * b as f64);
    let mut out = Vec::new();
    for i in 0..=s {
        let denom = (d + n - 2 * i) as f64;
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        let w =
            sign * 2f64.powi(-2 * s as i32) * denom.powi(d as i32) / (fact(i) * fact(d + n - i)) * fact(n);
        let mut beta = vec![0usize; n + 1];
        compositions(s - i, 0, &mut beta, &mut |b| {
            out.push((w, b.iter().map(|&bj| (2 * bj + 1) as f64 / denom).collect()));
        });
    }
    out
}

/// Calls `f` with every (len)-tuple of non-negative integers summing to `k`.
fn compositions(k: usize, at: usize, beta: &mut Vec<usize>, f: &mut dyn FnMut(&[usize])) {
    let len = beta.len();
    if at + 1 == len {
        beta[at] = k;
        f(beta);
        return;
    }
    for j in 0..=k {
        beta[at] = j;
        compositions(k - j, at + 1, beta, f);
    }
}

/// Integrates ρ′{1, r, r rᵀ} over a simplex (`verts` relative to `origin`, signed
/// `measure`) into `acc`, refining `splits` times.
pub(crate) fn integrate_simplex(
    acc: &mut Accum,
    verts: &[Vector3<f64>],
    measure: f64,
    rule: &[(f64, Vec<f64>)],
    splits: u32,
    density: &dyn Density,
    origin: &Vector3<f64>,
) -> Result<()> {
    if splits == 0 {
        for (w, bary) in rule {
            let x: Vector3<f64> = verts.iter().zip(bary).map(|(v, b)| v * *b).sum();
            let rho = density.value(&Point3::from(x + origin));
            if !rho.is_finite() {
                return Err(MomentsError::NonFinite {
                    what: "density",
                    at: Some((x + origin).into()),
                    value: rho,
                });
            }
            acc.add_point(w * measure * rho, &x);
        }
        return Ok(());
    }
    let children = refine(verts);
    let child_measure = measure / children.len() as f64;
    for child in &children {
        integrate_simplex(acc, child, child_measure, rule, splits - 1, density, origin)?;
    }
    Ok(())
}

/// Uniform refinement into congruent-measure pieces: a segment into 2, a triangle into 4,
/// a tetrahedron into 8 (4 corners and the inner octahedron cut along one diagonal).
pub(crate) fn refine(v: &[Vector3<f64>]) -> Vec<Vec<Vector3<f64>>> {
    let mid = |a: usize, b: usize| (v[a] + v[b]) * 0.5;
    match v.len() {
        2 => {
            let m = mid(0, 1);
            vec![vec![v[0], m], vec![m, v[1]]]
        }
        3 => {
            let (m01, m12, m02) = (mid(0, 1), mid(1, 2), mid(0, 2));
            vec![vec![v[0], m01, m02], vec![m01, v[1], m12], vec![m02, m12, v[2]], vec![m01, m12, m02]]
        }
        4 => {
            let (m01, m02, m03, m12, m13, m23) =
                (mid(0, 1), mid(0, 2), mid(0, 3), mid(1, 2), mid(1, 3), mid(2, 3));
            vec![
                vec![v[0], m01, m02, m03],
                vec![m01, v[1], m12, m13],
                vec![m02, m12, v[2], m23],
                vec![m03, m13, m23, v[3]],
                vec![m02, m13, m01, m03],
                vec![m02, m13, m03, m23],
                vec![m02, m13, m23, m12],
                vec![m02, m13, m12, m01],
            ]
        }
        _ => vec![v.to_vec()],
    }
}
