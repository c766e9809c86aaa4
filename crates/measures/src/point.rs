//! The point error e_i of one point under an error q̃_i at joint i (1)-(4).

use faultline_kinematics::{Frames, JointKind};
use nalgebra::Point3;

use crate::error::{MeasuresError, Result};
use crate::phi::Phi;

/// e_i² for the point `local` (m, in link frame `link` = k, 1..n) under error `q` at
/// joint `joint` = i: φ(q̃)‖r*‖² with ‖r*‖ = ‖(x − p_i) × ẑ_i‖ (4) for revolute i ≤ k,
/// q̃² for prismatic i ≤ k, and 0 for i > k (1). In m².
pub fn point_error_squared(
    frames: &Frames,
    link: usize,
    local: &Point3<f64>,
    joint: usize,
    q: f64,
    phi: &dyn Phi,
) -> Result<f64> {
    let n = frames.dof();
    if link == 0 || link > n {
        return Err(MeasuresError::LinkOutOfRange { link, n });
    }
    if joint == 0 || joint > n {
        return Err(MeasuresError::LinkOutOfRange { link: joint, n });
    }
    if !q.is_finite() {
        return Err(MeasuresError::NonFinite { joint, what: "joint error", value: q });
    }
    if joint > link {
        return Ok(0.0);
    }
    let axis = &frames.axes[joint - 1];
    Ok(match frames.kinds[joint - 1] {
        JointKind::Revolute => {
            let x = frames.link_poses[link] * local;
            phi.value(q) * (x - axis.point).cross(&axis.direction).norm_squared()
        }
        JointKind::Prismatic => q * q,
    })
}
