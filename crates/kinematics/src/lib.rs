//! Serial-chain kinematics for faultline: the constant [`Chain`] model (from a D-H table
//! in Paul's convention, or a URDF serial chain), forward kinematics into [`Frames`]
//! (every link pose and joint axis in the base frame), geometric Jacobians, and damped
//! least-squares inverse kinematics.
//!
//! Joints and links are numbered 1..n in docs and output; joint i moves about
//! z_{i-1} through o_{i-1} (D-H) or about its URDF axis. Units are SI (m, rad).
//!
//! Modules depend one way: `joint_kind` and `error` at the bottom, `notice` and `chain` on them; `frames`, `ik`, `dh`
//! and `package` on them; the parsers `dh_file` (feature `dh-file`) and `urdf` (feature
//! `urdf`) return a [`RobotDescription`]; `robot` ([`Robot::load`]) sits on top. With
//! `default-features = false` the crate needs neither urdf-rs, toml nor serde.
#![forbid(unsafe_code)]

pub mod chain;
pub mod description;
pub mod dh;
#[cfg(feature = "dh-file")]
pub mod dh_file;
pub mod error;
pub mod frames;
pub mod guard;
pub mod ik;
pub mod joint_kind;
pub mod notice;
pub mod package;
mod problems;
pub mod read;
/// The seeded generator and random chain of the random starts, tests and benches (internal).
#[doc(hidden)]
pub mod rng;
pub mod robot;
#[cfg(feature = "proptest")]
pub mod strategies;
/// Internal to the faultline crates, not part of the API: sin and cos of joint angles for FK and the
/// Euclidean φ of faultline-measures (public only so that crate can reach it).
#[doc(hidden)]
pub mod trig;
#[cfg(feature = "urdf")]
pub mod urdf;
/// Internal to the faultline crates, not part of the API: the run-time choice of vector instructions
/// for the hot loops of faultline-composite, -measures and -failures (public only so that
/// those crates can reach it).
#[doc(hidden)]
pub mod vector;

pub use chain::{joint_motion, Chain, Geometry, Inertial, Joint, JointKind, Limits, LinkBody, Shape};
pub use description::{LoadOptions, RobotDescription, Settings};
pub use dh::{dh_chain, DhLink};
#[cfg(feature = "dh-file")]
pub use dh_file::{load_dh_file, parse_dh_robot};
pub use error::{
    Element, FramesProblem, IkProblem, Item, KinematicsError, LinkRole, ParameterProblem, Result,
    RobotFileProblem, UrdfProblem,
};
pub use frames::{Axis, Frames};
pub use ik::{pose_error, solve_ik, solve_ik_restarts, IkOptions, IkSolution};
pub use notice::Notice;
pub use package::PackageResolver;
pub use robot::Robot;
#[cfg(feature = "urdf")]
pub use urdf::{load_urdf, parse_urdf};
