//! The per-configuration quantities that several faultline analysis crates share, one
//! layer below them all (see `docs/architecture.md`):
//!
//! | module | what |
//! |---|---|
//! | [`outboard`] | [`Outboard`] U_i, h*_i, I*_i of links i..n about joint i's axis point (paper (25)-(30)), all i in one backward pass: [`outboard_moments`] — Pinocchio's composite-inertia accumulation, child into parent, in world axes; [`OutboardMass`] U_i, h*_i and ½ tr I*_i alone, for gravity: [`outboard_mass_moments`]; [`AxialMoments`] alone, what the measure's values read, with frames given: [`outboard_axial_moments_in_frames`]; each pass over split link moments too ([`outboard_moments_split`], [`outboard_moments_each_split`], [`outboard_axial_moments_split`]) |
//! | [`axial`] | [`AxialMoments`] U_i and ẑ_i·I*_i ẑ_i of links i..n about joint i's axis — what the measure's values (26), (31) read — straight from q: [`outboard_axial_moments`], the same backward pass in the joints' own frames over a [`LocalChain`], with no forward kinematics |
//! | [`links`] | [`LinkMoments`]: a chain's link moments checked once, for the passes to take without scanning them on every call, and kept split for rotation ([`SplitMoments`]: I = λE + a aᵀ + b bᵀ, ~⅔ of R I Rᵀ's arithmetic); [`Links`]: what the passes take (a slice, checked per call, or `LinkMoments`) |
//! | [`joint_errors`] | [`JointErrors`]: each joint's error q̃_i (rad or m) and its gradient ∇q̃_i — what a failure model writes and a measure reads |
//! | [`check`] | the input checks every crate above shares (lengths, finiteness, bounds, indices, frames), each returning an [`InputError`] |
//!
//! Index rule (every public API of the workspace): a Rust index is a slice position.
//! Per-joint data has n entries, joint i at `[i-1]`; per-frame data (link poses, bodies,
//! link moments) has n + 1 entries, link k at `[k]`, the base (frame 0) at `[0]`. Joint
//! and link *numbers* 1..n appear only in text: docs, error messages, CLI output, JSON.
#![forbid(unsafe_code)]

pub mod axial;
pub mod check;
pub mod joint_errors;
pub mod links;
pub mod outboard;

pub use axial::{outboard_axial_moments, outboard_axial_moments_of, AxialMoments, LocalChain};
pub use check::{Input, InputError, Quantity};
pub use joint_errors::JointErrors;
pub use links::{LinkMoments, Links, SplitMoments};
pub use outboard::{
    outboard_axial_moments_in_frames, outboard_axial_moments_split, outboard_mass_moments,
    outboard_mass_moments_of, outboard_moments, outboard_moments_each, outboard_moments_each_split,
    outboard_moments_of, outboard_moments_split, Outboard, OutboardMass,
};
