//! The free-swinging model's entry points: every joint with its gradient
//! ([`FailureModel::evaluate`]), the values alone ([`FreeSwinging::values`]), and one joint
//! alone ([`FreeSwinging::settle_one`]).

use faultline_composite::check::{self, Input};
use faultline_composite::{outboard_mass_moments, JointErrors, OutboardMass};
use faultline_kinematics::vector::vectorized;
use faultline_kinematics::Frames;

use super::model::FreeSwinging;
use super::scratch::FreeSwingingScratch;
use super::swing::JointInputs;
use crate::error::{FailuresError, Result};
use crate::model::{check_frames, check_joint_errors, FailureModel};
use crate::scratch::FailureScratch;
use crate::status::Status;

impl FreeSwinging {
    /// Only the values q̃_i (rad or m) for every joint, in O(n), into `value` (n
    /// entries), with each joint's status in `ws` and gravity load in its [`FreeSwingingScratch`]; no gradient.
    pub fn values(&self, frames: &Frames, ws: &mut FailureScratch, value: &mut [f64]) -> Result<()> {
        let n = self.dof();
        let (status, scratch) = self.prepare(frames, ws)?;
        check::length(Input::JointErrors, n, value.len())?;
        for (i, v) in value.iter_mut().enumerate() {
            let swing = self.swing(&self.joint(frames, &scratch.outboard, i), i)?;
            *v = swing.value;
            status[i] = swing.status;
            scratch.gravity_load[i] = swing.load;
        }
        Ok(())
    }

    /// One joint alone, in O(n) time and memory: q̃_i of the joint at `index` (0..n, joint
    /// index+1; rad or m) returned, ∇q̃_i into `row` (n entries), its status and gravity
    /// load in `ws` — what [`FailureModel::evaluate`] gives for that joint without its
    /// n × n gradient (a `settle` of one joint on a long chain).
    ///
    /// ```
    /// use faultline_failures::{FailureModel, FreeSwinging, FailureScratch};
    /// use faultline_kinematics::{dh_chain, DhLink, Frames};
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let bob = Moments::from_inertial(1.0, Vector3::new(-0.5, 0.0, 0.0), Matrix3::zeros());
    /// let model = FreeSwinging::new(&chain, vec![Moments::default(), bob], Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// let frames = Frames::at(&chain, &[0.0]).unwrap();
    /// let (mut ws, mut row) = (FailureScratch::new(1), vec![0.0]);
    /// let value = model.settle_one(&frames, &mut ws, 0, &mut row).unwrap();
    /// let (all, _) = model.joint_errors(&frames).unwrap();
    /// assert_eq!((value, row[0]), (all.value[0], all.gradient[0]));
    /// ```
    pub fn settle_one(
        &self,
        frames: &Frames,
        ws: &mut FailureScratch,
        index: usize,
        row: &mut [f64],
    ) -> Result<f64> {
        let n = self.dof();
        check::joint_index(index, n)?;
        check::length(Input::JointErrorGradient, n, row.len())?;
        let (status, scratch) = self.prepare(frames, ws)?;
        row.fill(0.0);
        let swing = self.swing(&self.joint(frames, &scratch.outboard, index), index)?;
        status[index] = swing.status;
        scratch.gravity_load[index] = swing.load;
        if let Some(slope) = swing.stop_slope {
            row[index] = slope;
        } else if swing.status == Status::Settled {
            self.settled_row(frames, &scratch.outboard, index, swing.sk, row);
        }
        if let Some(&v) = row.iter().find(|v| !v.is_finite()) {
            return Err(FailuresError::NonFiniteResult { joint: index + 1, gradient: true, value: v });
        }
        Ok(swing.value)
    }

    /// Checks the inputs' shapes, resets the reports and fills the outboard pass; returns the
    /// reports and the model's scratch (made in `ws` on its first use there).
    fn prepare<'w>(
        &self,
        frames: &Frames,
        ws: &'w mut FailureScratch,
    ) -> Result<(&'w mut [Status], &'w mut FreeSwingingScratch)> {
        let n = self.dof();
        check_frames(n, frames, ws)?;
        ws.reset();
        let (status, scratch) = ws.parts(|| FreeSwingingScratch::new(n));
        scratch.gravity_load.fill(0.0);
        // the moments were checked once, by `new` (every constructor's way in)
        outboard_mass_moments(frames, &self.moments, &mut scratch.outboard)?;
        Ok((status, scratch))
    }

    /// What [`FreeSwinging::swing`] reads of joint i (0-based), by indexing: for the
    /// one-joint callers (the all-joint loop zips the same inputs instead).
    fn joint(&self, frames: &Frames, outboard: &[OutboardMass], i: usize) -> JointInputs {
        JointInputs::new(
            self.failed[i],
            self.limits[i],
            &outboard[i],
            &frames.axes()[i],
            frames.q()[i],
            frames.kinds()[i],
        )
    }
}

impl FailureModel for FreeSwinging {
    fn name(&self) -> &str {
        "free-swinging"
    }

    fn dof(&self) -> usize {
        self.failed.len()
    }

    fn new_scratch(&self) -> FailureScratch {
        let n = self.dof();
        FailureScratch::with_model_scratch(n, FreeSwingingScratch::new(n))
    }

    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()> {
        let n = self.dof();
        let (status, scratch) = self.prepare(frames, ws)?; // checks the frames and the workspace
        check_joint_errors(n, out)?;
        out.gradient.fill(0.0);
        // compiled for the CPU's widest vector instructions, the swings and rows with it
        vectorized(
            #[inline(always)]
            || self.errors_and_rows(frames, status, scratch, out),
        )?;
        if faultline_composite::check::all_finite(&out.gradient) {
            return Ok(());
        }
        if let Some(idx) = faultline_composite::check::first_non_finite(&out.gradient) {
            return Err(FailuresError::NonFiniteResult {
                joint: idx / n.max(1) + 1,
                gradient: true,
                value: out.gradient[idx],
            });
        }
        Ok(())
    }
}
