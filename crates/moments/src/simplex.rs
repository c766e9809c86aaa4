//! Exact moments of simplices (segments, triangles, tetrahedra) under a constant weighting,
//! and the accumulator the sources sum into. Crate-internal.

use nalgebra::{Matrix3, Vector3};

use crate::moments::Moments;

/// Running sums of m, h and C = ∫ρ r rᵀ about a reference point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Accum {
    pub m: f64,
    pub h: Vector3<f64>,
    pub c: Matrix3<f64>,
}

impl Accum {
    pub fn new() -> Self {
        Accum { m: 0.0, h: Vector3::zeros(), c: Matrix3::zeros() }
    }

    /// Adds ∫_S ρ{1, r, r rᵀ} for a simplex S of `verts` (relative to the reference) with
    /// signed `measure` and constant ρ = `rho`, exactly:
    /// ∫ r = V s/(n+1), ∫ r rᵀ = V/((n+1)(n+2)) (Σ vᵢvᵢᵀ + s sᵀ), s = Σ vᵢ.
    pub fn add_simplex(&mut self, verts: &[Vector3<f64>], measure: f64, rho: f64) {
        let k = verts.len() as f64;
        let s: Vector3<f64> = verts.iter().sum();
        let mut c = s * s.transpose();
        for v in verts {
            c += v * v.transpose();
        }
        let w = measure * rho;
        self.m += w;
        self.h += s * (w / k);
        self.c += c * (w / (k * (k + 1.0)));
    }

    /// Adds a weight `w` at the point `p` (relative to the reference).
    pub fn add_point(&mut self, w: f64, p: &Vector3<f64>) {
        self.m += w;
        self.h += p * w;
        self.c += p * p.transpose() * w;
    }

    /// The moments in the frame whose origin the reference point `origin` is offset from
    /// (r = origin + relative r).
    pub fn into_moments(self, origin: &Vector3<f64>) -> Moments {
        let rel = Moments::from_second_moment(self.m, self.h, (self.c + self.c.transpose()) * 0.5);
        if origin.iter().all(|v| *v == 0.0) {
            rel
        } else {
            rel.shifted(&-origin)
        }
    }
}

/// Length of a segment.
pub(crate) fn length(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (b - a).norm()
}

/// Area of a triangle.
pub(crate) fn area(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    0.5 * (b - a).cross(&(c - a)).norm()
}

/// Signed volume of the tetrahedron (0, a, b, c): a·(b×c)/6.
pub(crate) fn signed_volume(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    a.dot(&b.cross(c)) / 6.0
}
