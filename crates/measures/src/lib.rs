//! The paper's failure measures (English & Maciejewski 2000, eqs. 1-36): how far the
//! points, objects and links of a chain move when joint i takes an error q̃_i — the
//! multi-object measure δ̂_i for every joint in O(n) and all its gradients in O(n²).
//!
//! | function | what |
//! |---|---|
//! | [`multi_object_measures`] | δ̂_i (22), (26), (31) for every joint, frames given; over one [`Object`] the single-object measure o_i(Ω_K) (7), (14), (15) |
//! | [`multi_object_measures_from_q`] | the same values straight from q over a [`LocalChain`], no forward kinematics |
//! | [`multi_object_gradients`] | δ̂_i and ∇δ̂_i for every joint (32)-(36) (o_i and ∇o_i (16)-(21) over one [`Object`]) |
//! | [`multi_object_gradient_row`] | one joint's δ̂_i and ∇δ̂_i in O(n) time and memory |
//! | [`point_error_squared`] | the point error e_i² of one point (1)-(4) |
//! | [`weighted_cost`] | f = Σ w_i δ̂_i and ∇f over several anticipated failures (Sec. V) |
//!
//! The point-error shape φ is a [`Phi`]: [`PathLength`] (2), [`EuclideanDistance`] (3), or
//! yours (φ and φ′). Inputs are plain data, re-exported here so that this one dependency
//! computes δ̂ from a user's own forward kinematics: [`Frames`] (build them with
//! [`Frames::from_parts`], or from a `faultline_kinematics::Chain`), each link's
//! [`Moments`] in its own frame (a slice of n + 1, link k's at `[k]`, or [`LinkMoments`],
//! checked once), and each joint's error q̃_i with its gradient ∇q̃_i ([`JointErrors`], from
//! any failure model). Every frame-dependent vector here is in world (base) axes; nothing
//! allocates per call once a [`MeasureScratch`] is made.
//!
//! ```
//! use faultline_measures::{
//!     multi_object_gradients, Axis, Frames, JointErrors, JointKind, Measures, Moments, PathLength, MeasureScratch,
//! };
//! use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
//! // your own FK: one revolute joint about the base z axis, a 2 kg point 1 m out on link 1
//! let axes = vec![Axis { point: Point3::origin(), direction: Vector3::z_axis() }];
//! let poses = vec![Isometry3::identity(), Isometry3::translation(1.0, 0.0, 0.0)];
//! let frames = Frames::from_parts(vec![0.0], poses, axes, vec![JointKind::Revolute], Isometry3::identity()).unwrap();
//! let moments = [Moments::default(), Moments::from_inertial(2.0, Vector3::zeros(), Matrix3::zeros())];
//! let errors = JointErrors::new(vec![0.1], vec![0.0]).unwrap(); // q̃_1 = 0.1 rad
//! let (mut ws, mut out) = (MeasureScratch::new(1), Measures::new(1));
//! multi_object_gradients(&frames, &moments, &PathLength, &errors, &mut ws, &mut out).unwrap();
//! assert!((out.value[0] - 2.0 * 0.1 * 0.1).abs() < 1e-15); // m · q̃² · r², m²·kg
//! ```
//!
//! The paper's equations here: (1)-(4) point error and φ, (7), (14)-(21) the object measure
//! and its gradient, (22)-(36) the multi-object measure, its O(n) recursion and its O(n²)
//! gradients, and the weighted cost of Sec. V.
//!
//! Features: `parallel` (default; rayon) computes the gradient rows of long chains on
//! rayon's threads, with the same numbers as the serial rows.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod cost;
mod error;
mod gradients;
mod layout;
mod object;
mod phi;
mod phi_memo;
mod point;
mod scratch;
mod values;

pub use cost::weighted_cost;
pub use error::{MeasuresError, Result};
pub use gradients::{multi_object_gradient_row, multi_object_gradients};
pub use object::Object;
pub use phi::{EuclideanDistance, PathLength, Phi, PhiKind};
pub use point::point_error_squared;
pub use scratch::{MeasureScratch, Measures};
pub use values::{multi_object_measures, multi_object_measures_from_q};

/// The types the measures' signatures take, from the layers below.
pub use faultline_composite::{InputError, JointErrors, LinkMoments, Links, LocalChain};
pub use faultline_kinematics::{Axis, Frames, JointKind};
pub use faultline_moments::Moments;
