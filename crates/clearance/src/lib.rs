//! The clearance of a manipulator's failure motions against its surroundings: if joint i
//! swings free, drifts out of calibration or locks (q_i(t) = q_i + t·q̃_i, t ∈ [0, 1], the
//! healthy joints held — the motion the paper's path length φ measures, Sec. II), does an
//! outboard link hit an obstacle, which, where, and how close does it come?
//!
//! - [`scene`]: named obstacles in the robot's base frame ([`Scene::new`] from a list of
//!   name, pose, shape); [`scene_file`] (feature `scene-file`, default) reads them from TOML;
//! - [`shapes`]: the one adapter to parry3d's shapes (primitives exactly, meshes as triangle
//!   surfaces or, with [`MeshMode::Hull`], convex hulls);
//! - [`model`]: the constant [`ClearanceModel`] of a chain in a scene, built once;
//! - [`motion`]: a joint's [`FailureMotion`] (a turn about its fixed axis or a slide);
//! - [`query`]: the per-joint query ([`ClearanceModel::joint_clearance`]) over a reused
//!   [`ClearanceScratch`]; [`outcome`]: what it finds ([`JointClearance`], [`Outcome`]).
//!
//! The joint errors q̃ are plain input: from a failure model (faultline-failures), a table
//! or a sensor model. The facade (`faultline::clearance`) wires the failure specs to it.
//!
//! ```
//! use faultline_clearance::{ClearanceModel, ClearanceScratch, MeshMode, Obstacle, ObstacleShape, Outcome, Scene};
//! use faultline_kinematics::{Chain, Frames, Geometry, Shape};
//! use nalgebra::{Isometry3, Vector3};
//!
//! // one revolute joint about z carrying a 0.1 m ball 1 m out along x
//! let mut chain = faultline_kinematics::dh_chain("arm", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
//! chain.bodies[1].collision.push(Shape { pose: Isometry3::identity(), geometry: Geometry::Sphere { radius: 0.1 }, density: None });
//! // a ball obstacle 1 m out along y, radius 0.1
//! let ball = Obstacle::new("ball", Isometry3::translation(0.0, 1.0, 0.0), ObstacleShape::Sphere { radius: 0.1 });
//! let scene = Scene::new(vec![ball]).unwrap();
//! let model = ClearanceModel::new(&chain, &scene, MeshMode::Surface).unwrap();
//! let mut scratch = ClearanceScratch::new(&model);
//! let frames = Frames::at(&chain, &[0.0]).unwrap();
//! // a quarter turn carries the ball into the other: the centres are 0.2 m apart when
//! // their chord is 0.2 m, at the angle 2·asin(0.1) from π/2
//! let hit = model.joint_clearance(&frames, 0, std::f64::consts::FRAC_PI_2, &mut scratch).unwrap();
//! let expected = (std::f64::consts::FRAC_PI_2 - 2.0 * 0.1f64.asin()) / std::f64::consts::FRAC_PI_2;
//! match hit.outcome {
//!     Outcome::Contact { first_contact_fraction } => assert!((first_contact_fraction - expected).abs() < 1e-9),
//!     other => panic!("{other:?}"),
//! }
//! // a tenth of a radian passes clear: the centres' chord is 2·sin((π/2 − 0.1)/2)
//! let clear = model.joint_clearance(&frames, 0, 0.1, &mut scratch).unwrap();
//! let gap = 2.0 * ((std::f64::consts::FRAC_PI_2 - 0.1) / 2.0).sin() - 0.2;
//! assert!((clear.min_clearance().unwrap() - gap).abs() < 1e-9);
//! assert_eq!(clear.at_fraction(), Some(1.0));
//! ```
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod error;
pub mod model;
pub mod motion;
pub mod outcome;
pub mod pair;
pub mod query;
pub mod scene;
#[cfg(feature = "scene-file")]
pub mod scene_file;
pub mod shapes;

pub use error::{ClearanceError, ObstacleProblem, Result};
pub use model::{ClearanceModel, Notice};
pub use motion::FailureMotion;
pub use outcome::{JointClearance, Outcome};
pub use query::ClearanceScratch;
pub use scene::{Obstacle, ObstacleShape, Scene};
#[cfg(feature = "scene-file")]
pub use scene_file::{load_scene, parse_scene};
pub use shapes::{ellipsoid_surface, MeshMode};
