//! faultline: how far a manipulator's parts move in Euclidean space when one joint fails,
//! and kinematic redundancy to keep that motion small (English & Maciejewski, 2000).
//!
//! One dependency for the whole stack. The layers are here as modules —
//! [`kinematics`] (chains, robot files, FK, Jacobians, IK), [`clearance`] (obstacles, the failure motions' clearance), [`moments`] (link objects'
//! m, h, I), [`composite`] (the outboard sums, q̃), [`measures`] (φ, o_i, δ̂_i and their
//! gradients), [`failures`] (failure models, specs), [`redundancy`] (criteria, resolvers,
//! self-motion) and [`maps`] (workspace maps, files) — and so is the application layer the
//! `faultline` command line and the Python package are both thin adapters over:
//!
//! - [`model`]: a robot loaded once with its link objects per weighting ([`Model`]);
//! - [`cost`]: what a measure or cost is made of ([`MeasureSpec`], [`CostSpec`]), built into
//!   failure models and `FailureCost`s, and the stable key a map file records ([`CostKey`]);
//! - [`task`]: tasks from values (kind by name, target from a position and an orientation);
//! - [`analysis`]: joint errors, measures and a free-swinging joint's rest at one q;
//! - [`resolve`]: optimisation over the self-motion and the self-motion's extrema;
//! - [`mapping`]: workspace maps computed, read and merged with their metadata;
//! - [`view`]: the scene of `faultline view` and its self-contained 3-D page.
//! - [`clearances`]: each joint's failure motion against a scene of obstacles (the layer
//!   [`clearance`]: scenes, the clearance model, the query).
//!
//! Errors are one [`Error`] enum: a bad value given here, or a layer's error unchanged.
//!
//! ```
//! use faultline::{analysis, cost::MeasureSpec, Model};
//! use faultline::kinematics::LoadOptions;
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
//! let model = Model::load(path.as_ref(), &LoadOptions::default()).unwrap();
//! let report = analysis::measure(&model, &[0.3, -0.5, 0.9], &MeasureSpec::new("calibration:0.1")).unwrap();
//! // δ̂_1 moves every link, δ̂_3 only the last: the first joint's failure costs most
//! let d = &report.measures.value;
//! assert!(d[0] > d[2] && d[2] > 0.0);
//! assert_eq!(report.failure.errors.value, vec![0.1; 3]);
//! ```
//!
//! The README's example (the Panda: δ̂, ∇δ̂ and the best configuration over the
//! self-motion) runs as a doctest of this crate too.
//!
//! The paper's equations here: none of its own — every equation lives in the layer that
//! owns it (measures: (1)-(36); composite: (25)-(31); moments: (5), (8)-(13)).
//!
//! Features: `parquet` (off by default) turns on the maps crate's Parquet map files. The
//! layers' file loaders (URDF, D-H files, mesh files) are always on here.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub use faultline_clearance as clearance;
pub use faultline_composite as composite;
pub use faultline_failures as failures;
pub use faultline_kinematics as kinematics;
pub use faultline_maps as maps;
pub use faultline_measures as measures;
pub use faultline_moments as moments;
pub use faultline_redundancy as redundancy;

pub mod analysis;
pub mod clearance_study;
pub mod clearances;
pub mod cost;
pub mod error;
pub mod mapping;
pub mod model;
pub mod resolve;
pub mod task;
pub mod view;

pub use cost::{CostKey, CostSpec, MeasureSpec};
pub use error::{Error, Result};
pub use model::{LinkObjects, Model};
pub use task::{Orientation, TaskSpec};

/// The README's Rust blocks, compiled and run by `cargo test -p faultline --doc`.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

/// docs/guide.md's Rust blocks, compiled and run as doctests.
#[doc = include_str!("../../../docs/guide.md")]
#[cfg(doctest)]
pub struct GuideDoctests;
