//! Costs over several anticipated failures: f = Σ_i w_i δ̂_i (Sec. V's f_δ with w = 1).

use faultline_composite::check::{self, Input, Quantity};

use crate::error::Result;
use crate::scratch::Measures;

/// f = Σ w_i m_i and ∇f = Σ w_i ∇m_i over the joints' measures (δ̂_i or o_i(Ω_k));
/// writes ∇f into `gradient` (n values, reused) and returns f. `weights[i-1]` is joint
/// i's weight (dimensionless).
pub fn weighted_cost(weights: &[f64], measures: &Measures, gradient: &mut [f64]) -> Result<f64> {
    let n = measures.value.len();
    measures.check(n)?;
    check::length(Input::Weights, n, weights.len())?;
    check::length(Input::Gradient, n, gradient.len())?;
    check::finite(Quantity::Weight, weights, None)?;
    gradient.fill(0.0);
    let mut f = 0.0;
    for (i, &w) in weights.iter().enumerate() {
        f += w * measures.value[i];
        for (g, d) in gradient.iter_mut().zip(measures.gradient_row(i)) {
            *g += w * d;
        }
    }
    Ok(f)
}
