//! Costs over several anticipated failures: f = Σ_i w_i δ̂_i (Sec. V's f_δ with w = 1).

use crate::error::{MeasuresError, Result};
use crate::multi::Measures;

/// A cost value and its gradient over q (n values).
#[derive(Debug, Clone, PartialEq)]
pub struct Cost {
    /// f, in the measures' unit.
    pub value: f64,
    /// ∂f/∂q_j for j = 1..n.
    pub gradient: Vec<f64>,
}

/// f = Σ w_i m_i and ∇f = Σ w_i ∇m_i over the joints' measures (δ̂_i or o_i(Ω_k));
/// writes ∇f into `gradient` (n values, reused) and returns f.
pub fn weighted_cost(weights: &[f64], measures: &Measures, gradient: &mut [f64]) -> Result<f64> {
    let n = measures.value.len();
    if weights.len() != n {
        return Err(MeasuresError::WrongLength { what: "weights", expected: n, got: weights.len() });
    }
    if gradient.len() != n {
        return Err(MeasuresError::WrongLength { what: "cost gradient", expected: n, got: gradient.len() });
    }
    for (i, &w) in weights.iter().enumerate() {
        if !w.is_finite() {
            return Err(MeasuresError::NonFinite { joint: i + 1, what: "weight", value: w });
        }
    }
    gradient.fill(0.0);
    let mut f = 0.0;
    for (i, &w) in weights.iter().enumerate() {
        f += w * measures.value[i];
        for (g, d) in gradient.iter_mut().zip(measures.gradient_of(i + 1)) {
            *g += w * d;
        }
    }
    Ok(f)
}
