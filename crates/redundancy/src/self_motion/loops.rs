//! A traced self-motion loop and a point on one.

use crate::task::Task;

/// A traced self-motion loop: points in order along the consistently oriented tangent,
/// with the q values unwrapped (continuous), so a closed loop ends at its first point plus
/// `winding` · 2π on revolute joints.
#[derive(Debug, Clone, PartialEq)]
pub struct SelfMotionLoop {
    /// The task the loop keeps.
    pub task: Task,
    /// Configurations along the loop (rad or m), unwrapped; the closing point is not repeated.
    pub points: Vec<Vec<f64>>,
    /// The unit tangent (cofactor null vector, normalised) at each point.
    pub tangents: Vec<Vec<f64>>,
    /// Cumulative arc length at each point (joint-space Euclidean metric).
    pub arc: Vec<f64>,
    /// Whether the trace came back to its first point.
    pub closed: bool,
    /// Total arc length (closed: including the closing segment).
    pub length: f64,
    /// Per joint, how many 2π a revolute joint gains around the loop (0 for prismatic).
    pub winding: Vec<i64>,
}

/// A configuration on a loop with its criterion value.
#[derive(Debug, Clone, PartialEq)]
pub struct LoopPoint {
    /// The configuration, inside the limits (wrapped to the 2π-equivalent that is).
    pub q: Vec<f64>,
    /// f(q).
    pub value: f64,
    /// Index of the loop in the analysed set.
    pub loop_index: usize,
    /// Arc-length position along that loop.
    pub arc: f64,
    /// Whether the point is an arc end at a joint limit (not an interior extremum).
    pub at_limit: bool,
}

impl LoopPoint {
    /// START as a loop point: the first point (arc 0) of loop 0, the loop through it, with
    /// f = `value`; `q` projected onto the task inside the limits ([`loops_from`](crate::loops_from)).
    pub fn start(q: Vec<f64>, value: f64) -> LoopPoint {
        LoopPoint { q, value, loop_index: 0, arc: 0.0, at_limit: false }
    }
}
