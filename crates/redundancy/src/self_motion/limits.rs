//! Joint limits on a self-motion loop: a revolute angle is feasible when any of its
//! 2π-equivalents lies inside its limits.

use std::f64::consts::TAU;

use faultline_kinematics::{Chain, JointKind};

/// The 2π-equivalent of `target` on each revolute joint that lies nearest `near`.
pub(super) fn nearest_equivalent(kinds: &[JointKind], target: &[f64], near: &[f64]) -> (Vec<f64>, Vec<i64>) {
    let mut out = target.to_vec();
    let mut k = vec![0i64; target.len()];
    for i in 0..target.len() {
        if kinds[i] == JointKind::Revolute {
            k[i] = ((near[i] - target[i]) / TAU).round() as i64;
            out[i] = target[i] + TAU * k[i] as f64;
        }
    }
    (out, k)
}

/// Whether q lies inside the limits, a revolute angle counting when any 2π-equivalent does.
pub fn feasible(chain: &Chain, q: &[f64]) -> bool {
    wrap_into_limits(chain, q).is_some()
}

/// q with each revolute angle replaced by a 2π-equivalent inside its limits (the one
/// nearest the original), or None when some joint has none.
pub fn wrap_into_limits(chain: &Chain, q: &[f64]) -> Option<Vec<f64>> {
    let mut out = q.to_vec();
    for (i, j) in chain.joints.iter().enumerate() {
        let Some(l) = j.limits else { continue };
        if l.contains(q[i]) {
            continue;
        }
        if j.kind == JointKind::Prismatic {
            return None;
        }
        let k_lo = ((l.lower - q[i]) / TAU).ceil();
        let k_hi = ((l.upper - q[i]) / TAU).floor();
        if k_lo > k_hi {
            return None;
        }
        let k = if k_lo > 0.0 { k_lo } else { k_hi };
        out[i] = (q[i] + TAU * k).clamp(l.lower, l.upper);
    }
    Some(out)
}
