//! Calibration failures (Sec. VI-A): a fixed bound on a possibly time-varying joint error.

use faultline_composite::check::{self, Quantity};
use faultline_composite::JointErrors;
use faultline_kinematics::Frames;

use crate::error::Result;
use crate::model::{check_inputs, FailureModel};
use crate::scratch::FailureScratch;
use crate::status::Status;

/// q̃_i = B_i, a fixed non-negative bound per joint (rad or m), with ∇q̃_i = 0: the one
/// calibration model of the workspace.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    bounds: Vec<f64>,
}

impl Calibration {
    /// One bound per joint (rad or m); each must be finite and non-negative.
    ///
    /// ```
    /// use faultline_failures::{Calibration, FailureModel};
    /// let model = Calibration::new(vec![0.1, 0.1, 0.05]).unwrap();
    /// assert_eq!(model.dof(), 3);
    /// ```
    pub fn new(bounds: Vec<f64>) -> Result<Self> {
        check::magnitudes(Quantity::CalibrationBound, &bounds)?;
        Ok(Calibration { bounds })
    }

    /// The same bound (rad or m) for each of n joints.
    ///
    /// ```
    /// let model = faultline_failures::Calibration::uniform(7, 0.1).unwrap();
    /// assert_eq!(model.bounds(), &[0.1; 7]);
    /// ```
    pub fn uniform(n: usize, bound: f64) -> Result<Self> {
        Calibration::new(vec![bound; n])
    }

    /// The bounds, `bounds()[i-1]` for joint i (rad or m).
    pub fn bounds(&self) -> &[f64] {
        &self.bounds
    }
}

impl FailureModel for Calibration {
    fn name(&self) -> &str {
        "calibration"
    }

    fn dof(&self) -> usize {
        self.bounds.len()
    }

    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()> {
        check_inputs(self.dof(), frames, ws, out)?;
        ws.reset();
        out.value.copy_from_slice(&self.bounds);
        out.gradient.fill(0.0);
        ws.status.fill(Status::Bounded);
        Ok(())
    }
}
