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
use crate::multi::{gradients_from_outboard, values_from_outboard, Measures, Workspace};
use crate::outboard::outboard_pass;
use crate::phi::Phi;

fn check(
    frames: &Frames,
    link: usize,
    moments: &Moments,
    errors: &JointErrors,
    ws: &Workspace,
    out: &Measures,
) -> Result<()> {
    let n = frames.dof();
    if link == 0 || link > n {
        return Err(MeasuresError::LinkOutOfRange { link, n });
    }
    if !(moments.m.is_finite()
        && moments.h.iter().all(|v| v.is_finite())
        && moments.inertia.iter().all(|v| v.is_finite()))
    {
        return Err(MeasuresError::NonFiniteMoments { link });
    }
    errors.check_values(n)?;
    if ws.outboard.len() != n {
        return Err(MeasuresError::WrongLength { what: "workspace", expected: n, got: ws.outboard.len() });
    }
    if out.value.len() != n || out.gradient.len() != n * n {
        return Err(MeasuresError::WrongLength {
            what: "measures output",
            expected: n,
            got: out.value.len(),
        });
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
    check(frames, link, moments, errors, ws, out)?;
    outboard_pass(frames, |k| (k == link).then_some(moments), &mut ws.outboard);
    values_from_outboard(frames, phi, errors, &ws.outboard, &mut out.value);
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
    check(frames, link, moments, errors, ws, out)?;
    errors.check(frames.dof())?;
    outboard_pass(frames, |k| (k == link).then_some(moments), &mut ws.outboard);
    values_from_outboard(frames, phi, errors, &ws.outboard, &mut out.value);
    gradients_from_outboard(frames, phi, errors, &ws.outboard, link, &mut out.gradient);
    Ok(())
}
