//! Tasks from values: the kind by name (`pose`, `position`, `plane`), a target tool pose from
//! a position and an orientation (roll-pitch-yaw, a rotation matrix, or none), and the task
//! at an explicit target or where the start configuration puts the tool.

use faultline_kinematics::Chain;
use faultline_redundancy::{Task, TaskKind};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};

use crate::error::{Error, Result};

/// The task kind of its name: `pose` (6 rows), `position` (3) or `plane` (x, y: 2).
pub fn task_kind(name: &str) -> Result<TaskKind> {
    match name {
        "pose" => Ok(TaskKind::Pose),
        "position" => Ok(TaskKind::Position),
        "plane" => Ok(TaskKind::Plane),
        other => Err(Error::UnknownName {
            what: "task",
            name: other.to_string(),
            expected: "pose, position or plane",
        }),
    }
}

/// A target tool orientation (base frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Orientation {
    /// None given: the identity (what a position or plane task reads of it: nothing).
    #[default]
    Free,
    /// Roll, pitch, yaw about the fixed x, y, z axes (rad).
    Rpy([f64; 3]),
    /// A rotation matrix, row by row.
    Matrix([f64; 9]),
}

/// The first value of `values` that is NaN or infinite, as an error naming `what`.
fn finite(what: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(&value) => Err(Error::NotFinite { what, value }),
        None => Ok(()),
    }
}

impl Orientation {
    /// Whether an orientation was given.
    pub fn is_given(&self) -> bool {
        !matches!(self, Orientation::Free)
    }

    /// The rotation: a matrix must be orthonormal with determinant +1 (to 1e-6).
    pub fn rotation(&self) -> Result<UnitQuaternion<f64>> {
        match self {
            Orientation::Free => Ok(UnitQuaternion::identity()),
            Orientation::Rpy(r) => {
                finite("rpy", r)?;
                Ok(UnitQuaternion::from_euler_angles(r[0], r[1], r[2]))
            }
            Orientation::Matrix(values) => {
                finite("rotation", values)?;
                let m = Matrix3::from_row_slice(values);
                if (m.transpose() * m - Matrix3::identity()).norm() > 1e-6 || m.determinant() < 0.0 {
                    return Err(Error::NotARotation);
                }
                Ok(UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m)))
            }
        }
    }
}

/// The tool pose at `position` (m, base frame) with `orientation`.
pub fn pose(position: [f64; 3], orientation: &Orientation) -> Result<Isometry3<f64>> {
    finite("position", &position)?;
    let [x, y, z] = position;
    Ok(Isometry3::from_parts(Translation3::new(x, y, z), orientation.rotation()?))
}

/// A task: its kind and an optional explicit target (default: where the start puts the tool).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSpec {
    /// Which rows the hand keeps.
    pub kind: TaskKind,
    /// The target tool position (m, base frame), if given.
    pub position: Option<[f64; 3]>,
    /// The target orientation; a pose task with a position needs one.
    pub orientation: Orientation,
}

impl TaskSpec {
    /// The task of `kind` at where the start puts the tool.
    pub fn at_start(kind: TaskKind) -> TaskSpec {
        TaskSpec { kind, position: None, orientation: Orientation::Free }
    }

    /// The explicit target, if a position was given: an orientation without a position, or a
    /// pose task's position without an orientation, is an error.
    pub fn target(&self) -> Result<Option<Isometry3<f64>>> {
        match self.position {
            None if self.orientation.is_given() => Err(Error::OrientationWithoutPosition),
            None => Ok(None),
            Some(_) if self.kind == TaskKind::Pose && !self.orientation.is_given() => {
                Err(Error::PoseTaskNeedsOrientation)
            }
            Some(p) => Ok(Some(pose(p, &self.orientation)?)),
        }
    }

    /// The task for `chain` started at `q`: at the explicit target, or where `q` puts the tool.
    pub fn task(&self, chain: &Chain, q: &[f64]) -> Result<Task> {
        Ok(match self.target()? {
            Some(target) => Task::new(self.kind, target),
            None => Task::at(self.kind, chain, q)?,
        })
    }
}
