//! The vector instructions the hot loops are compiled for, chosen at run time: every
//! forward-kinematics and backward pass runs inside [`vectorized`], which hands it to the
//! widest instruction set this CPU has (pulp's dispatch: AVX2 on an x86-64 that has it,
//! else the build's baseline, SSE2). The arithmetic is the same IEEE operations in the same
//! order either way — Rust never fuses a multiply and an add on its own — so the numbers are
//! the same to the last bit on every machine; only the registers are wider (the Panda's
//! forward kinematics 154 → 139 ns, its all-joint δ̂ 147 → 126 ns on an AMD EPYC guest).

use std::cell::Cell;
use std::sync::OnceLock;

use pulp::Arch;

thread_local! {
    /// Whether [`scalar`] is running on this thread.
    static SCALAR: Cell<bool> = const { Cell::new(false) };
}

/// The widest instruction set this CPU has, detected once per process.
fn best() -> Arch {
    static BEST: OnceLock<Arch> = OnceLock::new();
    *BEST.get_or_init(Arch::new)
}

/// The instruction set [`vectorized`] compiles for on this thread now: `"x86-64-v3"` (AVX2
/// and FMA, on an x86-64 that has them), `"baseline"` (the build's own: SSE2 on x86-64, or
/// inside [`scalar`]) or, on other architectures, `"simd"` (pulp's choice there).
///
/// ```
/// use faultline_kinematics::vector::{instruction_set, scalar};
/// assert!(["x86-64-v3", "baseline", "simd"].contains(&instruction_set()));
/// assert_eq!(scalar(instruction_set), "baseline");
/// ```
pub fn instruction_set() -> &'static str {
    match arch() {
        Arch::Scalar => "baseline",
        #[allow(unreachable_patterns)]
        _ if cfg!(any(target_arch = "x86_64", target_arch = "x86")) => "x86-64-v3",
        #[allow(unreachable_patterns)]
        _ => "simd",
    }
}

/// The instruction set for this thread now: [`Arch::Scalar`] inside [`scalar`], else the best.
#[inline(always)]
fn arch() -> Arch {
    if SCALAR.with(Cell::get) {
        Arch::Scalar
    } else {
        best()
    }
}

/// Runs `f` compiled for the widest vector instruction set this CPU has (the baseline one
/// inside [`scalar`]); what `f` inlines is compiled for it too, what it calls out of line is
/// not. The same numbers as `f()`, bit for bit.
///
/// ```
/// use faultline_kinematics::vector::vectorized;
/// let v = [1.0, 2.0, 3.0, 4.0];
/// assert_eq!(vectorized(|| v.iter().map(|x| x * x).sum::<f64>()), 30.0);
/// ```
#[inline(always)]
pub fn vectorized<R>(f: impl FnOnce() -> R) -> R {
    arch().dispatch(f)
}

/// Runs `f` with every [`vectorized`] call on this thread inside it compiled for the
/// build's baseline instruction set: to compare the two, or to rule the wide one out.
///
/// ```
/// use faultline_kinematics::vector::{scalar, vectorized};
/// let wide = vectorized(|| 0.1f64 * 3.0 + 0.7);
/// assert_eq!(scalar(|| vectorized(|| 0.1f64 * 3.0 + 0.7)).to_bits(), wide.to_bits());
/// ```
pub fn scalar<R>(f: impl FnOnce() -> R) -> R {
    /// Puts the flag back as it was when dropped, on return or unwinding.
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            SCALAR.with(|s| s.set(self.0));
        }
    }
    let _restore = Restore(SCALAR.with(|s| s.replace(true)));
    f()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `scalar` puts the flag back as it found it: nested, and when `f` panics.
    #[test]
    fn scalar_restores_the_flag_nested_and_on_panic() {
        assert!(!SCALAR.with(Cell::get));
        scalar(|| {
            scalar(|| assert!(SCALAR.with(Cell::get)));
            assert!(SCALAR.with(Cell::get), "the inner scalar cleared the outer one's flag");
        });
        assert!(!SCALAR.with(Cell::get));
        let panicked = std::panic::catch_unwind(|| scalar(|| panic!("inside scalar")));
        assert!(panicked.is_err());
        assert!(!SCALAR.with(Cell::get), "a panic inside scalar left the flag set");
    }

    /// On an x86-64 with AVX2 and FMA the wide set is the one chosen (pulp's x86-64-v3 also
    /// asks for BMI1/2, LZCNT and the SSE levels, which every AVX2 CPU has).
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn an_avx2_cpu_gets_the_wide_instructions() {
        let wide = ["avx2", "fma", "bmi1", "bmi2", "lzcnt", "popcnt", "sse4.2"];
        let has = |f: &str| match f {
            "avx2" => std::arch::is_x86_feature_detected!("avx2"),
            "fma" => std::arch::is_x86_feature_detected!("fma"),
            "bmi1" => std::arch::is_x86_feature_detected!("bmi1"),
            "bmi2" => std::arch::is_x86_feature_detected!("bmi2"),
            "lzcnt" => std::arch::is_x86_feature_detected!("lzcnt"),
            "popcnt" => std::arch::is_x86_feature_detected!("popcnt"),
            _ => std::arch::is_x86_feature_detected!("sse4.2"),
        };
        let expected = if wide.iter().all(|f| has(f)) { "x86-64-v3" } else { "baseline" };
        eprintln!("instruction set: {}", instruction_set());
        assert_eq!(instruction_set(), expected);
    }
}
