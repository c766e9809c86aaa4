//! One joint's swing: where gravity brings the outboard links to rest (or the stop that
//! comes first, or why there is no drive), before the gradient.

use faultline_composite::OutboardMass;
use faultline_kinematics::{Axis, JointKind, Limits};
use nalgebra::Vector3;

use super::model::FreeSwinging;
use crate::error::{FailuresError, Result};
use crate::status::{Neutral, Status, Stop};

/// Joint i's inputs to [`FreeSwinging::swing`]: whether it fails, links i..n's mass
/// moments about its axis point, its axis, value, kind and limits (world axes).
#[derive(Debug, Clone, Copy)]
pub(super) struct JointInputs {
    failed: bool,
    limits: Option<Limits>,
    outboard: OutboardMass,
    z: Vector3<f64>,
    q: f64,
    kind: JointKind,
}

impl JointInputs {
    #[inline(always)]
    pub(super) fn new(
        failed: bool,
        limits: Option<Limits>,
        outboard: &OutboardMass,
        axis: &Axis,
        q: f64,
        kind: JointKind,
    ) -> Self {
        JointInputs { failed, limits, outboard: *outboard, z: axis.direction.into_inner(), q, kind }
    }
}

/// The outcome for one joint before the gradient: value, status, drive, and the
/// quantities the gradient needs.
pub(super) struct Swing {
    pub(super) value: f64,
    pub(super) status: Status,
    pub(super) load: f64,
    /// `Some(-1.0)` or `Some(0.0)` at a stop: ∂q̃_i/∂q_i, the rest of the row zero.
    pub(super) stop_slope: Option<f64>,
    /// s, k of the atan2 when settled.
    pub(super) sk: (f64, f64),
}

impl FreeSwinging {
    /// Joint i (0-based): its value, status and drive.
    #[inline(always)]
    pub(super) fn swing(&self, j: &JointInputs, i: usize) -> Result<Swing> {
        let healthy =
            Swing { value: 0.0, status: Status::Healthy, load: 0.0, stop_slope: None, sk: (0.0, 0.0) };
        if !j.failed {
            return Ok(healthy);
        }
        let neutral = |why| Swing { status: Status::Neutral(why), ..healthy };
        // Unit gravity: every test below is relative to |g| = 1; loads are scaled back.
        let g = self.gravity_unit;
        let g_norm = self.gravity_norm;
        let ob = &j.outboard;
        let z = j.z;
        let q = j.q;
        let tol = self.tolerance;
        if g_norm == 0.0 {
            return Ok(neutral(Neutral::NoGravity));
        }
        if ob.mass <= 0.0 {
            return Ok(neutral(Neutral::NoMass));
        }
        let swing = match j.kind {
            JointKind::Prismatic => {
                let gz = g.dot(&z);
                if gz.abs() <= tol {
                    return Ok(neutral(Neutral::AxisHorizontal));
                }
                let load = ob.mass * gz.abs() * g_norm;
                let limits = j.limits;
                if gz > 0.0 {
                    let upper = limits
                        .map(|l| l.upper)
                        .ok_or(FailuresError::Unbounded { joint: i + 1, upward: true })?;
                    stop(q, upper, Stop::Upper, load)
                } else {
                    let lower = limits
                        .map(|l| l.lower)
                        .ok_or(FailuresError::Unbounded { joint: i + 1, upward: false })?;
                    stop(q, lower, Stop::Lower, load)
                }
            }
            JointKind::Revolute => {
                let g_perp = g - z * g.dot(&z);
                if g_perp.norm() <= tol {
                    return Ok(neutral(Neutral::AxisAlongGravity));
                }
                let h = ob.first_moment;
                let h_perp = h - z * h.dot(&z);
                let spread = (ob.mass * ob.polar).max(0.0).sqrt();
                if h_perp.norm() <= tol * spread {
                    return Ok(neutral(Neutral::CentreOnAxis));
                }
                let s = z.dot(&h.cross(&g));
                let k = h_perp.dot(&g_perp);
                let load = h_perp.norm() * g_perp.norm() * g_norm;
                // libm's atan2 (pure Rust) rather than the platform's: both within 1 ulp, libm's the
                // cheaper of the two and the same bits on every platform (docs/performance.md)
                let mut rest = libm::atan2(s, k);
                if rest <= -std::f64::consts::PI {
                    rest += 2.0 * std::f64::consts::PI;
                }
                match j.limits {
                    Some(l) if rest > 0.0 && q + rest > l.upper => stop(q, l.upper, Stop::Upper, load),
                    Some(l) if rest < 0.0 && q + rest < l.lower => stop(q, l.lower, Stop::Lower, load),
                    _ => Swing { value: rest, status: Status::Settled, load, stop_slope: None, sk: (s, k) },
                }
            }
        };
        if !swing.value.is_finite() || !swing.load.is_finite() {
            return Err(FailuresError::NonFiniteResult { joint: i + 1, gradient: false, value: swing.value });
        }
        Ok(swing)
    }
}

/// The swing that stops at `limit` from q: q̃ = limit − q and slope −1, unless q is
/// strictly past the limit already (q̃ = 0, slope 0).
fn stop(q: f64, limit: f64, which: Stop, load: f64) -> Swing {
    let past = match which {
        Stop::Upper => q > limit,
        Stop::Lower => q < limit,
    };
    let (value, slope) = if past { (0.0, 0.0) } else { (limit - q, -1.0) };
    Swing { value, status: Status::Stop(which), load, stop_slope: Some(slope), sk: (0.0, 0.0) }
}
