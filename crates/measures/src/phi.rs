//! φ, the shape of the point error of a revolute joint: e² = φ(q̃)·‖r*‖² (1).

/// A point-error shape φ(q̃): even, non-negative and differentiable, φ(0) = 0.
pub trait Phi: Sync {
    /// φ(q̃), dimensionless; q̃ in rad.
    fn value(&self, q: f64) -> f64;
    /// dφ/dq̃, per rad.
    fn derivative(&self, q: f64) -> f64;
    /// φ(q) and φ′(q) together, sharing their trigonometry where they have some (the
    /// gradient pass calls this once per joint); by default `value` then `derivative`.
    fn value_and_derivative(&self, q: f64) -> (f64, f64) {
        (self.value(q), self.derivative(q))
    }
    /// φ(q[i]) into `value[i]` for every i (the shorter length): what the all-joint values
    /// read of φ, in one call so that a φ with trigonometry can evaluate several joints per
    /// instruction; by default `value` per joint, and it must give the same numbers.
    fn values(&self, q: &[f64], value: &mut [f64]) {
        for (v, qi) in value.iter_mut().zip(q) {
            *v = self.value(*qi);
        }
    }
    /// φ(q[i]) into `value[i]` and φ′(q[i]) into `derivative[i]` for every i (the shortest
    /// length): [`Phi::values`] for the all-joint gradients; by default
    /// `value_and_derivative` per joint, and it must give the same numbers.
    fn values_and_derivatives(&self, q: &[f64], value: &mut [f64], derivative: &mut [f64]) {
        for ((v, d), qi) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
            (*v, *d) = self.value_and_derivative(*qi);
        }
    }
    /// The name used in output (`path-length`, `euclidean`, ...).
    fn name(&self) -> &str;
}

/// Path length with healthy joints stationary, φ = q̃² (2).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PathLength;

/// Euclidean distance between the point before and after, φ = 2(1 − cos q̃) (3).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EuclideanDistance;

impl Phi for PathLength {
    fn value(&self, q: f64) -> f64 {
        q * q
    }
    fn derivative(&self, q: f64) -> f64 {
        2.0 * q
    }
    fn name(&self) -> &str {
        "path-length"
    }
}

/// Taylor coefficients (−1)ᵏ/(2k+1)! of sin x / x − 1 in z = x², z¹ to z⁸: for |x| ≤ π/4
/// the first term left out, x¹⁹/19!, is below 10⁻¹⁹ (each is 1/m! rounded once; m! is exact
/// in f64 up to 18!).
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

/// Taylor coefficients (−1)ᵏ/(2k)! of cos x from z² to z⁸ (z = x²; 1 − z/2 is added apart):
/// for |x| ≤ π/4 the first term left out, x¹⁸/18!, is below 3·10⁻¹⁸.
const COS: [f64; 7] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// The half angles up to which [`EuclideanDistance`] evaluates the polynomials: |q̃/2| ≤ π/4,
/// any calibration or small free-swinging error. Beyond, libm (which reduces the argument).
const POLYNOMIAL_UP_TO: f64 = std::f64::consts::FRAC_PI_4;

/// sin x for |x| ≤ π/4, without argument reduction or branches (within 1 ulp of libm).
#[inline(always)]
fn small_sin(x: f64) -> f64 {
    let z = x * x;
    let p = SIN[0]
        + z * (SIN[1]
            + z * (SIN[2] + z * (SIN[3] + z * (SIN[4] + z * (SIN[5] + z * (SIN[6] + z * SIN[7]))))));
    x + x * z * p
}

/// cos x for |x| ≤ π/4, without argument reduction or branches (within 1 ulp of libm).
#[inline(always)]
fn small_cos(x: f64) -> f64 {
    let z = x * x;
    let p = COS[0] + z * (COS[1] + z * (COS[2] + z * (COS[3] + z * (COS[4] + z * (COS[5] + z * COS[6])))));
    // 1 − z/2 rounded, and what that rounding lost added back with the rest
    let (half, w) = (0.5 * z, 1.0 - 0.5 * z);
    w + (((1.0 - w) - half) + z * z * p)
}

/// sin(q/2).
#[inline(always)]
fn half_sin(q: f64) -> f64 {
    let x = 0.5 * q;
    if x.abs() <= POLYNOMIAL_UP_TO {
        small_sin(x)
    } else {
        libm::sin(x)
    }
}

/// sin(q/2) and cos(q/2).
#[inline(always)]
fn half_sin_cos(q: f64) -> (f64, f64) {
    let x = 0.5 * q;
    if x.abs() <= POLYNOMIAL_UP_TO {
        (small_sin(x), small_cos(x))
    } else {
        libm::sincos(x)
    }
}

/// Whether every half angle of `q` is within [`POLYNOMIAL_UP_TO`] (NaN is not): one branch
/// for a whole batch.
#[inline(always)]
fn all_small(q: &[f64]) -> bool {
    q.iter().fold(true, |ok, v| ok & ((0.5 * v).abs() <= POLYNOMIAL_UP_TO))
}

impl Phi for EuclideanDistance {
    fn value(&self, q: f64) -> f64 {
        // 2(1 − cos q) = 4 sin²(q/2), without the cancellation near 0.
        let s = half_sin(q);
        4.0 * s * s
    }
    fn derivative(&self, q: f64) -> f64 {
        // 2 sin q = 4 sin(q/2) cos(q/2): the value's half angle
        let (s, c) = half_sin_cos(q);
        4.0 * s * c
    }
    fn value_and_derivative(&self, q: f64) -> (f64, f64) {
        let (s, c) = half_sin_cos(q);
        (4.0 * s * s, 4.0 * s * c)
    }
    fn values(&self, q: &[f64], value: &mut [f64]) {
        // the same numbers as `value`; with every half angle small, a loop without
        // branches that runs two joints per instruction (libm's `sin` per joint was ~38
        // instructions with the call)
        if all_small(q) {
            for (v, qi) in value.iter_mut().zip(q) {
                let s = small_sin(0.5 * qi);
                *v = 4.0 * s * s;
            }
        } else {
            for (v, qi) in value.iter_mut().zip(q) {
                *v = self.value(*qi);
            }
        }
    }
    fn values_and_derivatives(&self, q: &[f64], value: &mut [f64], derivative: &mut [f64]) {
        if all_small(q) {
            for ((v, d), qi) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
                let (s, c) = (small_sin(0.5 * qi), small_cos(0.5 * qi));
                (*v, *d) = (4.0 * s * s, 4.0 * s * c);
            }
        } else {
            for ((v, d), qi) in value.iter_mut().zip(derivative.iter_mut()).zip(q) {
                (*v, *d) = self.value_and_derivative(*qi);
            }
        }
    }
    fn name(&self) -> &str {
        "euclidean"
    }
}

/// The two φ of the paper, as a value (for command lines and configuration files).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PhiKind {
    /// φ = q̃² (2).
    PathLength,
    /// φ = 2(1 − cos q̃) (3).
    Euclidean,
}

impl PhiKind {
    /// The φ this names.
    pub fn phi(self) -> &'static dyn Phi {
        match self {
            PhiKind::PathLength => &PathLength,
            PhiKind::Euclidean => &EuclideanDistance,
        }
    }
}

impl PhiKind {
    /// The name used in output and on the command line (`path-length`, `euclidean`).
    pub fn as_str(self) -> &'static str {
        self.phi().name()
    }
}

impl std::str::FromStr for PhiKind {
    type Err = crate::error::MeasuresError;
    /// `path-length` (or `path_length`, `pathlength`) and `euclidean` (or `distance`).
    fn from_str(s: &str) -> crate::error::Result<Self> {
        match s {
            "path-length" | "path_length" | "pathlength" => Ok(PhiKind::PathLength),
            "euclidean" | "distance" => Ok(PhiKind::Euclidean),
            _ => Err(crate::error::MeasuresError::UnknownPhi { name: s.to_string() }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |a − b| in units of b's last place.
    fn ulps(a: f64, b: f64) -> f64 {
        let b_abs = b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / (b_abs.next_up() - b_abs)
    }

    /// The polynomials against libm over their whole range, 2·10⁵ + 1 evenly spread angles
    /// and the ends: within 1 ulp, and the last bit the same for all but 1.75 % (sin) and
    /// 0.3 % (cos) of them (dropping the last Taylor term takes sin to 3 %).
    #[test]
    fn the_polynomials_are_within_one_ulp_of_libm_up_to_a_quarter_turn() {
        let steps = 200_000;
        let (mut worst_sin, mut worst_cos) = (0.0f64, 0.0f64);
        let mut differ = (0usize, 0usize);
        for k in 0..=steps {
            let x = POLYNOMIAL_UP_TO * (2.0 * k as f64 / steps as f64 - 1.0);
            worst_sin = worst_sin.max(ulps(small_sin(x), libm::sin(x)));
            worst_cos = worst_cos.max(ulps(small_cos(x), libm::cos(x)));
            differ.0 += usize::from(small_sin(x) != libm::sin(x));
            differ.1 += usize::from(small_cos(x) != libm::cos(x));
        }
        assert!(differ.0 < steps / 40 && differ.1 < steps / 100, "{differ:?} of {steps} differ");
        assert!(worst_sin <= 1.0 && worst_cos <= 1.0, "sin {worst_sin} ulp, cos {worst_cos} ulp");
    }
}
