//! Self-motion manifolds for one degree of redundancy (n = m + 1): the set of
//! configurations that keep a task value is a union of closed curves ("self-motion
//! manifolds", Burdick 1989 — the paper's \[31\] finds local optima on them). This module
//! traces the loop through a configuration by predictor–corrector continuation (the
//! cofactor null vector of J as the consistently oriented tangent, then Newton back onto
//! the task), splits it into arcs inside the joint limits (a revolute angle is feasible
//! when any of its 2π-equivalents lies inside the limits), finds every loop of a task value
//! by multi-start IK, and gives the global worst and best of a criterion over the feasible
//! arcs together with every interior local extremum, each refined along the manifold.
//!
//! The parts: `loops` ([`SelfMotionLoop`], [`LoopPoint`]); `trace`, the
//! predictor–corrector continuation ([`trace_loop`], [`TraceOptions`]); `limits`, the
//! joint limits modulo 2π ([`feasible`], [`wrap_into_limits`]); `extrema`, the analysis of
//! a loop's arcs and the global extrema over loops ([`analyze_loop`],
//! [`self_motion_extrema`]); `search`, every loop of a task value by multi-start IK
//! ([`find_loops`], [`loops_from`], [`distance_to_loop`]).

mod extrema;
mod limits;
mod loops;
mod search;
mod trace;

pub use extrema::{
    analyze_loop, self_motion_extrema, ExtremaOptions, FeasibleArc, LoopAnalysis, SelfMotionExtrema,
};
pub use limits::{feasible, wrap_into_limits};
pub use loops::{LoopPoint, SelfMotionLoop};
pub use search::{distance_to_loop, find_loops, loops_from, LoopSearchOptions};
pub use trace::{trace_loop, TraceOptions};
