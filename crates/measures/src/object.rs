//! The single-object measure o_i(Ω_K) of one object rigidly attached to link K, for all
//! joints i (7), (14), (15), and its gradients (16)-(21).
//!
//! o_i(Ω_K) is δ̂_i of a chain whose only object is Ω_K, so it runs the same O(n) pass and
//! O(n²) gradients as [`crate::multi`] with every other link empty: o_i = 0 for i > K
//! (16), and ∂o_i/∂q_j = 0 unless i < j ≤ K (18), apart from the φ′·∇q̃ term (17).

use faultline_composite::JointErrors;
use faultline_kinematics::Frames;
use faultline_moments::Moments;

use crate::error::Result;
use crate::multi::{measure, Measures, Objects, Workspace};
use crate::phi::Phi;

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
    measure(frames, Objects::One { link, moments }, phi, errors, ws, out, false)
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
    measure(frames, Objects::One { link, moments }, phi, errors, ws, out, true)
}
