//! The settings of gradient projection and their check.

use crate::error::{RedundancyError, Result};
use crate::linalg::DampingSchedule;
use crate::optimum::Direction;

/// Settings of [`optimize`](crate::optimize).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GpOptions {
    /// Best (minimise) or worst (maximise).
    pub direction: Direction,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Absolute tolerance on the projected gradient ‖(I − J⁺J)∇f‖ (f per rad), times
    /// min(1, |f(start)|): a cost far below 1 (a millimetre arm's δ̂ ≈ 10⁻¹⁰) is not
    /// "converged" at its start.
    pub gradient_tolerance: f64,
    /// Relative tolerance on the projected gradient, times ‖∇f‖; converged below the larger.
    pub relative_gradient_tolerance: f64,
    /// Task error kept after every step (m and rad).
    pub task_tolerance: f64,
    /// First step length ‖Δq‖ (rad or m).
    pub initial_step: f64,
    /// Largest step length ‖Δq‖ (rad or m).
    pub max_step: f64,
    /// Smallest step length before `Stalled`.
    pub min_step: f64,
    /// Armijo constant c: a step must reduce sign·f by c · step · ‖projected gradient‖.
    pub armijo: f64,
    /// `Singular` when σ_min of the task Jacobian falls below this (m/rad or 1), times the
    /// chain's [`faultline_kinematics::Chain::length_scale`] in m for arms smaller than 1 m
    /// (so a millimetre arm is not called singular for being small).
    pub singular_tolerance: f64,
    /// Damping of the Newton re-projection and of J⁺ẋ.
    pub damping: DampingSchedule,
    /// Reduced-Newton steps after the first-order iterations end without a saturated joint
    /// (0: none). Each uses the criterion's Hessian (n gradient evaluations by default) and
    /// pseudo-inverts the reduced Hessian NᵀHN over its well-conditioned eigen-directions
    /// (|μ| > 1e-8 max|μ|), so it also converges onto degenerate optima such as the
    /// paper's Sec. VII, where first-order steps crawl.
    pub newton_polish: usize,
}

impl Default for GpOptions {
    fn default() -> Self {
        GpOptions {
            direction: Direction::Best,
            max_iterations: 2000,
            gradient_tolerance: 1e-10,
            relative_gradient_tolerance: 1e-8,
            task_tolerance: 1e-11,
            initial_step: 0.05,
            max_step: 0.5,
            min_step: 1e-13,
            armijo: 1e-4,
            singular_tolerance: 1e-6,
            damping: DampingSchedule::default(),
            newton_polish: 0,
        }
    }
}

impl GpOptions {
    /// Errors unless every length and tolerance is finite and in range.
    pub(super) fn check(&self) -> Result<()> {
        let positive = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(RedundancyError::InvalidOption { name, value: v, reason: "must be finite and positive" })
            }
        };
        positive("task_tolerance", self.task_tolerance)?;
        positive("initial_step", self.initial_step)?;
        positive("max_step", self.max_step)?;
        positive("min_step", self.min_step)?;
        for (name, v) in [
            ("gradient_tolerance", self.gradient_tolerance),
            ("relative_gradient_tolerance", self.relative_gradient_tolerance),
            ("armijo", self.armijo),
            ("singular_tolerance", self.singular_tolerance),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(RedundancyError::InvalidOption {
                    name,
                    value: v,
                    reason: "must be finite and non-negative",
                });
            }
        }
        Ok(())
    }
}
