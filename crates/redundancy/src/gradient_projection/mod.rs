//! Gradient projection (Liégeois 1977, the paper's \[25\], \[26\]):
//! q̇ = J⁺ẋ + (I − J⁺J)(∓k∇f), descending f for the best case and ascending for the worst,
//! and configuration optimisation at a fixed task built on it: each step moves along the
//! projected gradient, is re-projected onto the task by Newton steps (task error below
//! tolerance), and is accepted by an Armijo line search whose first trial length is the
//! Barzilai–Borwein step. Joint limits saturate in the null space: a joint at a limit whose
//! projected motion points outward is frozen (its column removed from J and its entry from
//! ∇f, then projected again — the saturation of Flacco, De Luca & Khatib's SNS), so no
//! iterate ever leaves the limits and nothing is clamped after the fact.
//!
//! The parts: [`options`] ([`GpOptions`]); [`saturation`], the saturated projected
//! gradient and the joint rate with their scratch ([`GpScratch`]); `line_search`, the
//! step length of one iteration; `polish`, the optional reduced-Newton refinement; and
//! [`optimize`](fn@optimize), the iterations and their stop reasons. What an optimisation
//! ends with ([`Direction`], [`StopReason`], [`Optimum`]) lives in [`crate::optimum`], which the
//! extended-Jacobian polish and path tracking read as well.

mod line_search;
mod optimize;
pub mod options;
mod polish;
pub mod saturation;

pub use crate::optimum::{Direction, Optimum, StopReason};
pub use optimize::{check_start, optimize, optimize_with};
pub use options::GpOptions;
pub use saturation::{gradient_projection_rate, saturated_projection, GpScratch, OptimizerScratch};
