//! Numbers as an engineer reads them in the tables (JSON keeps every value exactly).
//!
//! A value whose magnitude is at most [`ZERO_BELOW`] times the largest magnitude shown
//! beside it (its row, column or table, as each command says) prints as `0`: round-off
//! such as `-2.1e-20` next to values of order 1, or a `-0` from a cancelled sum, is not a
//! result. Zero prints as `0`, never `0.000e0`.

/// The relative threshold below which a value prints as 0 (documented in docs/cli.md).
pub const ZERO_BELOW: f64 = 1e-12;

/// The largest magnitude among `values` (0 for none): the scale [`ZERO_BELOW`] is relative to.
pub fn scale_of<'a>(values: impl IntoIterator<Item = &'a f64>) -> f64 {
    values.into_iter().fold(0.0, |m, v| if v.is_finite() { m.max(v.abs()) } else { m })
}

/// `v`, or exactly 0 when it is noise relative to `scale` (or a negative zero).
pub fn clean(v: f64, scale: f64) -> f64 {
    if v == 0.0 || v.abs() <= ZERO_BELOW * scale {
        0.0
    } else {
        v
    }
}

/// `v` in scientific notation with `digits` decimals, right-aligned in `width`; `0` for
/// zero or noise relative to `scale`.
pub fn sci(v: f64, scale: f64, digits: usize, width: usize) -> String {
    let v = clean(v, scale);
    if v == 0.0 {
        format!("{:>width$}", "0")
    } else {
        format!("{:>width$.digits$e}", v)
    }
}

/// `v` with `digits` decimals, right-aligned in `width`; noise relative to `scale` and
/// values that round to zero print as a plain `0` (no `-0.0000`).
pub fn fixed(v: f64, scale: f64, digits: usize, width: usize) -> String {
    let v = clean(v, scale);
    let unit = 0.5 * 10f64.powi(-(digits as i32));
    if v.abs() < unit {
        format!("{:>width$}", "0")
    } else {
        format!("{:>width$.digits$}", v)
    }
}

/// A 3-vector as `[x y z]` with [`fixed`] entries relative to the vector's own scale.
pub fn vector3(v: &[f64; 3], digits: usize, width: usize) -> String {
    let s = scale_of(v);
    format!(
        "[{} {} {}]",
        fixed(v[0], s, digits, width),
        fixed(v[1], s, digits, width),
        fixed(v[2], s, digits, width)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_and_negative_zero_print_as_zero() {
        assert_eq!(sci(-2.1e-20, 1.0, 3, 0), "0");
        assert_eq!(sci(0.0, 0.0, 3, 0), "0");
        assert_eq!(sci(-0.0, 1.0, 3, 0), "0");
        assert_eq!(sci(1.5e-3, 1.0, 3, 0), "1.500e-3");
        // small but not noise: relative to its own scale it is a value
        assert_eq!(sci(2.1e-20, 3e-20, 2, 0), "2.10e-20");
        assert_eq!(fixed(-1e-7, 1.0, 4, 0), "0");
        assert_eq!(fixed(-0.25, 1.0, 2, 6), " -0.25");
        assert_eq!(vector3(&[1.0, -1e-17, 0.5], 3, 0), "[1.000 0 0.500]");
    }
}
