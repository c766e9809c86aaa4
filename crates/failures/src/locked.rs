//! Locked failures: a joint stuck at a value while the others follow a desired trajectory.

use faultline_composite::check::{self, InputError, Quantity};
use faultline_composite::JointErrors;
use faultline_kinematics::Frames;

use crate::error::Result;
use crate::model::{check_inputs, FailureModel};
use crate::scratch::FailureScratch;
use crate::status::Status;

/// Some joints locked at fixed values: q̃_i = locked_i − q_i (rad or m, no wrapping) and
/// ∂q̃_i/∂q_j = −δ_ij for a locked joint i; q̃_i = 0 and ∇q̃_i = 0 for a free one.
#[derive(Debug, Clone, PartialEq)]
pub struct Locked {
    locked: Vec<Option<f64>>,
}

impl Locked {
    /// One entry per joint: `Some(value)` (rad or m) for a locked joint, `None` for a free one.
    ///
    /// ```
    /// use faultline_failures::{FailureModel, Locked};
    /// let model = Locked::new(vec![None, Some(0.5), None]).unwrap();
    /// assert_eq!(model.dof(), 3);
    /// ```
    pub fn new(locked: Vec<Option<f64>>) -> Result<Self> {
        for (i, v) in locked.iter().enumerate() {
            if let Some(v) = *v {
                let (quantity, joint, value) = (Quantity::LockedValue, i + 1, v);
                if !v.is_finite() {
                    return Err(InputError::NonFinite { quantity, joint, value }.into());
                }
                if v.abs() > check::MAX_JOINT_VALUE {
                    return Err(InputError::TooLarge {
                        quantity,
                        joint,
                        value,
                        limit: check::MAX_JOINT_VALUE,
                    }
                    .into());
                }
            }
        }
        Ok(Locked { locked })
    }

    /// The joint at `index` (0..n, joint index+1) of an n-joint chain locked at `value`
    /// (rad or m), the others free.
    ///
    /// ```
    /// let model = faultline_failures::Locked::single(3, 1, 0.5).unwrap();
    /// assert_eq!(model.locked(), &[None, Some(0.5), None]);
    /// ```
    pub fn single(n: usize, index: usize, value: f64) -> Result<Self> {
        check::joint_index(index, n)?;
        let mut locked = vec![None; n];
        locked[index] = Some(value);
        Locked::new(locked)
    }

    /// The locked values, `locked()[i-1]` for joint i (`None` = free).
    pub fn locked(&self) -> &[Option<f64>] {
        &self.locked
    }
}

impl FailureModel for Locked {
    fn name(&self) -> &str {
        "locked"
    }

    fn dof(&self) -> usize {
        self.locked.len()
    }

    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()> {
        let n = self.dof();
        check_inputs(n, frames, ws, out)?;
        ws.reset();
        out.gradient.fill(0.0);
        for (i, locked) in self.locked.iter().enumerate() {
            match *locked {
                Some(v) => {
                    out.value[i] = v - frames.q()[i];
                    out.gradient[i * n + i] = -1.0;
                    ws.status[i] = Status::Locked;
                }
                None => {
                    out.value[i] = 0.0;
                    ws.status[i] = Status::Healthy;
                }
            }
        }
        Ok(())
    }
}
