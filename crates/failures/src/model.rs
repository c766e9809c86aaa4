//! The [`FailureModel`] trait every failure model implements, its reusable [`FailureScratch`],
//! and the per-joint [`Status`] a model reports beside q̃_i.

use faultline_composite::check::{self, Input};
use faultline_composite::{JointErrors, OutboardMass};
use faultline_kinematics::Frames;

use crate::error::Result;
use crate::free_swinging::SettledColumns;

/// Which joint stop a free-swinging joint came to rest against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The lower limit (q̃ = lower − q_i ≤ 0).
    Lower,
    /// The upper limit (q̃ = upper − q_i ≥ 0).
    Upper,
}

/// Why gravity exerts no torque (revolute) or force (prismatic) on a free-swinging joint.
///
/// In every neutral case the model returns q̃_i = 0 and ∇q̃_i = 0: the failed joint has no
/// preferred rest value (any value is an equilibrium), so "it stays where it is" is the
/// only choice that does not invent a direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Neutral {
    /// The gravity vector is zero.
    NoGravity,
    /// The links outboard of the joint have no mass (U_i = 0).
    NoMass,
    /// Revolute joint whose axis is parallel to gravity (|ĝ_⊥| within tolerance of 0).
    AxisAlongGravity,
    /// Revolute joint whose outboard centre of mass lies on its axis (|c_⊥| within
    /// tolerance of 0, relative to the outboard links' RMS distance from the axis point).
    CentreOnAxis,
    /// Prismatic joint whose axis is horizontal (|ĝ·z| within tolerance of 0).
    AxisHorizontal,
}

/// What a failure model found for one joint, beside its q̃_i and ∇q̃_i.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The model does not fail this joint: q̃_i = 0, ∇q̃_i = 0.
    Healthy,
    /// Calibration: q̃_i is a fixed bound, ∇q̃_i = 0.
    Bounded,
    /// Locked: q̃_i = locked − q_i, ∂q̃_i/∂q_j = −δ_ij.
    Locked,
    /// Free-swinging, at rest with the outboard centre of mass at its lowest point.
    Settled,
    /// Free-swinging, stopped at a joint limit on the way: q̃_i = limit − q_i,
    /// ∂q̃_i/∂q_j = −δ_ij (q̃_i = 0 with that slope when q_i is exactly at the stop; q̃_i = 0
    /// and ∇q̃_i = 0 when q_i is strictly beyond it, pressed against it).
    Stop(Stop),
    /// Free-swinging with no gravity drive: q̃_i = 0, ∇q̃_i = 0.
    Neutral(Neutral),
}

impl Status {
    /// Whether a free-swinging joint stopped at a joint limit.
    pub fn hit_stop(&self) -> bool {
        matches!(self, Status::Stop(_))
    }
    /// Whether a free-swinging joint is neutral (no gravity drive, q̃ = 0 by convention).
    pub fn is_neutral(&self) -> bool {
        matches!(self, Status::Neutral(_))
    }
    /// A short lower-case name for output (`healthy`, `bounded`, `locked`, `settled`,
    /// `stop-lower`, `stop-upper`, `neutral-...`).
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Healthy => "healthy",
            Status::Bounded => "bounded",
            Status::Locked => "locked",
            Status::Settled => "settled",
            Status::Stop(Stop::Lower) => "stop-lower",
            Status::Stop(Stop::Upper) => "stop-upper",
            Status::Neutral(Neutral::NoGravity) => "neutral-no-gravity",
            Status::Neutral(Neutral::NoMass) => "neutral-no-mass",
            Status::Neutral(Neutral::AxisAlongGravity) => "neutral-axis-along-gravity",
            Status::Neutral(Neutral::CentreOnAxis) => "neutral-centre-on-axis",
            Status::Neutral(Neutral::AxisHorizontal) => "neutral-axis-horizontal",
        }
    }
}

/// Reusable scratch memory and per-joint reports of a failure model for one n-joint chain;
/// made once with [`FailureScratch::new`], refilled by every [`FailureModel::evaluate`] without
/// allocating.
#[derive(Debug, Clone, PartialEq)]
pub struct FailureScratch {
    /// Outboard mass, first moment and polar moment of the physical moments, `outboard[i-1]`
    /// about joint i's axis point (world axes; kg, kg·m, kg·m²). Filled by the free-swinging
    /// model only.
    pub outboard: Vec<OutboardMass>,
    /// What the model found for each joint, `status[i-1]` for joint i.
    pub status: Vec<Status>,
    /// Free-swinging only: the amplitude of gravity's drive on joint i — the largest
    /// gravity torque over a turn, U_i·|c_⊥|·|g_⊥| (N·m), for a revolute joint; the
    /// gravity force along the axis, U_i·|g·z| (N), for a prismatic one; 0 otherwise. A
    /// small value beside [`Status::Settled`] means near-neutral (large ∇q̃_i).
    pub gravity_load: Vec<f64>,
    /// Free-swinging only: what every settled row reads of each joint.
    pub(crate) settled: SettledColumns,
}

impl FailureScratch {
    /// Scratch memory for an n-joint chain, every joint [`Status::Healthy`].
    ///
    /// ```
    /// let ws = faultline_failures::FailureScratch::new(3);
    /// assert_eq!(ws.dof(), 3);
    /// ```
    pub fn new(n: usize) -> Self {
        FailureScratch {
            outboard: vec![OutboardMass::ZERO; n],
            status: vec![Status::Healthy; n],
            gravity_load: vec![0.0; n],
            settled: SettledColumns::new(n),
        }
    }

    /// Number of joints n this scratch serves.
    pub fn dof(&self) -> usize {
        self.status.len()
    }

    /// The status of the joint at `index` (0..n, joint index+1), or an error when it
    /// does not exist.
    pub fn status_of(&self, index: usize) -> Result<Status> {
        check::joint_index(index, self.dof())?;
        Ok(self.status[index])
    }

    /// Checks that this scratch was made for an n-joint chain (Pinocchio's
    /// `checkData`); every model's `evaluate` calls it at the door.
    ///
    /// ```
    /// let ws = faultline_failures::FailureScratch::new(3);
    /// assert!(ws.check(3).is_ok() && ws.check(4).is_err());
    /// ```
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::Scratch, n, self.status.len())?;
        check::length(Input::Scratch, n, self.outboard.len())?;
        check::length(Input::Scratch, n, self.gravity_load.len())?;
        check::length(Input::Scratch, n, self.settled.len())?;
        Ok(())
    }

    pub(crate) fn reset(&mut self) {
        self.status.fill(Status::Healthy);
        self.gravity_load.fill(0.0);
    }
}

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
    /// configuration), and `ws` with each joint's [`Status`]. Does not allocate.
    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()>;

    /// [`FailureModel::evaluate`] into freshly allocated output, for one-off use.
    fn joint_errors(&self, frames: &Frames) -> Result<(JointErrors, FailureScratch)> {
        let n = self.dof();
        let mut ws = FailureScratch::new(n);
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

/// Checks the frames (consistent, finite q, n joints) and the scratch against n joints.
pub(crate) fn check_frames(n: usize, frames: &Frames, ws: &FailureScratch) -> Result<()> {
    check::frames_and_q(frames)?;
    check::length(Input::FramesQ, n, frames.dof())?;
    ws.check(n)
}
