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
//!
//! ```
//! use faultline_composite::{outboard_axial_moments, AxialMoments};
//! use faultline_kinematics::{dh_chain, DhLink, Frames};
//! use faultline_moments::Moments;
//! use nalgebra::Vector3;
//! // two 1 m links in a plane, 1 kg at the end of each (link k's frame origin), elbow at 90°
//! let chain = dh_chain("planar2", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
//! let frames = Frames::at(&chain, &[0.4, std::f64::consts::FRAC_PI_2]).unwrap();
//! let links = vec![Moments::zero(), Moments::point(1.0, Vector3::zeros()), Moments::point(1.0, Vector3::zeros())];
//! let mut out = [AxialMoments::ZERO; 2];
//! outboard_axial_moments(&frames, &links, &mut out).unwrap();
//! // joint 1: both masses, at 1 m and √2 m from its axis; joint 2: the last mass, 1 m out
//! assert_eq!(out[0].mass, 2.0);
//! assert!((out[0].about_axis - 3.0).abs() < 1e-12 && (out[1].about_axis - 1.0).abs() < 1e-12);
//! ```
//!
//! The paper's equations here: the outboard sums U_i (27), h*_i (28), I*_i (25), (29) by
//! the recursion (25)-(30), and the axial second moment ẑ_i·I*_i ẑ_i of (26), (31).
//!
//! Features: none; the crate depends on `faultline-kinematics` and `faultline-moments`
//! without their file loaders.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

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
