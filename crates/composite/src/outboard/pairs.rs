//! The values-only passes' accumulator, [`PairSym`]: [`Sym`] laid out in pairs of lanes,
//! each 3-vector as its x, y pair and its z, the inertia as its xx, yy pair, its xz, yz
//! pair, zz and xy. Each lane computes exactly the scalar expression `Sym` computes for its
//! entry, in the same order, so the values equal the gradient passes' bit for bit; the
//! layout only changes how the compiler packs two entries into one SSE2 (or NEON)
//! instruction. On the Panda it took δ̂ with frames given from ~156 to ~150 ns
//! (`docs/performance.md`, session 13), with about as many instructions: fewer shuffles.

use nalgebra::{Matrix3, Vector3};

#[cfg(doc)]
use super::Sym;
use super::{Accumulator, Sym as Entries};
use crate::axial::AxialMoments;
use crate::links::SplitMoments;

/// Two lanes, one operation on both.
type Pair = [f64; 2];

#[inline(always)]
fn add(a: Pair, b: Pair) -> Pair {
    [a[0] + b[0], a[1] + b[1]]
}

#[inline(always)]
fn sub(a: Pair, b: Pair) -> Pair {
    [a[0] - b[0], a[1] - b[1]]
}

#[inline(always)]
fn mul(a: Pair, b: Pair) -> Pair {
    [a[0] * b[0], a[1] * b[1]]
}

#[inline(always)]
fn scale(a: Pair, s: f64) -> Pair {
    [a[0] * s, a[1] * s]
}

/// A 3-vector as its x, y pair and its z.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Lanes {
    xy: Pair,
    z: f64,
}

impl Lanes {
    const ZERO: Lanes = Lanes { xy: [0.0; 2], z: 0.0 };

    #[inline(always)]
    fn of(v: &Vector3<f64>) -> Lanes {
        Lanes { xy: [v.x, v.y], z: v.z }
    }

    /// Column `c` of `r`.
    #[inline(always)]
    fn column(r: &Matrix3<f64>, c: usize) -> Lanes {
        Lanes { xy: [r[(0, c)], r[(1, c)]], z: r[(2, c)] }
    }

    /// R v from R's columns `c`: row b is (R_b0 v_x + R_b1 v_y) + R_b2 v_z, as `Sym` sums it.
    #[inline(always)]
    fn turned(c: &[Lanes; 3], v: &Vector3<f64>) -> Lanes {
        Lanes {
            xy: add(add(scale(c[0].xy, v.x), scale(c[1].xy, v.y)), scale(c[2].xy, v.z)),
            z: c[0].z * v.x + c[1].z * v.y + c[2].z * v.z,
        }
    }

    /// self + v s, lane by lane.
    #[inline(always)]
    fn plus_scaled(&self, v: &Lanes, s: f64) -> Lanes {
        Lanes { xy: add(self.xy, scale(v.xy, s)), z: self.z + v.z * s }
    }

    /// The dot product, (x x' + y y') + z z' (nalgebra's order for a `Vector3`).
    #[inline(always)]
    fn dot(&self, o: &Lanes) -> f64 {
        let p = mul(self.xy, o.xy);
        p[0] + p[1] + self.z * o.z
    }
}

/// Mass, first moment and a symmetric inertia in pairs of lanes (world axes, about the
/// pass's current point): [`Sym`] for the passes that write only U_i and ẑ_i·I*_i ẑ_i.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PairSym {
    mass: f64,
    h: Lanes,
    /// xx, yy.
    diagonal: Pair,
    zz: f64,
    xy: f64,
    /// xz, yz.
    z_column: Pair,
}

impl PairSym {
    /// [`Sym::of_split`], lane by lane: a link's split moments (link frame, of world
    /// rotation `r`) in world axes about the frame's origin.
    #[inline(always)]
    pub(super) fn of_split(r: &Matrix3<f64>, s: &SplitMoments) -> PairSym {
        let c = [Lanes::column(r, 0), Lanes::column(r, 1), Lanes::column(r, 2)];
        let (a, b, h) =
            (Lanes::turned(&c, &s.a), Lanes::turned(&c, &s.b), Lanes::turned(&c, &s.first_moment));
        let l = s.floor;
        // e(x, y) = a_x a_y + b_x b_y; the diagonal λ + e(x, x)
        let diagonal = add(mul(a.xy, a.xy), mul(b.xy, b.xy));
        let z_column = add(scale(a.xy, a.z), scale(b.xy, b.z));
        PairSym {
            mass: s.mass,
            h,
            diagonal: add([l, l], diagonal),
            zz: l + (a.z * a.z + b.z * b.z),
            xy: a.xy[0] * a.xy[1] + b.xy[0] * b.xy[1],
            z_column,
        }
    }

    /// U and z·(I z) about the line through the reference point along unit `z`, in
    /// [`Sym::about_axis`]'s order: (I z)_b = (I_b0 z_x + I_b1 z_y) + I_b2 z_z, then
    /// (z_x w_x + z_y w_y) + z_z w_z.
    #[inline(always)]
    pub(super) fn axial(&self, z: &Vector3<f64>) -> AxialMoments {
        let (column0, column1) = ([self.diagonal[0], self.xy], [self.xy, self.diagonal[1]]);
        let w = Lanes {
            xy: add(add(scale(column0, z.x), scale(column1, z.y)), scale(self.z_column, z.z)),
            z: self.z_column[0] * z.x + self.z_column[1] * z.y + self.zz * z.z,
        };
        AxialMoments { mass: self.mass, about_axis: Lanes::of(z).dot(&w) }
    }
}

/// A [`Sym`]'s entries, laid out in lanes.
impl From<Entries> for PairSym {
    #[inline(always)]
    fn from(s: Entries) -> PairSym {
        let [xx, yy, zz, xy, xz, yz] = s.i;
        PairSym { mass: s.mass, h: Lanes::of(&s.h), diagonal: [xx, yy], zz, xy, z_column: [xz, yz] }
    }
}

/// [`Sym`]'s accumulation, lane by lane.
impl Accumulator for PairSym {
    const ZERO: PairSym =
        PairSym { mass: 0.0, h: Lanes::ZERO, diagonal: [0.0; 2], zz: 0.0, xy: 0.0, z_column: [0.0; 2] };

    #[inline(always)]
    fn shifts(&self) -> bool {
        self.mass != 0.0 || self.h.xy != [0.0; 2] || self.h.z != 0.0
    }

    /// [`Sym::shift`]: with g = h + (m/2) d, I += 2(d·g)E − d gᵀ − g dᵀ and h += m d.
    #[inline(always)]
    fn shift(&mut self, d: &Vector3<f64>) {
        let m = self.mass;
        let d = Lanes::of(d);
        let g = self.h.plus_scaled(&d, 0.5 * m);
        let s = 2.0 * d.dot(&g);
        self.diagonal = add(self.diagonal, sub([s, s], scale(mul(d.xy, g.xy), 2.0)));
        self.zz += s - 2.0 * (d.z * g.z);
        self.xy -= d.xy[0] * g.xy[1] + g.xy[0] * d.xy[1];
        self.z_column = sub(self.z_column, add(scale(d.xy, g.z), scale(g.xy, d.z)));
        self.h = self.h.plus_scaled(&d, m);
    }

    #[inline(always)]
    fn add(&mut self, o: &PairSym) {
        self.mass += o.mass;
        self.h = Lanes { xy: add(self.h.xy, o.h.xy), z: self.h.z + o.h.z };
        self.diagonal = add(self.diagonal, o.diagonal);
        self.zz += o.zz;
        self.xy += o.xy;
        self.z_column = add(self.z_column, o.z_column);
    }
}
