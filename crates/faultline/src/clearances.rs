//! The clearance of every joint's failure motion at q against a scene: the failure spec's
//! joint errors q̃ (a calibration bound both ways) handed to faultline-clearance's query.
//! Shared by `faultline clearance` and Python's `Robot.clearance`.

use std::path::Path;

use faultline_clearance::{ClearanceModel, ClearanceScratch, JointClearance, MeshMode, Scene};
use faultline_failures::{joint_index, FailureSpec};
use faultline_kinematics::{Frames, Robot};

use crate::analysis;
use crate::error::Result;

/// Reads a scene file (TOML, see `faultline_clearance::scene_file`).
pub fn load_scene(path: &Path) -> Result<Scene> {
    Ok(faultline_clearance::load_scene(path)?)
}

/// The clearance model of `robot` in `scene` (`hull`: meshes as convex hulls).
pub fn model(robot: &Robot, scene: &Scene, hull: bool) -> Result<ClearanceModel> {
    let mode = if hull { MeshMode::Hull } else { MeshMode::Surface };
    Ok(ClearanceModel::new(&robot.chain, scene, mode)?)
}

/// Whether the failure spec's q̃ is a bound both ways (a calibration model).
pub fn both_ways(failure: &str) -> Result<bool> {
    Ok(matches!(
        FailureSpec::parse(failure)?,
        FailureSpec::Calibration(_) | FailureSpec::CalibrationUniform(_)
    ))
}

/// The clearances at q.
#[derive(Debug, Clone, PartialEq)]
pub struct ClearanceReport {
    /// One per joint analysed (every joint, or the one asked for), in joint order.
    pub joints: Vec<JointClearance>,
    /// Whether each q̃ was taken both ways (calibration).
    pub both_ways: bool,
}

/// The clearance of the failure motions of `failure` (a spec) at `q` against the scene of
/// `clearance`; `joint` (1..n) restricts it to one joint.
pub fn clearance(
    robot: &Robot,
    clearance: &ClearanceModel,
    q: &[f64],
    failure: &str,
    joint: Option<usize>,
) -> Result<ClearanceReport> {
    let n = robot.chain.dof();
    let errors = analysis::joint_errors(robot, q, failure)?.errors;
    let both = both_ways(failure)?;
    let frames = Frames::at(&robot.chain, q)?;
    let mut scratch = ClearanceScratch::new(clearance);
    let indices: Vec<usize> = match joint {
        Some(j) => vec![joint_index(j, n)?],
        None => (0..n).collect(),
    };
    let mut joints = Vec::with_capacity(indices.len());
    for i in indices {
        let e = errors.value[i];
        joints.push(if both {
            clearance.joint_clearance_both(&frames, i, e, &mut scratch)?
        } else {
            clearance.joint_clearance(&frames, i, e, &mut scratch)?
        });
    }
    Ok(ClearanceReport { joints, both_ways: both })
}
