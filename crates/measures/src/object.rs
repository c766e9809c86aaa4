//! The single-object measure o_i(Ω_K) of one object rigidly attached to link K, for all
//! joints i (7), (14), (15), and its gradients (16)-(21).
//!
//! o_i(Ω_K) is δ̂_i of a chain whose only object is Ω_K, so it runs the same O(n) pass and
//! O(n²) gradients as [`crate::multi`] with every other link empty: o_i = 0 for i > K
//! (16), and ∂o_i/∂q_j = 0 unless i < j ≤ K (18), apart from the φ′·∇q̃ term (17).

use faultline_composite::check::{self, InputError};
use faultline_composite::JointErrors;
use faultline_kinematics::Frames;
use faultline_moments::Moments;

use crate::error::Result;
use crate::multi::{check_inputs, evaluate, Measures, Workspace};
use crate::phi::Phi;

fn check_object(frames: &Frames, link: usize, moments: &Moments) -> Result<()> {
    check::link(link, frames.dof())?;
    if !moments.is_finite() {
        return Err(InputError::NonFiniteMoments { link }.into());
    }
    Ok(())
}

/// o_i(Ω_K) for all joints i, for the object with `moments` (in link frame `link` = K,
/// 0..=n; an object on the base, K = 0, moves with no joint and measures 0).
pub fn object_measures(
    frames: &Frames,
    link: usize,
    moments: &Moments,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    check_inputs(frames, errors, ws, out, false)?;
    check_object(frames, link, moments)?;
    evaluate(frames, |k| (k == link).then_some(moments), phi, errors, ws, out, None)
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
    check_inputs(frames, errors, ws, out, true)?;
    check_object(frames, link, moments)?;
    evaluate(frames, |k| (k == link).then_some(moments), phi, errors, ws, out, Some(link))
}
