//! Each joint's error q̃_i and its gradient ∇q̃_i, the input every measure consumes.

use crate::error::{MeasuresError, Result};

/// q̃_i (rad or m, actual − desired) and ∂q̃_i/∂q_j for every joint i of an n-joint chain.
#[derive(Debug, Clone, PartialEq)]
pub struct JointErrors {
    /// q̃_i for joints 1..n (`value[i-1]`), rad or m.
    pub value: Vec<f64>,
    /// ∂q̃_i/∂q_j, row-major n × n: `gradient[(i-1)*n + (j-1)]`.
    pub gradient: Vec<f64>,
}

impl JointErrors {
    /// All errors zero, for n joints.
    pub fn zeros(n: usize) -> Self {
        JointErrors { value: vec![0.0; n], gradient: vec![0.0; n * n] }
    }

    /// The calibration case: a fixed bound per joint with zero gradient (Sec. VI-A).
    /// Bounds are magnitudes; a negative or non-finite one is an error.
    ///
    /// ```
    /// let e = faultline_measures::JointErrors::calibration(&[0.1, 0.1]).unwrap();
    /// assert_eq!(e.gradient_of(1), &[0.0, 0.0]);
    /// ```
    pub fn calibration(bounds: &[f64]) -> Result<Self> {
        for (i, &b) in bounds.iter().enumerate() {
            if !b.is_finite() {
                return Err(MeasuresError::NonFinite { joint: i + 1, what: "bound", value: b });
            }
            if b < 0.0 {
                return Err(MeasuresError::NegativeBound { joint: i + 1, value: b });
            }
        }
        let n = bounds.len();
        Ok(JointErrors { value: bounds.to_vec(), gradient: vec![0.0; n * n] })
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.value.len()
    }

    /// ∇q̃_i as a slice of n values, for joint `i` in 1..n.
    pub fn gradient_of(&self, i: usize) -> &[f64] {
        let n = self.dof();
        &self.gradient[(i - 1) * n..i * n]
    }

    /// Checks the shape (n values, n² gradient entries) and that the n values are finite,
    /// in O(n): all the values-only measures need.
    pub fn check_values(&self, n: usize) -> Result<()> {
        if self.value.len() != n {
            return Err(MeasuresError::WrongLength {
                what: "joint errors",
                expected: n,
                got: self.value.len(),
            });
        }
        if self.gradient.len() != n * n {
            return Err(MeasuresError::WrongLength {
                what: "joint-error gradient",
                expected: n * n,
                got: self.gradient.len(),
            });
        }
        for (i, &v) in self.value.iter().enumerate() {
            if !v.is_finite() {
                return Err(MeasuresError::NonFinite { joint: i + 1, what: "joint error", value: v });
            }
        }
        Ok(())
    }

    /// Checks the shape and that every value and gradient entry is finite, in O(n²).
    pub fn check(&self, n: usize) -> Result<()> {
        self.check_values(n)?;
        for (idx, &v) in self.gradient.iter().enumerate() {
            if !v.is_finite() {
                return Err(MeasuresError::NonFinite {
                    joint: idx / n + 1,
                    what: "joint-error gradient",
                    value: v,
                });
            }
        }
        Ok(())
    }
}
