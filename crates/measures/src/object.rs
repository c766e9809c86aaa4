//! The single-object measure o_i(Ω_K) of one object rigidly attached to link K, for all
//! joints i (7), (14), (15), and its gradients (16)-(21).
//!
//! o_i(Ω_K) is δ̂_i of a chain whose only object is Ω_K, so it runs the same O(n) pass and
//! O(n²) gradients as [`crate::multi`] with every other link empty: o_i = 0 for i > K
//! (16), and ∂o_i/∂q_j = 0 unless i < j ≤ K (18), apart from the φ′·∇q̃ term (17).

use faultline_kinematics::Frames;
use faultline_moments::Moments;

use crate::error::{MeasuresError, Result};
use crate::joint_errors::JointErrors;
use crate::multi::{check_inputs, evaluate, Measures, Workspace};
use crate::phi::Phi;

fn check_object(frames: &Frames, link: usize, moments: &Moments) -> Result<()> {
    let n = frames.dof();
    if link == 0 || link > n {
        return Err(MeasuresError::LinkOutOfRange { link, n });
    }
    if !moments.is_finite() {
        return Err(MeasuresError::NonFiniteMoments { link });
    }
    Ok(())
}

/// o_i(Ω_K) for all joints i, for the object with `moments` (in link frame `link` = K, 1..n).
pub fn object_measures(
    frames: &Frames,
    link: usize,
    moments: &Moments,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    check_object(frames, link, moments)?;
    check_inputs(frames, errors, ws, out, false)?;
    evaluate(frames, |k| (k == link).then_some(moments), phi, errors, ws, out, None);
    Ok(())
}

/// o_i(Ω_K) and ∂o_i/∂q_j for all i, j (16)-(21); `out.value` is filled too.
pub fn object_gradients(
    frames: &Frames,
    link: usize,
    moments: &Moments,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    check_object(frames, link, moments)?;
    check_inputs(frames, errors, ws, out, true)?;
    evaluate(frames, |k| (k == link).then_some(moments), phi, errors, ws, out, Some(link));
    Ok(())
}
