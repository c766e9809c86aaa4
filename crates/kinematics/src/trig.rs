//! sin and cos of joint angles by polynomials, several joints per instruction: forward
//! kinematics needs both for every joint's half angle and the Euclidean φ for every
//! joint's error, and libm's `sincos` per joint, with its argument reduction and the
//! branches that choose it, is a large share of FK. For |x| ≤ 2.35 (a half angle of a
//! joint within ±4.7 rad: every joint of the Panda's range; the K-1207i's ±2π joints
//! beyond it take the per-joint fallback) [`sin_cos`](crate::trig::sin_cos) reduces x by k·π/2, k ∈ {−1, 0, 1},
//! with plain arithmetic and no branch, and [`half_angle_block`](crate::trig::half_angle_block) evaluates eight joints at
//! a time, two per SSE2 instruction (four with AVX2, [`crate::vector`]). Beyond (a joint
//! turned further, NaN) libm is used. Both sin(±0) give +0 (libm keeps the sign).
//!
//! The axial pass keeps libm: it needs its last joint's angle first, and a block's latency
//! before its first result costs more there than the instructions it saves
//! (docs/performance.md).

use std::f64::consts::FRAC_PI_4;

use crate::vector::vectorized;

/// The largest |x| (rad) at which [`small_sin`] and [`small_cos`] are accurate: π/4.
pub const POLYNOMIAL_UP_TO: f64 = FRAC_PI_4;

/// The largest |x| (rad) that [`sin_cos`] reduces itself: 2.35, just inside 3π/4 ≈ 2.3562
/// so that k = round(2x/π) stays within −1..=1 (at 3π/4 itself 2x/π rounds to 2).
pub const REDUCED_UP_TO: f64 = 2.35;

/// π/2 in three parts, the first two with 33 significant bits (so that k·P1 and k·P2 are
/// exact): P1 + P2 + P3 = π/2 to ~2⁻¹²⁰ (mpmath at 300 bits: the leading 33 bits of π/2,
/// the leading 33 of the rest, then the rest rounded; fdlibm's `pio2_1`, `pio2_2` and
/// `pio2_2t` are the same numbers).
const P1: f64 = 1.570_796_326_734_125_6;
const P2: f64 = 6.077_100_506_303_966e-11;
const P3: f64 = 2.022_266_248_795_950_6e-21;

/// 1.5 · 2⁵²: added to |t| < 2⁵¹ and taken away again, it rounds t to the nearest integer.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// Taylor coefficients (−1)ᵏ/(2k+1)! of sin x / x − 1 in z = x², z¹ to z⁸, each the
/// correctly rounded value of the fraction (1/m! with m! exact in f64). For |x| ≤ π/4 the
/// first term left out, x¹⁹/19!, is below 10⁻¹⁹.
const SIN: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5_040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];

/// Taylor coefficients (−1)ᵏ/(2k)! of cos x in z = x², z² to z⁸ (1 − z/2 is added apart),
/// correctly rounded. For |x| ≤ π/4 the first term left out, x¹⁸/18!, is below 3·10⁻¹⁸.
const COS: [f64; 7] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// Horner's rule for c₀ + c₁z + … (the last coefficient innermost).
#[inline(always)]
fn horner<const N: usize>(c: &[f64; N], z: f64) -> f64 {
    c[..N - 1].iter().rev().fold(c[N - 1], |acc, ck| acc * z + ck)
}

/// sin x for |x| ≤ [`POLYNOMIAL_UP_TO`], without argument reduction or branches (within
/// 1 ulp of libm; larger |x| is not reduced and comes out wrong).
///
/// ```
/// let x = 0.7;
/// assert!((faultline_kinematics::trig::small_sin(x) - x.sin()).abs() < 1e-16);
/// ```
#[inline(always)]
pub fn small_sin(x: f64) -> f64 {
    let z = x * x;
    x + x * z * horner(&SIN, z)
}

/// cos x for |x| ≤ [`POLYNOMIAL_UP_TO`], without argument reduction or branches (within
/// 1 ulp of libm; larger |x| is not reduced and comes out wrong).
///
/// ```
/// let x = -0.7;
/// assert!((faultline_kinematics::trig::small_cos(x) - x.cos()).abs() < 1e-16);
/// ```
#[inline(always)]
pub fn small_cos(x: f64) -> f64 {
    let z = x * x;
    // 1 − z/2 rounded, and what that rounding lost added back with the rest
    let (half, w) = (0.5 * z, 1.0 - 0.5 * z);
    w + (((1.0 - w) - half) + z * z * horner(&COS, z))
}

/// sin x and cos x for |x| ≤ [`REDUCED_UP_TO`], with no branch: x = kπ/2 + r with k the
/// integer nearest 2x/π (−1, 0 or 1) and |r| ≤ π/4, then sin x = sin r for k = 0 and
/// k cos r otherwise, cos x = cos r or −k sin r — as (1 − |k|)·a + k·b, whose products by 0
/// and ±1 are exact.
#[inline(always)]
fn reduced(x: f64) -> (f64, f64) {
    let k = (x * std::f64::consts::FRAC_2_PI + ROUND) - ROUND;
    let r = ((x - k * P1) - k * P2) - k * P3;
    let (s, c) = (small_sin(r), small_cos(r));
    let keep = 1.0 - k.abs();
    (keep * s + k * c, keep * c - k * s)
}

/// sin x and cos x (x in rad): reduced by k·π/2 and the polynomials for |x| ≤
/// [`REDUCED_UP_TO`] (within 1 ulp of libm), libm's `sincos` beyond (and for NaN).
///
/// ```
/// use faultline_kinematics::trig::sin_cos;
/// let (s, c) = sin_cos(2.0);
/// assert!((s - 2f64.sin()).abs() < 2e-16 && (c - 2f64.cos()).abs() < 2e-16);
/// assert_eq!(sin_cos(3.0), libm::sincos(3.0)); // beyond 2.35
/// ```
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= REDUCED_UP_TO {
        reduced(x)
    } else {
        libm::sincos(x)
    }
}

/// The joints per [`half_angle_block`].
pub const BLOCK: usize = 8;

/// sin and cos of half of each joint angle `q[from..from + 8]` (rad; an angle past the end
/// of `q` is 0), the same numbers as [`sin_cos`] of each half angle. With all eight within
/// ±4.7 rad (half angles within [`REDUCED_UP_TO`]) the reduction and polynomials run with no
/// branch, two joints per instruction (four with AVX2); else each joint goes through
/// [`sin_cos`]. Not inlined, so that the loop over the joints that calls it once per eight
/// keeps its registers.
///
/// ```
/// use faultline_kinematics::trig::{half_angle_block, sin_cos};
/// let (s, c) = half_angle_block(&[0.4, 3.0, 7.0], 1);
/// assert_eq!((s[0], c[0]), sin_cos(1.5));
/// assert_eq!((s[1], c[1]), sin_cos(3.5)); // beyond 2.35: libm
/// assert_eq!((s[2], c[2]), (0.0, 1.0)); // past the end
/// ```
#[inline(never)]
pub fn half_angle_block(q: &[f64], from: usize) -> ([f64; BLOCK], [f64; BLOCK]) {
    vectorized(
        #[inline(always)]
        || half_angles(q, from),
    )
}

/// [`half_angle_block`]'s body, compiled for whichever instruction set calls it.
#[inline(always)]
fn half_angles(q: &[f64], from: usize) -> ([f64; BLOCK], [f64; BLOCK]) {
    // built in registers, not stored lane by lane and loaded two at a time (which stalls
    // the loads: a store cannot forward to a wider load)
    let at = |k: usize| from.checked_add(k).and_then(|i| q.get(i)).copied().unwrap_or(0.0);
    let half: [f64; BLOCK] = std::array::from_fn(|k| 0.5 * at(k));
    let (mut s, mut c) = ([0.0; BLOCK], [0.0; BLOCK]);
    // one test for all eight (NaN compares false)
    if half.iter().fold(true, |ok, h| ok & (h.abs() <= REDUCED_UP_TO)) {
        for k in 0..BLOCK {
            (s[k], c[k]) = reduced(half[k]);
        }
    } else {
        for k in 0..BLOCK {
            (s[k], c[k]) = sin_cos(half[k]);
        }
    }
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |a − b| in units of b's last place.
    fn ulps(a: f64, b: f64) -> f64 {
        let b_abs = b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / (b_abs.next_up() - b_abs)
    }

    /// The polynomials against libm over their whole range, 4·10⁵ + 1 evenly spread
    /// angles: within 1 ulp, and the last bit the same for all but ~2 % (dropping the last
    /// Taylor term of sin takes it to 3 %).
    #[test]
    fn the_polynomials_are_within_one_ulp_of_libm_up_to_an_eighth_turn() {
        let steps = 400_000;
        let (mut worst_sin, mut worst_cos, mut differ) = (0.0f64, 0.0f64, (0, 0));
        for k in 0..=steps {
            let x = POLYNOMIAL_UP_TO * (2.0 * k as f64 / steps as f64 - 1.0);
            let (s, c, ls, lc) = (small_sin(x), small_cos(x), libm::sin(x), libm::cos(x));
            worst_sin = worst_sin.max(ulps(s, ls));
            worst_cos = worst_cos.max(ulps(c, lc));
            differ.0 += usize::from(s != ls);
            differ.1 += usize::from(c != lc);
        }
        assert!(worst_sin <= 1.0 && worst_cos <= 1.0, "sin {worst_sin} ulp, cos {worst_cos} ulp");
        assert!(differ.0 < steps / 40 && differ.1 < steps / 100, "{differ:?} of {steps} differ");
    }

    /// The reduced form against libm over ±2.35 rad, at the edges between its three pieces
    /// (±π/4 and their neighbours) and at its ends: within 1 ulp.
    #[test]
    fn the_reduction_is_within_one_ulp_of_libm_up_to_2_35_rad() {
        let steps = 400_000;
        let mut angles: Vec<f64> =
            (0..=steps).map(|k| REDUCED_UP_TO * (2.0 * k as f64 / steps as f64 - 1.0)).collect();
        for edge in [POLYNOMIAL_UP_TO, -POLYNOMIAL_UP_TO, REDUCED_UP_TO, -REDUCED_UP_TO] {
            angles.extend([edge.next_down(), edge, edge.next_up()]);
        }
        let (mut worst_sin, mut worst_cos) = (0.0f64, 0.0f64);
        for x in angles {
            let ((s, c), (ls, lc)) = (sin_cos(x), libm::sincos(x));
            worst_sin = worst_sin.max(ulps(s, ls));
            worst_cos = worst_cos.max(ulps(c, lc));
        }
        assert!(worst_sin <= 1.0 && worst_cos <= 1.0, "sin {worst_sin} ulp, cos {worst_cos} ulp");
    }

    /// The block gives what [`sin_cos`] gives of each half angle, bit for bit, on both of
    /// its paths, libm's numbers beyond 4.7 rad, and (0, 1) past the end (even from near
    /// `usize::MAX`).
    #[test]
    fn the_block_equals_one_joint_at_a_time() {
        let q: Vec<f64> = (0..19).map(|k| 3.1 * (0.7 * k as f64).sin()).collect();
        for from in [0, 5, 8, 16] {
            let (s, c) = half_angle_block(&q, from);
            for k in 0..BLOCK {
                let expected = q.get(from + k).map_or((0.0, 1.0), |qi| sin_cos(0.5 * qi));
                assert_eq!((s[k], c[k]), expected, "from {from}, k {k}");
            }
        }
        let far = [0.1, 5.0, f64::NAN];
        let (s, c) = half_angle_block(&far, 0);
        assert_eq!((s[1], c[1]), libm::sincos(2.5));
        assert_eq!((s[0], c[0]), (small_sin(0.05), small_cos(0.05)));
        assert!(s[2].is_nan() && c[2].is_nan());
        assert_eq!(half_angle_block(&far, usize::MAX - 2), ([0.0; BLOCK], [1.0; BLOCK]));
    }
}
