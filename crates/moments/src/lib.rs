//! Interest parameters of link objects for faultline (paper §III, eqs. 5, 8-13).
//!
//! Every object Ω rigidly attached to a link frame is reduced once, offline, to its
//! [`Moments`] in that frame: m = ∫ρ dω, h = ∫ρ r dω, I = ∫ρ(‖r‖²E − r rᵀ) dω (the inertia
//! tensor about the frame origin). Units are SI; ρ is per m, m² or m³ as the object is a
//! curve, surface or solid.
//!
//! | module | what |
//! |---|---|
//! | [`moments`] | [`Moments`]: transform, sum, parallel-axis shift, centroid, principal axes |
//! | [`weighted`] | [`WeightedMoments`]: ρ(r,t) = Σ ρ′ᵢ(r)ρ″ᵢ(t) (5), terms (8)-(10), online sums (11)-(13) |
//! | [`density`] | [`Density`] ρ′(r): closures and [`Polynomial`] |
//! | [`quadrature`] | [`Quadrature`]: Grundmann–Möller rules of stated degree over simplices |
//! | [`sources`] | the object kinds, one file each: [`Cuboid`], [`Cylinder`], [`Sphere`], [`Ellipsoid`], [`Capsule`], [`Union`], [`Solid`] (closed mesh), [`Surface`], [`Curve`], [`Points`]; the [`Source`] trait |
//! | [`mesh`] | [`TriangleMesh`]: welding, scaling, edge [`Topology`] |
//! | [`policy`] | [`MeshPolicy`] for meshes that bound no solid; [`MeshObject`] |
//! | `load` | STL / OBJ / COLLADA files (feature `mesh-files`): `load_mesh`, `parse_mesh`, `load_mesh_object` |
//! | [`notice`] | [`Notice`]: typed notices (policy choices, fallbacks, shells), each naming its link and mesh |
//! | [`hull`] | the one parry3d adapter: [`convex_hull`] |
//! | [`robot`] | [`link_moments`] of a `faultline_kinematics::Chain`, [`Weighting`] |
//! | [`error`] | [`MomentsError`] and the typed problems it carries |
//! | `strategies` | proptest strategies (feature `proptest`) |
//!
//! ```
//! use faultline_moments::{Cuboid, Source};
//! use nalgebra::{Isometry3, Vector3};
//! // a 1 × 2 × 3 m box of ρ = 2 kg/m³ centred at the origin: m = ρabc, I_xx = m(b² + c²)/12
//! let size = Vector3::new(1.0, 2.0, 3.0);
//! let at_origin = Cuboid::new(size).unwrap().moments(2.0);
//! assert_eq!(at_origin.m, 12.0);
//! assert!((at_origin.inertia[(0, 0)] - 13.0).abs() < 1e-12);
//! // the same box 1 m up the frame's z axis: h = m·c, and I_xx gains m·1² (parallel axes)
//! let up = Cuboid::new(size).unwrap().with_pose(Isometry3::translation(0.0, 0.0, 1.0)).unwrap();
//! let shifted = up.moments(2.0);
//! assert!((shifted.h - Vector3::new(0.0, 0.0, 12.0)).norm() < 1e-12);
//! assert!((shifted.inertia[(0, 0)] - 25.0).abs() < 1e-12);
//! ```
//!
//! The paper's equations here: the interest parameters m, h, I that the object measure
//! (14) reads, the time-varying weighting ρ = Σ ρ′(r)ρ″(t) (5) and its terms
//! (8)-(13).
//!
//! Features: `mesh-files` (default) brings mesh-file loading (mesh-loader, roxmltree);
//! without it a mesh shape is [`MomentsError::MeshFilesDisabled`]; `proptest` exports
//! proptest strategies in `strategies`. The crate depends on `faultline-kinematics` without
//! its file loaders.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

#[cfg(feature = "mesh-files")]
mod collada;
pub mod density;
pub mod error;
pub mod hull;
#[cfg(feature = "mesh-files")]
pub mod load;
pub mod mesh;
pub mod moments;
pub mod notice;
pub mod policy;
pub mod quadrature;
pub mod robot;
mod simplex;
pub mod sources;
#[cfg(any(test, feature = "proptest"))]
pub mod strategies;
pub mod weighted;

pub use density::{Density, Polynomial};
#[cfg(feature = "mesh-files")]
pub use error::ColladaProblem;
pub use error::{HullFailure, HullProblem, MomentsError, NoVolumeReason, Result, ShapeProblem};
pub use hull::convex_hull;
#[cfg(feature = "mesh-files")]
pub use load::{load_mesh, load_mesh_object, parse_mesh, LARGE_MESH};
pub use mesh::{Topology, TriangleMesh};
pub use moments::{principal_of, Moments, Principal};
pub use notice::{MeshDefect, MeshNotice, Notice, ShellChange};
pub use policy::{MeshObject, MeshPolicy};
pub use quadrature::Quadrature;
pub use robot::{body_moments, link_moments, shape_moments, MeshCache, Weighting};
pub use sources::{
    Capsule, Cuboid, Curve, Cylinder, Ellipsoid, Points, Primitive, Solid, Source, Sphere, Surface, Union,
};
pub use weighted::WeightedMoments;
