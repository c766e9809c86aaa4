//! Free-swinging failures (Sec. VI-B): the failed joint loses actuator torque, the links
//! outboard of it turn (or slide) rigidly under gravity with the healthy joints held, and
//! come to rest with their centre of mass at its lowest point — unless a joint stop comes
//! first.
//!
//! # The model
//!
//! For joint i with axis point p_i and unit axis z (world), let U_i, h*_i be the outboard
//! mass and first moment about p_i of links i..n (physical moments; from the layer below,
//! [`faultline_composite::outboard_mass_moments`]) and g the gravity vector (world, m/s²). The
//! outboard centre of mass is p_i + c with c = h*_i/U_i.
//!
//! - **Revolute i**: turning the outboard set by θ about z changes its potential energy by
//!   −U_i g·(R(z,θ)c − c), lowest when R c_⊥ points along g_⊥ (⊥: the component normal
//!   to z). The rest angle, the shorter way down from q_i, is
//!   `q̃ = atan2(z·(h* × g), h*_⊥·g_⊥)` in (−π, π] (exactly upside down gives +π).
//!   If q_i + q̃ lies beyond a limit, the joint stops there on the way: q̃ = limit − q_i.
//! - **Prismatic i**: the outboard set slides along z in the sense of g·z, to the stop on
//!   that side (q̃ = limit − q_i); no stop there is [`FailuresError::Unbounded`](crate::FailuresError::Unbounded).
//!
//! Values take one O(n) outboard pass and O(1) per joint.
//!
//! # The gradient (O(n²) for all joints)
//!
//! With s = z·(h × g) and k = h·g − (h·z)(g·z), q̃ = atan2(s, k) and
//! dq̃ = (k ds − s dk)/(s² + k²). What changes with q_j, revolute i:
//! - j > i: only the outboard set S_j of joint j moves, so only h = h*_i changes:
//!   dh/dq_j = z_j × h*_j for revolute j (each point x of S_j moves by z_j × (x − p_j);
//!   summed, Σ m z_j × (x − p_j) = z_j × h*_j — p_i plays no part), and U_j z_j for
//!   prismatic j.
//! - j = i: the outboard set turns about z itself, so q̃ falls one for one: −1.
//! - j < i: joint j carries z, p_i and the whole outboard set rigidly; s and k are
//!   rotation invariants of (z, h, g), so turning the chain by +dq_j about z_j is the same
//!   as turning gravity by −dq_j: dg/dq_j = −z_j × g = g × z_j (h, z fixed); a prismatic
//!   j < i translates everything and changes nothing: 0.
//!
//! At a stop q̃ = limit − q_i, so ∂q̃_i/∂q_j = −δ_ij; a prismatic joint's q̃ is always a
//! stop (or neutral). Every formula is checked against central finite differences in
//! the tests.
//!
//! # Neutral, near-neutral and edge cases
//!
//! - **Neutral** ([`Neutral`](crate::Neutral)): no gravity; U_i = 0; axis parallel to gravity
//!   (|g_⊥| ≤ tol·|g|); outboard centre of mass on the axis
//!   (|h*_⊥| ≤ tol·√(U_i·tr(I*_i)/2), i.e. |c_⊥| ≤ tol × the outboard links' RMS distance
//!   from p_i); prismatic axis horizontal (|g·z| ≤ tol·|g|). Then q̃_i = 0 and ∇q̃_i = 0
//!   ([`Status::Neutral`](crate::Status::Neutral)): every value is an equilibrium and the rest value is not a
//!   function of q there, so no gradient exists; "it stays" invents no direction.
//!   `tol` is [`FreeSwinging::tolerance`], default [`DEFAULT_TOLERANCE`].
//! - **Near-neutral** (just above the tolerance): q̃_i is the exact rest angle, which
//!   jumps as the configuration passes through neutral, and ∇q̃_i is exact but grows like
//!   1/(|h*_⊥||g_⊥|). [`FreeSwingingScratch::gravity_load`] reports U_i|c_⊥||g_⊥| (N·m) so callers
//!   can see it.
//! - **Already at rest** (centre of mass straight below the axis): q̃_i = 0 with the
//!   finite gradient above.
//! - **Upside down** (centre of mass straight above): q̃_i = +π (an unstable
//!   equilibrium; the model assumes the arm falls, positive sense), with the one-sided
//!   gradient of atan2 (finite; q̃ jumps to −π on one side).
//! - **At or beyond a stop already** (q_i at the limit it would swing toward, or past
//!   it): q̃_i = limit − q_i, gradient −δ_ij, while q_i ≤ upper (or ≥ lower); strictly
//!   past the limit q̃_i = 0 with zero gradient (the joint is pressed against the stop).
//!
//! # Where things are
//!
//! [`FreeSwinging`] and its constructors in `model`; its scratch
//! ([`FreeSwingingScratch`]: outboard sums, gravity loads, settled-row columns) in
//! `scratch`; one joint's swing — rest value, stop or neutral case — in `swing`; the
//! gradient rows of settled joints in `rows`; and the entry points that run them
//! ([`crate::FailureModel::evaluate`], [`FreeSwinging::values`],
//! [`FreeSwinging::settle_one`]) in `evaluate`.

mod evaluate;
mod model;
mod rows;
mod scratch;
mod swing;

pub use model::{FreeSwinging, DEFAULT_TOLERANCE};
pub use scratch::FreeSwingingScratch;
