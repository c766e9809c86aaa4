//! The [`FailureModel`] trait every failure model implements, [`failed_configuration`],
//! and the input checks the models share. The per-joint reports are in
//! [`crate::status`], the reusable memory in [`crate::scratch`].

use faultline_composite::check::{self, Input};
use faultline_composite::JointErrors;
use faultline_kinematics::Frames;

use crate::error::Result;
use crate::scratch::FailureScratch;

/// A failure mode: gives every joint's error q̃_i (rad or m, actual − desired, about or
/// along +z_{i−1}) and its gradient ∂q̃_i/∂q_j from the desired configuration's frames.
///
/// Implement it to add your own model: fill `out.value[i-1]` and row i−1 of
/// `out.gradient` (row-major n × n) and `ws.status[i-1]` for every joint i, without
/// allocating; call [`FailureScratch::check`] first. The desired configuration is `frames.q()`.
pub trait FailureModel: std::fmt::Debug + Send + Sync {
    /// The model's name for output (`calibration`, `locked`, `free-swinging`, ...).
    fn name(&self) -> &str;

    /// Number of joints n of the chain the model was made for.
    fn dof(&self) -> usize;

    /// Fills `out` with q̃_i and ∇q̃_i for every joint at `frames` (the desired
    /// configuration), and `ws` with each joint's [`Status`](crate::Status). Does not allocate.
    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()>;

    /// A workspace fit for this model: the per-joint reports, and whatever scratch the
    /// model keeps between calls (see [`ModelScratch`](crate::ModelScratch)), so that its first `evaluate` does
    /// not allocate either. The default, for models that keep none, is
    /// [`FailureScratch::new`]`(self.dof())`.
    fn new_scratch(&self) -> FailureScratch {
        FailureScratch::new(self.dof())
    }

    /// [`FailureModel::evaluate`] into freshly allocated output, for one-off use.
    fn joint_errors(&self, frames: &Frames) -> Result<(JointErrors, FailureScratch)> {
        let n = self.dof();
        let mut ws = self.new_scratch();
        let mut out = JointErrors::zeros(n);
        self.evaluate(frames, &mut ws, &mut out)?;
        Ok((out, ws))
    }
}

/// The configuration after the joint at `index` (0..n, joint index+1) fails: `desired`
/// with that entry replaced by its actual value q_i + q̃_i (rad or m), every other joint
/// as desired.
///
/// ```
/// use faultline_composite::JointErrors;
/// use faultline_failures::failed_configuration;
/// let e = JointErrors::new(vec![0.1, 0.2], vec![0.0; 4]).unwrap();
/// assert_eq!(failed_configuration(&[1.0, 1.0], 1, &e).unwrap(), vec![1.0, 1.2]);
/// ```
pub fn failed_configuration(desired: &[f64], index: usize, errors: &JointErrors) -> Result<Vec<f64>> {
    let n = desired.len();
    check::joint_index(index, n)?;
    check::length(Input::JointErrors, n, errors.value.len())?;
    let mut q = desired.to_vec();
    q[index] += errors.value[index];
    Ok(q)
}

/// Checks the shapes of everything a model's `evaluate` receives, and that q is finite.
pub(crate) fn check_inputs(n: usize, frames: &Frames, ws: &FailureScratch, out: &JointErrors) -> Result<()> {
    check_frames(n, frames, ws)?;
    check_joint_errors(n, out)
}

/// Checks the output's shape against n joints.
pub(crate) fn check_joint_errors(n: usize, out: &JointErrors) -> Result<()> {
    check::length(Input::JointErrors, n, out.value.len())?;
    check::length(Input::JointErrorGradient, n * n, out.gradient.len())?;
    Ok(())
}

/// Checks the frames (consistent, finite q, n joints) and the workspace against n joints.
pub(crate) fn check_frames(n: usize, frames: &Frames, ws: &FailureScratch) -> Result<()> {
    check::frames_and_q(frames)?;
    check::length(Input::FramesQ, n, frames.dof())?;
    ws.check(n)
}
