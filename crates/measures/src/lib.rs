//! The paper's failure measures (English & Maciejewski 2000, eqs. 1-36): how far the
//! points, objects and links of a chain move when joint i takes an error q̃_i.
//!
//! - [`phi`]: the point-error shape φ — path length (2), Euclidean distance (3), or yours.
//! - [`point`]: the point error e_i (1)-(4).
//! - [`multi`]: the multi-object measure δ̂_i for all i in O(n) (22)-(31) and all gradients in O(n²) (32)-(36);
//!   [`measure`] over any [`Objects`] (all links, or one object) is the one evaluation behind every measure;
//!   [`multi_object_measures_at`] the values straight from q, without [`faultline_kinematics::Frames`].
//! - [`object`]: the single-object measure o_i(Ω_k) (7), (14), (15) and its gradient (16)-(21).
//! - [`cost`]: costs over several anticipated failures, f = Σ w_i δ̂_i, and their gradients.
//!
//! Inputs are plain data: [`faultline_kinematics::Frames`], each link's
//! [`faultline_moments::Moments`] in its own frame (n + 1 entries, link k at `[k]`), a φ,
//! and each joint's error q̃_i with its gradient ∇q̃_i
//! ([`faultline_composite::JointErrors`], from any failure model). The outboard sums
//! U_i, h*_i, I*_i (25)-(30) come from the layer below,
//! [`faultline_composite::outboard_moments`]. Every frame-dependent vector here is in
//! world (base) axes; nothing allocates per call once a [`Workspace`] is made.
#![forbid(unsafe_code)]

pub mod cost;
pub mod error;
pub mod multi;
pub mod object;
pub mod phi;
pub mod point;

pub use cost::weighted_cost;
pub use error::{MeasuresError, Result};
pub use multi::{
    gradient_threads, measure, multi_object_gradient_row, multi_object_gradients, multi_object_measures,
    multi_object_measures_at, Measures, Objects, Workspace, PARALLEL_FROM,
};
pub use object::{object_gradients, object_measures};
pub use phi::{EuclideanDistance, PathLength, Phi, PhiKind};
pub use point::point_error_squared;
