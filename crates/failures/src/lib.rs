//! Failure models for faultline: each joint's error q̃_i(q) (rad or m, actual − desired,
//! about or along +z_{i−1}) and its gradient ∂q̃_i/∂q_j, the input of the measures crate.
//!
//! | module | what |
//! |---|---|
//! | [`model`] | the [`FailureModel`] trait, [`failed_configuration`] |
//! | [`status`] | per-joint [`Status`] ([`Stop`], [`Neutral`]) |
//! | [`scratch`] | the reusable [`FailureScratch`]: the statuses every model writes, and a slot for one model's own [`ModelScratch`] |
//! | [`calibration`] | [`Calibration`]: a fixed bound per joint, zero gradient (Sec. VI-A) |
//! | [`locked`] | [`Locked`]: q̃_i = locked − q_i, ∂q̃_i/∂q_j = −δ_ij |
//! | [`free_swinging`] | [`FreeSwinging`]: gravity settles the outboard centre of mass at its lowest point, or a stop comes first (Sec. VI-B); values O(n), gradients O(n²); its scratch [`FreeSwingingScratch`] |
//! | [`spec`] | [`FailureSpec`], [`parse_failure`]: `calibration:B`, `locked:J=V`, `free-swinging`, ... |
//! | [`error`] | [`FailuresError`] |
//!
//! Every model reads the desired configuration's [`faultline_kinematics::Frames`] (world
//! axes) and fills a [`faultline_composite::JointErrors`] without allocating; the
//! free-swinging model reads the outboard sums from the same layer
//! ([`faultline_composite::outboard_mass_moments`]). Nothing here depends on the measures.
#![forbid(unsafe_code)]

pub mod calibration;
pub mod error;
pub mod free_swinging;
pub mod locked;
pub mod model;
pub mod scratch;
pub mod spec;
pub mod status;

pub use calibration::Calibration;
pub use error::{FailuresError, Result, SpecProblem};
pub use free_swinging::{FreeSwinging, FreeSwingingScratch, DEFAULT_TOLERANCE};
pub use locked::Locked;
pub use model::{failed_configuration, FailureModel};
pub use scratch::{FailureScratch, ModelScratch};
pub use spec::{joint_index, parse_failure, FailureSpec};
pub use status::{Neutral, Status, Stop};
