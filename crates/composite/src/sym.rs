//! The backward passes' working form of a set of moments: mass, first moment and the six
//! distinct entries of a symmetric inertia, with the rotations and parallel-axis shifts the
//! passes apply to it.

use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

use crate::links::SplitMoments;

/// Mass, first moment and a symmetric inertia as its six distinct entries (world axes):
/// the outboard pass's working form.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sym {
    pub(crate) mass: f64,
    pub(crate) h: Vector3<f64>,
    /// xx, yy, zz, xy, xz, yz.
    pub(crate) i: [f64; 6],
}

impl Sym {
    pub(crate) const ZERO: Sym = Sym { mass: 0.0, h: Vector3::new(0.0, 0.0, 0.0), i: [0.0; 6] };

    /// A link's moments in its own frame, about that frame's origin.
    #[inline(always)]
    pub(crate) fn of_moments(m: &Moments) -> Sym {
        Sym { mass: m.m, h: m.h, i: upper_triangle(&m.inertia) }
    }

    /// A link's moments (in its frame, of world rotation `r`) in world axes about the
    /// frame's origin: h → R h and I → R I Rᵀ, each of its six entries once.
    #[inline(always)]
    pub(crate) fn of_link(r: &Matrix3<f64>, m: &Moments) -> Sym {
        Sym::rotated(r, m.m, &m.h, &m.inertia)
    }

    /// A link's split moments (link frame, of world rotation `r`) in world axes about the
    /// frame's origin: h → R h (as [`Sym::rotated`] sums it) and
    /// I → λE + (Ra)(Ra)ᵀ + (Rb)(Rb)ᵀ.
    #[inline(always)]
    pub(crate) fn of_split(r: &Matrix3<f64>, s: &SplitMoments) -> Sym {
        let turn = |v: &Vector3<f64>| {
            let row = |b: usize| r[(b, 0)] * v.x + r[(b, 1)] * v.y + r[(b, 2)] * v.z;
            [row(0), row(1), row(2)]
        };
        let (a, b, h) = (turn(&s.a), turn(&s.b), turn(&s.first_moment));
        let e = |x: usize, y: usize| a[x] * a[y] + b[x] * b[y];
        let l = s.floor;
        Sym {
            mass: s.mass,
            h: Vector3::new(h[0], h[1], h[2]),
            i: [l + e(0, 0), l + e(1, 1), l + e(2, 2), e(0, 1), e(0, 2), e(1, 2)],
        }
    }

    /// Mass `mass`, first moment `h` and inertia `i` (about a point, in some axes) in the
    /// axes turned by `r`: h → R h and I → R I Rᵀ, each of its six entries once.
    #[inline(always)]
    pub(crate) fn rotated(r: &Matrix3<f64>, mass: f64, h: &Vector3<f64>, i: &Matrix3<f64>) -> Sym {
        // row b of R, and of A = R I (each entry summed over k = 0, 1, 2 in order, as
        // nalgebra's product); (R I Rᵀ)_bc = A_b · R_c
        let rr = |b: usize| [r[(b, 0)], r[(b, 1)], r[(b, 2)]];
        let (r0, r1, r2) = (rr(0), rr(1), rr(2));
        let ai = |x: &[f64; 3]| {
            let col = |c: usize| x[0] * i[(0, c)] + x[1] * i[(1, c)] + x[2] * i[(2, c)];
            [col(0), col(1), col(2)]
        };
        let (a0, a1, a2) = (ai(&r0), ai(&r1), ai(&r2));
        let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let rh = |x: &[f64; 3]| x[0] * h.x + x[1] * h.y + x[2] * h.z;
        Sym {
            mass,
            h: Vector3::new(rh(&r0), rh(&r1), rh(&r2)),
            i: [dot(&a0, &r0), dot(&a1, &r1), dot(&a2, &r2), dot(&a0, &r1), dot(&a0, &r2), dot(&a1, &r2)],
        }
    }

    /// The second moment about the line through the reference point along unit `z`:
    /// z·(I z) in `Outboard::about_axis`'s order, so the values alone equal those a
    /// gradient call returns for the same pass, bit for bit.
    #[inline(always)]
    pub(crate) fn about_axis(&self, z: &Vector3<f64>) -> f64 {
        z.dot(&(self.inertia() * z))
    }

    /// The inertia as a full symmetric 3×3 matrix.
    #[inline(always)]
    pub(crate) fn inertia(&self) -> Matrix3<f64> {
        let [xx, yy, zz, xy, xz, yz] = self.i;
        Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }

    /// The same set seen from a point `d` = a − b away (reference moved from a to b):
    /// I += (2 d·h + m|d|²)E − d hᵀ − h dᵀ − m d dᵀ, h += m d — `Outboard::shifted`.
    /// With g = h + (m/2) d the inertia's change is 2(d·g)E − d gᵀ − g dᵀ, fewer flops than the
    /// four products written out.
    #[inline(always)]
    pub(crate) fn shift(&mut self, d: &Vector3<f64>) {
        let (m, h) = (self.mass, self.h);
        let g = h + d * (0.5 * m);
        let s = 2.0 * d.dot(&g);
        // d_a g_b + g_a d_b, subtracted (−x − y rounds as −(x + y): no negations)
        let off = |a: usize, b: usize| d[a] * g[b] + g[a] * d[b];
        let diagonal = |a: usize| 2.0 * (d[a] * g[a]);
        self.i[0] += s - diagonal(0);
        self.i[1] += s - diagonal(1);
        self.i[2] += s - diagonal(2);
        self.i[3] -= off(0, 1);
        self.i[4] -= off(0, 2);
        self.i[5] -= off(1, 2);
        self.h += d * m;
    }

    #[inline(always)]
    pub(crate) fn add(&mut self, o: &Sym) {
        self.mass += o.mass;
        self.h += o.h;
        for (a, b) in self.i.iter_mut().zip(&o.i) {
            *a += b;
        }
    }
}

/// The six entries xx, yy, zz, xy, xz, yz of a symmetric matrix's upper triangle.
#[inline(always)]
pub(crate) fn upper_triangle(i: &Matrix3<f64>) -> [f64; 6] {
    [i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]]
}
