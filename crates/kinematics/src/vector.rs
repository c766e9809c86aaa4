//! The vector instructions the hot loops are compiled for, chosen at run time: forward
//! kinematics, every backward pass, the gradient rows and the free-swinging model's rows run
//! inside [`vectorized`](crate::vector::vectorized), which hands them to the widest instruction set this CPU has
//! (pulp's dispatch, detected once, at first use: AVX2 and FMA on an x86-64 that has them,
//! else the build's baseline, SSE2). The arithmetic is the same IEEE operations in the same
//! order either way — Rust never fuses a multiply and an add on its own, and what is
//! correctly rounded (sqrt, fma) is so in both — so the numbers are the same to the last
//! bit on every machine; only the registers are wider (the speed-up: docs/performance.md).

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
/// inside [`scalar`]) or, on other architectures (32-bit x86 included), `"simd"` (pulp's
/// choice there).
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
        _ if cfg!(target_arch = "x86_64") => "x86-64-v3",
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
/// build's baseline instruction set: to compare the two, or to rule the wide one out. The
/// flag is this thread's: work `f` hands to other threads (the gradient rows of a chain of
/// `PARALLEL_FROM` joints or more, on rayon's pool) still runs wide.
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

    /// On an x86-64 with every feature of pulp's x86-64-v3 (AVX2, FMA, BMI1/2, LZCNT and the
    /// SSE levels) the wide set is the one chosen, and the baseline one otherwise.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn an_avx2_cpu_gets_the_wide_instructions() {
        use std::arch::is_x86_feature_detected as has;
        // pulp 0.21's V3: every feature it asks for
        let wide = [
            has!("sse3"),
            has!("ssse3"),
            has!("sse4.1"),
            has!("sse4.2"),
            has!("popcnt"),
            has!("fxsr"),
            has!("avx"),
            has!("avx2"),
            has!("bmi1"),
            has!("bmi2"),
            has!("fma"),
            has!("lzcnt"),
        ];
        let expected = if wide.iter().all(|&f| f) { "x86-64-v3" } else { "baseline" };
        eprintln!("instruction set: {}", instruction_set());
        assert_eq!(instruction_set(), expected);
    }
}
