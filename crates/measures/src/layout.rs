//! What the gradient rows (34) read of each later joint j, computed once per call for all
//! rows i < j, in one of two layouts: per-joint records of the factored form (short or mixed
//! chains), or the column half of an expanded pair product laid out as columns (long
//! all-revolute chains), so that the pair loop runs over contiguous memory.

use faultline_composite::Outboard;
use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Frames, JointKind};
use nalgebra::Vector3;

/// What ∂(ẑ_i·I*_i ẑ_i)/∂q_j (34) needs of each revolute joint j, computed once for all
/// i < j: S_j and w_j per joint (`records`, the factored form, read with the joint's kind)
/// for short or mixed chains, or the column half b_j of the pair product a_i · b_j (see
/// [`PAIR_TERMS`]) as columns (`cols`, one entry per joint) when every joint 2..=last is
/// revolute and there are [`COLUMNS_FROM`] of them or more (13 joints or more when every row
/// pairs with the chain's end), so that the pair loop runs over contiguous memory and the
/// compiler takes two joints per instruction (four with AVX2).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct JointTerms {
    /// Joint j's S_j and w_j at `[j]` (short or mixed chains).
    pub(crate) records: Vec<JointRecord>,
    /// Entry c of joint j's b_j at `[c * n + j]`.
    pub(crate) cols: Vec<f64>,
    /// The joint count n (each column's length).
    pub(crate) n: usize,
    /// Whether the last fill wrote `cols` (else `records`).
    pub(crate) columns: bool,
    /// The pair count from which `cols` is used, [`COLUMNS_FROM`] (a test sets it out of
    /// reach to compare the two layouts).
    pub(crate) columns_from: usize,
    /// The point r the pair product measures positions from (world frame, m): the axis
    /// point of the last joint any row pairs with, at the last fill.
    pub(crate) origin: Vector3<f64>,
}

/// The length of the two halves of a revolute pair term. For revolute i and j > i, with
/// d = p_j − p_i, A = E − ẑ_i ẑ_iᵀ, S_j the symmetric part of [ẑ_j]ₓ I*_j and
/// w_j = ẑ_j × h*_j (h*_j about p_j), half of (34) is
/// ẑ_iᵀ S_j ẑ_i + dᵀ A w_j. With positions p̄ = p − r from a common point r, it expands to
/// ẑ_iᵀ M_j ẑ_i + p̄_j·w_j − p̄_i⊥·w_j, M_j = S_j − sym(p̄_j w_jᵀ), p̄_i⊥ = p̄_i − ẑ_i (ẑ_i·p̄_i),
/// and as |ẑ_i| = 1, ẑ_iᵀ M ẑ_i = M_zz + (M_xx − M_zz) x² + (M_yy − M_zz) y² + 2M_xy xy +
/// 2M_xz xz + 2M_yz yz: one dot product a_i · b_j of
/// - a_i = (x², y², 2xy, 2xz, 2yz; 1; −p̄_i⊥) of ẑ_i = (x, y, z), per row, and
/// - b_j = (M_xx − M_zz, M_yy − M_zz, M_xy, M_xz, M_yz; p̄_j·w_j + M_zz; w_j), per joint,
///
/// nine products per pair instead of the ~33 operations of the factored form. The factored
/// form's d = p_j − p_i carries FK's rounding of p (≈ ε|p|) anyway; the expansion adds
/// errors ε|p̄||w_j|, which relative to a row's own entries (of order |d||w_j|) grow as
/// |p̄|/|d|. r is the axis point of the last joint paired with (the chain's far end): that
/// keeps |p̄| within the arm's reach wherever the robot stands in the world, and smallest for
/// the rows whose entries are smallest, so that per row the difference from the factored form
/// stays within what FK's rounding alone moves the row (tested on a stretched 400-joint arm;
/// with r at joint 1 it was 22× that).
pub(crate) const PAIR_TERMS: usize = 9;

/// The pair count (joints j after i, on the longest row) from which an all-revolute chain's
/// gradient rows read the column layout: below it the per-row setup of the two-wide loop
/// costs more than it saves (measured on seeded chains of 7 to 15 joints with
/// `faultline-calls`, docs/performance.md).
pub(crate) const COLUMNS_FROM: usize = 12;

/// One revolute joint's S_j and w_j, for the factored form of the pair term.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct JointRecord {
    pub(crate) s: [f64; 6],
    pub(crate) w: Vector3<f64>,
}

impl JointRecord {
    const ZERO: JointRecord = JointRecord { s: [0.0; 6], w: Vector3::new(0.0, 0.0, 0.0) };

    #[inline(always)]
    fn of(z: &Vector3<f64>, ob: &Outboard) -> JointRecord {
        let (s, w) = symmetric_part(z, ob);
        JointRecord { s, w }
    }
}

/// S_j, the symmetric part of [ẑ]ₓ I* (xx, yy, zz, xy, xz, yz), and w_j = ẑ × h* of a
/// joint's outboard set (world frame, about its axis point).
#[inline(always)]
fn symmetric_part(z: &Vector3<f64>, ob: &Outboard) -> ([f64; 6], Vector3<f64>) {
    // B = [z]ₓ I computed entrywise; S = (B + Bᵀ)/2
    let i = &ob.inertia;
    let b = |r: usize, c: usize| {
        // ([z]ₓ I)_rc = Σ_k [z]ₓ_rk I_kc, [z]ₓ = [[0, −z3, z2], [z3, 0, −z1], [−z2, z1, 0]]
        match r {
            0 => -z.z * i[(1, c)] + z.y * i[(2, c)],
            1 => z.z * i[(0, c)] - z.x * i[(2, c)],
            _ => -z.y * i[(0, c)] + z.x * i[(1, c)],
        }
    };
    let s = [
        b(0, 0),
        b(1, 1),
        b(2, 2),
        0.5 * (b(0, 1) + b(1, 0)),
        0.5 * (b(0, 2) + b(2, 0)),
        0.5 * (b(1, 2) + b(2, 1)),
    ];
    (s, z.cross(&ob.first_moment))
}

/// Joint j's b_j ([`PAIR_TERMS`]) from its axis direction `z`, its axis point from the
/// origin `p` (m) and its outboard set.
#[inline(always)]
fn pair_column(z: &Vector3<f64>, p: &Vector3<f64>, ob: &Outboard) -> [f64; PAIR_TERMS] {
    let (s, w) = symmetric_part(z, ob);
    // M = S − sym(p wᵀ)
    let zz = s[2] - p.z * w.z;
    [
        (s[0] - p.x * w.x) - zz,
        (s[1] - p.y * w.y) - zz,
        s[3] - 0.5 * (p.x * w.y + p.y * w.x),
        s[4] - 0.5 * (p.x * w.z + p.z * w.x),
        s[5] - 0.5 * (p.y * w.z + p.z * w.y),
        p.dot(&w) + zz,
        w.x,
        w.y,
        w.z,
    ]
}

/// Row i's a_i ([`PAIR_TERMS`]) times 2φ(q̃_i) `two_phi`, from its axis direction `z` and
/// its axis point from the origin `p` (m).
#[inline(always)]
pub(crate) fn pair_row(z: &Vector3<f64>, p: &Vector3<f64>, two_phi: f64) -> [f64; PAIR_TERMS] {
    let perp = p - z * z.dot(p);
    let (x, y, zz) = (z.x, z.y, z.z);
    let t = two_phi;
    [
        t * (x * x),
        t * (y * y),
        t * (2.0 * x * y),
        t * (2.0 * x * zz),
        t * (2.0 * y * zz),
        t,
        -t * perp.x,
        -t * perp.y,
        -t * perp.z,
    ]
}

/// a · b, summed as a tree.
#[inline(always)]
fn pair_product(a: &[f64; PAIR_TERMS], b: [f64; PAIR_TERMS]) -> f64 {
    let m = |k: usize| a[k] * b[k];
    (((m(0) + m(1)) + (m(2) + m(3))) + ((m(4) + m(5)) + (m(6) + m(7)))) + m(8)
}

impl JointTerms {
    pub(crate) fn new(n: usize) -> JointTerms {
        JointTerms {
            records: vec![JointRecord::ZERO; n],
            cols: vec![0.0; PAIR_TERMS * n],
            n,
            columns: false,
            columns_from: COLUMNS_FROM,
            origin: Vector3::zeros(),
        }
    }

    pub(crate) fn n(&self) -> usize {
        self.n
    }

    /// The j-only parts of (34) for joints `from..last` (0-based), once for every row.
    pub(crate) fn fill(&mut self, frames: &Frames, outboard: &[Outboard], from: usize, last: usize) {
        self.choose_layout(frames, last);
        for j in from..last {
            self.fill_joint(frames, &outboard[j], j);
        }
    }

    /// Which layout the rows will read ([`JointTerms::columns`]) and the origin of the
    /// positions both halves of the pair product use, from the joints 2..=`last` that any
    /// row pairs with: one choice per chain, so that one row alone
    /// ([`multi_object_gradient_row`](crate::multi_object_gradient_row)) takes the layout the all-joint pass takes and gives
    /// its numbers bit for bit.
    pub(crate) fn choose_layout(&mut self, frames: &Frames, last: usize) {
        let later = 1..last.max(1);
        self.columns = later.len() >= self.columns_from
            && frames.kinds()[later.clone()].iter().all(|k| *k == JointKind::Revolute);
        // the far end: its rows' entries are the smallest, and their |p̄| now too
        self.origin = frames.axes()[..last.min(frames.axes().len())]
            .last()
            .map_or(Vector3::zeros(), |a| a.point.coords);
    }

    /// Joint j's (0-based) part of (34) from its outboard set, in the chosen layout.
    #[inline(always)]
    pub(crate) fn fill_joint(&mut self, frames: &Frames, outboard: &Outboard, j: usize) {
        if frames.kinds()[j] != JointKind::Revolute {
            return;
        }
        let axis = &frames.axes()[j];
        let z = axis.direction.into_inner();
        if self.columns {
            let b = pair_column(&z, &(axis.point.coords - self.origin), outboard);
            for (col, v) in self.cols.chunks_exact_mut(self.n).zip(b) {
                col[j] = v;
            }
        } else {
            self.records[j] = JointRecord::of(&z, outboard);
        }
    }
}

/// Row i's entries for revolute joints j = `from..` (as many as `row` holds, `row` and `dq`
/// starting at joint `from`): c·∂q̃_i/∂q_j + a·b_j from the columns of `terms`, a = 2φ·a_i
/// ([`PAIR_TERMS`]), over contiguous slices of one length (no bounds checks, two joints
/// per SSE2 instruction or four with AVX2, and the nine constants of a stay in registers).
#[inline(never)]
pub(crate) fn revolute_pairs(
    terms: &JointTerms,
    from: usize,
    a: &[f64; PAIR_TERMS],
    c: f64,
    dq: &[f64],
    row: &mut [f64],
) {
    let m = row.len().min(dq.len()).min(terms.n.saturating_sub(from));
    let (n, base) = (terms.n, &terms.cols[from..]);
    let col = |k: usize| &base[k * n..k * n + m];
    let (b0, b1, b2, b3, b4) = (col(0), col(1), col(2), col(3), col(4));
    let (b5, b6, b7, b8) = (col(5), col(6), col(7), col(8));
    let (row, dq) = (&mut row[..m], &dq[..m]);
    // compiled for the CPU's widest vector instructions (four joints per instruction with AVX2)
    vectorized(
        #[inline(always)]
        || {
            for k in 0..m {
                let pair = pair_product(a, [b0[k], b1[k], b2[k], b3[k], b4[k], b5[k], b6[k], b7[k], b8[k]]);
                row[k] = c * dq[k] + pair;
            }
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{multi_object_gradients, EuclideanDistance, MeasureScratch, Measures};
    use faultline_composite::JointErrors;
    use faultline_kinematics::Frames;
    use faultline_kinematics::{dh_chain, DhLink};
    use faultline_moments::Moments;

    /// Regression: with positions from joint 1's axis point, the rows
    /// near the far end of a long stretched arm — the smallest entries — differed from the
    /// factored form by 1.2·10⁻¹¹ of their own largest entry, 22× what FK's rounding alone
    /// moves them (the base turned). From the far end's axis point they stay within it.
    #[test]
    fn the_column_layout_is_as_accurate_per_row_as_fk_allows() {
        let mut rng = faultline_kinematics::rng::SeededRng::xorshift(0x2545_f491_4f6c_dd1d);
        let mut next = move || rng.signed();
        // 400 links of 5 cm, nearly straight: 20 m of reach, |p̄|/|d| up to 400
        let n = 400;
        let links: Vec<DhLink> = (0..n).map(|_| DhLink::revolute(0.05, 0.0, 0.2 * next())).collect();
        let q: Vec<f64> = (0..n).map(|_| 0.05 * next()).collect();
        let moments: Vec<Moments> = (0..=n)
            .map(|_| {
                let com = Vector3::new(next(), next(), next()) * 0.05;
                let inertia = nalgebra::Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4)) * 0.0025;
                Moments::from_inertial(1.0 + next().abs(), com, inertia)
            })
            .collect();
        let errors = JointErrors::new(vec![0.3; n], vec![0.0; n * n]).unwrap();
        let gradients = |turn: Vector3<f64>, columns: bool| {
            let chain = dh_chain("stretched", &links)
                .unwrap()
                .with_base(nalgebra::Isometry3::new(Vector3::zeros(), turn));
            let frames = Frames::at(&chain, &q).unwrap();
            let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
            if !columns {
                ws.terms.columns_from = usize::MAX;
            }
            multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut out)
                .unwrap();
            assert_eq!(ws.terms.columns, columns);
            out
        };
        // the largest difference of two gradients relative to each row's own largest entry
        let per_row = |a: &Measures, b: &Measures| {
            (0..n).fold(0.0f64, |worst, i| {
                let (ra, rb) = (a.gradient_row(i), b.gradient_row(i));
                let scale = rb.iter().fold(0.0f64, |m, g| m.max(g.abs()));
                ra.iter()
                    .zip(rb)
                    .fold(worst, |w, (x, y)| if scale > 0.0 { w.max((x - y).abs() / scale) } else { w })
            })
        };
        let records = gradients(Vector3::zeros(), false);
        let fk_rounding = per_row(&gradients(Vector3::new(0.3, -0.2, 0.1), false), &records);
        let layouts = per_row(&gradients(Vector3::zeros(), true), &records);
        eprintln!("per row: FK's rounding (base turned) {fk_rounding:.2e}, columns vs records {layouts:.2e}");
        // 5.4e-13 and 1.8e-13 measured (1.2e-11 with r at joint 1)
        assert!(
            layouts <= fk_rounding,
            "columns differ by {layouts:e} per row, FK's rounding {fk_rounding:e}"
        );
    }

    /// The column layout (all-revolute chains from `COLUMNS_FROM` pairs, the expanded pair
    /// product) and the per-joint records (the factored form) give the same gradients to
    /// rounding (a few ε of the largest entry), with the robot standing near and far from
    /// the world origin: two ways of
    /// writing (34), each the other's oracle (both are also checked against finite
    /// differences in tests/multi.rs).
    #[test]
    fn the_two_term_layouts_agree_to_rounding() {
        let n = 3 * COLUMNS_FROM;
        let links: Vec<DhLink> = (0..n)
            .map(|i| DhLink::revolute(0.1 + 0.01 * (i % 5) as f64, 0.04 * (i % 3) as f64, 0.7 * i as f64))
            .collect();
        let q: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).cos()).collect();
        let bob = Moments::from_inertial(
            1.5,
            Vector3::new(0.02, -0.01, 0.03),
            nalgebra::Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.03)),
        );
        let moments = vec![bob; n + 1];
        // ∇q̃ = 0: every entry is its pair terms alone
        let errors = JointErrors::new(vec![0.1; n], vec![0.0; n * n]).unwrap();
        let mut worst = 0.0f64;
        for offset in [Vector3::zeros(), Vector3::new(40.0, -25.0, 10.0)] {
            let base = nalgebra::Isometry3::new(offset, Vector3::new(0.3, -0.2, 0.1));
            let chain = dh_chain("long", &links).unwrap().with_base(base);
            let frames = Frames::at(&chain, &q).unwrap();
            let (mut ws, mut columns) = (MeasureScratch::new(n), Measures::new(n));
            multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut columns)
                .unwrap();
            assert!(ws.terms.columns);
            let mut records = Measures::new(n);
            ws.terms.columns_from = usize::MAX;
            multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut records)
                .unwrap();
            assert!(!ws.terms.columns);
            assert_eq!(columns.value, records.value);
            let scale = records.gradient.iter().fold(0.0f64, |m, g| m.max(g.abs()));
            let differ = columns.gradient.iter().zip(&records.gradient).filter(|(a, b)| a != b).count();
            for (a, b) in columns.gradient.iter().zip(&records.gradient) {
                worst = worst.max((a - b).abs() / scale);
            }
            eprintln!("offset {offset:?}: {differ} of {} entries differ, worst {worst:.1e}", n * n);
            // the pair terms' own rounding (not the c·∂q̃/∂q part) differs between the forms
            assert!(differ > 0, "the two layouts are meant to use different forms");
        }
        // 7.8e-16 measured (1.9e-15 with r at joint 1); 1.4e-14 at the 40 m offset with
        // positions from the world origin
        assert!(worst <= 4e-15, "the layouts differ by {worst:e} of the largest entry");
    }
}
