//! The per-configuration quantities that several faultline analysis crates share, one
//! layer below them all (see `docs/architecture.md`): the composite (outboard) sums of the
//! links beyond each joint, and each joint's error q̃.
//!
//! | function | what, per joint i (all i in one backward pass, O(n)) |
//! |---|---|
//! | [`outboard_moments`] | [`Outboard`] U_i, h*_i, I*_i of links i..n about joint i's axis point, world axes (25)-(30) — Pinocchio's composite-inertia accumulation, child into parent |
//! | [`outboard_moments_each`] | the same sets handed to a closure as the pass reaches them, joint n first |
//! | [`outboard_axial_moments`] | [`AxialMoments`] U_i and ẑ_i·I*_i ẑ_i alone, what the measure's values (26), (31) read, with the frames given |
//! | [`outboard_axial_moments_from_q`] | the same numbers straight from q over a [`LocalChain`], with no forward kinematics |
//! | [`outboard_mass_moments`] | [`OutboardMass`] U_i, h*_i and ½ tr I*_i, what a gravity model reads |
//!
//! Every function takes the link moments as [`Links`]: a slice of n + 1 [`Moments`](faultline_moments::Moments)
//! (link k's at `[k]` in link frame k), checked on every call, or [`LinkMoments`], checked
//! once and rotated in its split form ([`SplitMoments`]); the faster pass is chosen inside.
//! [`JointErrors`] holds each joint's error q̃_i (rad or m) and its gradient ∇q̃_i — what a
//! failure model writes and a measure reads. Bad input is an [`InputError`].
//!
//! Naming: a plain name takes the [`Frames`](faultline_kinematics::Frames) of a
//! configuration; `_from_q` computes straight from q.
//!
//! Index rule (every public API of the workspace): a Rust index is a slice position.
//! Per-joint data has n entries, joint i at `[i-1]`; per-frame data (link poses, bodies,
//! link moments) has n + 1 entries, link k at `[k]`, the base (frame 0) at `[0]`. Joint
//! and link *numbers* 1..n appear only in text: docs, error messages, CLI output, JSON.
#![forbid(unsafe_code)]

/// Internal to the faultline crates, not part of the API: the input checks that faultline-measures and
/// faultline-failures share with this crate (lengths, finiteness, bounds, indices), public
/// only so that those crates can reach them.
#[doc(hidden)]
pub mod check;
mod joint_errors;
mod links;
mod local;
mod outboard;
mod pass;
mod quantities;
mod sym;

pub use check::{Input, InputError, Quantity, Result};
pub use joint_errors::JointErrors;
pub use links::{LinkMoments, Links, SplitMoments};
pub use local::{outboard_axial_moments_from_q, LocalChain};
pub use outboard::{outboard_axial_moments, outboard_mass_moments, outboard_moments, outboard_moments_each};
pub use quantities::{AxialMoments, Outboard, OutboardMass};
