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
//!
//! ```
//! use faultline_failures::{FailureModel, FreeSwinging};
//! use faultline_kinematics::{dh_chain, DhLink, Frames};
//! use faultline_moments::Moments;
//! use nalgebra::Vector3;
//! // a pendulum: one joint about the base z axis, 1 kg at the end of a 1 m link, gravity −y
//! let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
//! let moments = vec![Moments::zero(), Moments::point(1.0, Vector3::zeros())];
//! let model = FreeSwinging::new(&chain, moments, Vector3::new(0.0, -9.81, 0.0)).unwrap();
//! let (errors, _) = model.joint_errors(&Frames::at(&chain, &[0.3]).unwrap()).unwrap();
//! // losing torque at q = 0.3 it swings down to q = −π/2: q̃ = −π/2 − q, ∂q̃/∂q = −1
//! assert!((errors.value[0] + std::f64::consts::FRAC_PI_2 + 0.3).abs() < 1e-9);
//! assert!((errors.gradient[0] + 1.0).abs() < 1e-9);
//! ```
//!
//! The paper's equations here: none of its numbered ones — the failure models are the
//! q̃_i (and ∇q̃_i) its measures take: a fixed calibration error (Sec. VI-A), a locked joint,
//! and a free-swinging joint's rest under gravity (Sec. VI-B).
//!
//! Features: none; the crate depends on `faultline-kinematics` and `faultline-moments`
//! without their file loaders (`FreeSwinging::from_robot` takes a loaded robot).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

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
