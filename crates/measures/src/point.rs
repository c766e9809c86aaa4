//! The point error e_i of one point under an error q̃_i at joint i (1)-(4).

use faultline_kinematics::{Frames, JointKind};
use nalgebra::Point3;

use faultline_composite::check::{self, Quantity};

use crate::error::Result;
use crate::phi::Phi;

/// e_i² for the point `local` (m, in link frame `link` = k, 0..=n) under error `q` at
/// the joint at index `joint` (joint i = joint + 1): φ(q̃)‖r*‖² with
/// ‖r*‖ = ‖(x − p_i) × ẑ_i‖ (4) for revolute i ≤ k, q̃² for prismatic i ≤ k, and 0 for
/// i > k (1). In m².
pub fn point_error_squared(
    frames: &Frames,
    link: usize,
    local: &Point3<f64>,
    joint: usize,
    q: f64,
    phi: &dyn Phi,
) -> Result<f64> {
    check::frames(frames)?;
    let n = frames.dof();
    check::link(link, n)?;
    check::joint_index(joint, n)?;
    if !q.is_finite() {
        return Err(check::InputError::NonFinite {
            quantity: Quantity::JointError,
            joint: joint + 1,
            value: q,
        }
        .into());
    }
    if joint >= link {
        return Ok(0.0);
    }
    let axis = frames.axes()[joint];
    Ok(match frames.kinds()[joint] {
        JointKind::Revolute => {
            let x = frames.link_poses()[link] * local;
            phi.value(q) * (x - axis.point).cross(&axis.direction).norm_squared()
        }
        JointKind::Prismatic => q * q,
    })
}
