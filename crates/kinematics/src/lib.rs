//! Serial-chain kinematics for faultline: the constant [`Chain`] model (from a D-H table
//! in Paul's convention, or a URDF serial chain), forward kinematics into [`Frames`]
//! (every link pose and joint axis in the base frame), geometric Jacobians, and damped
//! least-squares inverse kinematics.
//!
//! Joints and links are numbered 1..n in docs and output; joint i moves about
//! z_{i-1} through o_{i-1} (D-H) or about its URDF axis. Units are SI (m, rad).
#![forbid(unsafe_code)]

pub mod chain;
pub mod dh;
pub mod error;
pub mod frames;
pub mod ik;
pub mod package;
pub mod robot;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod urdf;

pub use chain::{joint_motion, Chain, Geometry, Inertial, Joint, JointKind, Limits, LinkBody, Shape};
pub use dh::{dh_chain, load_dh_file, parse_dh_robot, DhLink};
pub use error::{KinematicsError, Result};
pub use frames::{Axis, Frames};
pub use ik::{pose_error, solve_ik, solve_ik_restarts, IkOptions, IkSolution};
pub use package::PackageResolver;
pub use robot::{LoadOptions, Robot};
pub use urdf::{load_urdf, parse_urdf};
