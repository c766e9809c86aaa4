//! Each joint's error q̃_i and its gradient ∇q̃_i: what a failure model writes and a
//! measure reads.
//!
//! It lives here, below both `faultline-failures` (which produces it) and
//! `faultline-measures` (which consumes it), so that neither of those sibling crates
//! depends on the other and each is usable alone.

use crate::check::{self, Input, Quantity, Result};

/// q̃_i (rad or m, actual − desired, about or along joint i's axis) and ∂q̃_i/∂q_j for
/// every joint of an n-joint chain.
#[derive(Debug, Clone, PartialEq)]
pub struct JointErrors {
    /// q̃ per joint, n values: joint i's at `[i-1]` (rad or m).
    pub value: Vec<f64>,
    /// ∂q̃_i/∂q_j, row-major n × n: joint i's row at `[(i-1)*n .. i*n]`, entry j−1 in it
    /// (per rad or per m of q_j).
    pub gradient: Vec<f64>,
}

impl JointErrors {
    /// All errors and gradients zero, for n joints.
    ///
    /// ```
    /// let e = faultline_composite::JointErrors::zeros(2);
    /// assert_eq!(e.gradient.len(), 4);
    /// ```
    pub fn zeros(n: usize) -> Self {
        JointErrors { value: vec![0.0; n], gradient: vec![0.0; n * n] }
    }

    /// From values and an n × n row-major gradient, checked: shapes agree and every entry
    /// is finite.
    ///
    /// ```
    /// use faultline_composite::JointErrors;
    /// let e = JointErrors::new(vec![0.1, 0.0], vec![0.0, 0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(e.gradient_row(1), &[1.0, 0.0]);
    /// assert!(JointErrors::new(vec![f64::NAN], vec![0.0]).is_err());
    /// ```
    pub fn new(value: Vec<f64>, gradient: Vec<f64>) -> Result<Self> {
        let e = JointErrors { value, gradient };
        e.check(e.dof())?;
        Ok(e)
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.value.len()
    }

    /// ∇q̃ of the joint at `index` (0..n, joint index+1): n values, ∂q̃/∂q_j at `[j-1]`.
    /// Panics if `index` ≥ n, like slice indexing.
    #[inline]
    pub fn gradient_row(&self, index: usize) -> &[f64] {
        let n = self.dof();
        &self.gradient[index * n..(index + 1) * n]
    }

    /// Checks the shape (n values, n² gradient entries) and that the n values are finite,
    /// in O(n): all that the values-only measures need.
    pub fn check_values(&self, n: usize) -> Result<()> {
        check::length(Input::JointErrors, n, self.value.len())?;
        check::length(Input::JointErrorGradient, n * n, self.gradient.len())?;
        check::finite(Quantity::JointError, &self.value, None)
    }

    /// Checks the shape and that every value and gradient entry is finite, in O(n²).
    pub fn check(&self, n: usize) -> Result<()> {
        self.check_values(n)?;
        check::finite(Quantity::JointErrorGradient, &self.gradient, Some(n))
    }
}
