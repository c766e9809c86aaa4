//! Tasks: what the hand must keep while the self-motion moves the rest of the arm — the
//! full tool pose (6 rows), the tool position (3) or the tool position in the base x-y
//! plane (2, for planar arms such as the paper's Sec. V arm).

use faultline_kinematics::{pose_error, Chain, Frames};
use nalgebra::{Isometry3, Matrix6xX, Point3, Vector6};

use crate::error::{check_finite, RedundancyError, Result};

/// Which rows of the tool's 6-vector (position x, y, z; rotation x, y, z; world frame) a task holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskKind {
    /// Tool position and orientation: 6 rows (m, rad).
    Pose,
    /// Tool position: 3 rows (m).
    Position,
    /// Tool position in the base x-y plane: 2 rows (m).
    Plane,
}

impl TaskKind {
    /// The number of task rows m.
    pub fn rows(self) -> usize {
        match self {
            TaskKind::Pose => 6,
            TaskKind::Position => 3,
            TaskKind::Plane => 2,
        }
    }

    /// 1 for the rows the task holds, 0 for the rest (order: px, py, pz, rx, ry, rz).
    pub fn mask(self) -> Vector6<f64> {
        match self {
            TaskKind::Pose => Vector6::repeat(1.0),
            TaskKind::Position => Vector6::new(1.0, 1.0, 1.0, 0.0, 0.0, 0.0),
            TaskKind::Plane => Vector6::new(1.0, 1.0, 0.0, 0.0, 0.0, 0.0),
        }
    }

    /// The lower-case name used in output (`pose`, `position`, `plane`).
    pub fn as_str(self) -> &'static str {
        match self {
            TaskKind::Pose => "pose",
            TaskKind::Position => "position",
            TaskKind::Plane => "plane",
        }
    }
}

/// A task: its kind and the target tool pose (world frame; only the task's rows matter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Task {
    /// Which rows are held.
    pub kind: TaskKind,
    /// The target tool pose in the world frame.
    pub target: Isometry3<f64>,
}

impl Task {
    /// A task of `kind` with an explicit target tool pose (world frame).
    pub fn new(kind: TaskKind, target: Isometry3<f64>) -> Self {
        Task { kind, target }
    }

    /// A task of `kind` whose target is where configuration q puts the tool (the default).
    pub fn at(kind: TaskKind, chain: &Chain, q: &[f64]) -> Result<Self> {
        check_finite("q", q, chain.dof())?;
        let f = Frames::at(chain, q)?;
        Ok(Task { kind, target: *f.tool_pose() })
    }

    /// Checks the target is finite ([`RedundancyError::NonFinite`] otherwise).
    pub fn check(&self) -> Result<()> {
        let t = self.target.translation.vector;
        let r = self.target.rotation.coords;
        let all: [f64; 7] = [t.x, t.y, t.z, r.x, r.y, r.z, r.w];
        check_finite("task target (translation, quaternion)", &all, 7)
    }

    /// The task rows m.
    pub fn rows(&self) -> usize {
        self.kind.rows()
    }

    /// Degrees of redundancy n − m, or [`RedundancyError::NoRedundancy`] when none.
    pub fn redundancy(&self, chain: &Chain) -> Result<usize> {
        self.check()?;
        let (n, m) = (chain.dof(), self.rows());
        if n > m {
            Ok(n - m)
        } else {
            Err(RedundancyError::NoRedundancy { dof: n, rows: m, extra: "" })
        }
    }

    /// The task error e = target − current (position m, then rotation vector rad; world
    /// frame), with the rows outside the task set to zero.
    pub fn error(&self, frames: &Frames) -> Vector6<f64> {
        pose_error(frames.tool_pose(), &self.target).component_mul(&self.kind.mask())
    }

    /// ‖e‖ over the task rows (m and rad mixed, as the task vector is).
    pub fn error_norm(&self, frames: &Frames) -> f64 {
        self.error(frames).norm()
    }

    /// Fills `jac` (6 × n) with the tool's geometric Jacobian (world frame, linear rows
    /// first) with the rows outside the task zeroed. Does not allocate.
    pub fn jacobian_into(&self, frames: &Frames, jac: &mut Matrix6xX<f64>) -> Result<()> {
        let p = Point3::from(frames.tool_pose().translation.vector);
        frames.jacobian_into(frames.dof(), &p, jac)?;
        let mask = self.kind.mask();
        for r in 0..6 {
            if mask[r] == 0.0 {
                jac.row_mut(r).fill(0.0);
            }
        }
        Ok(())
    }

    /// The same task with a new target (world frame).
    pub fn with_target(mut self, target: Isometry3<f64>) -> Self {
        self.target = target;
        self
    }
}
