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
//! `urdf`) and `mjcf` (feature `mjcf`) return a [`RobotDescription`]; `xacro` (feature
//! `xacro`) expands a xacro file to URDF text through the `xacro` command; `robot`
//! ([`Robot::load`]) sits on top. With `default-features = false` the crate needs neither
//! urdf-rs, roxmltree, toml nor serde.
//!
//! ```
//! use faultline_kinematics::{dh_chain, solve_ik, DhLink, Frames, IkOptions};
//! // two 1 m links in a plane (a = 1, d = 0, α = 0 each), both joints about z
//! let chain = dh_chain("planar2", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
//! let q = [0.3, 0.5];
//! let frames = Frames::at(&chain, &q).unwrap();
//! let tip = frames.tool_pose().translation.vector;
//! let (x, y) = (q[0].cos() + (q[0] + q[1]).cos(), q[0].sin() + (q[0] + q[1]).sin());
//! assert!((tip.x - x).abs() < 1e-12 && (tip.y - y).abs() < 1e-12);
//! // the Jacobian's column of joint 1 (about z through the origin): linear z × p, angular z
//! let jac = frames.tool_jacobian();
//! assert!((jac[(0, 0)] + y).abs() < 1e-12 && (jac[(1, 0)] - x).abs() < 1e-12 && jac[(5, 0)] == 1.0);
//! // and back: IK from the zero configuration reaches the same tool pose
//! let found = solve_ik(&chain, frames.tool_pose(), &[0.0, 0.1], &IkOptions::default()).unwrap();
//! assert!(found.position_residual < 1e-9);
//! ```
//!
//! The paper's equations here: none of its failure measures — this is the chain model they
//! read (Sec. II: joint i about z_{i−1} through o_{i−1}; Paul's D-H
//! A_i = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i)).
//!
//! Features: `urdf` (default; urdf-rs), `mjcf` (default; roxmltree), `xacro` (default;
//! runs the `xacro` command) and `dh-file` (default; toml, serde) are the file loaders; `serde` derives serde on `JointKind` and `Limits`; `proptest` exports random
//! chains and configurations in `strategies`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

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
#[cfg(feature = "mjcf")]
pub mod mjcf;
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
#[cfg(feature = "xacro")]
pub mod xacro;

pub use chain::{joint_motion, Chain, Geometry, Inertial, Joint, JointKind, Limits, LinkBody, Shape};
pub use description::{LoadOptions, RobotDescription, Settings, Surrounding};
pub use dh::{dh_chain, DhLink};
#[cfg(feature = "dh-file")]
pub use dh_file::{load_dh_file, parse_dh_robot};
pub use error::{
    Element, FramesProblem, IkProblem, Item, KinematicsError, LinkRole, ParameterProblem, Result,
    RobotFileProblem, UrdfProblem,
};
pub use frames::{Axis, Frames};
pub use ik::{pose_error, solve_ik, solve_ik_restarts, IkOptions, IkSolution};
#[cfg(feature = "mjcf")]
pub use mjcf::{load_mjcf, parse_mjcf, MjcfProblem};
pub use notice::Notice;
pub use package::PackageResolver;
pub use robot::Robot;
#[cfg(feature = "urdf")]
pub use urdf::{load_urdf, parse_urdf};
#[cfg(feature = "xacro")]
pub use xacro::{expand_xacro, expand_xacro_with, XacroProblem};
