//! URDF serial chains: the chain from a base link to a tip link of a URDF tree, with
//! everything else rigidly merged into the chain's links.
//!
//! * Joint k of the chain is the k-th movable (`revolute`, `continuous`, `prismatic`)
//!   joint on the path from the base link to the tip link. Its `before` placement is its
//!   `<origin>` composed with every fixed joint between the previous chain link and it;
//!   its axis is the normalized `<axis>` (default x = `1 0 0`, as the URDF spec says);
//!   `after` is the identity. So chain link frame k *is* the URDF frame of the child
//!   link of movable joint k, and frame 0 is the base link's frame.
//! * `continuous` joints are revolute without limits. `floating`, `planar` and
//!   `spherical` joints, and mimic joints, cannot lie on the chain.
//! * Fixed joints between the last movable joint and the tip go into `Chain::tool`.
//! * Bodies: `bodies[0]` is the base link, `bodies[k]` the child link of joint k. Each
//!   collects the `<inertial>`, `<collision>` and `<visual>` elements of its own link and
//!   of every link merged into it, placed in the chain link frame:
//!   - links between chain links on fixed joints (also those between joint n and the
//!     tip) are merged into the previous chain link;
//!   - side branches are merged into the chain link they hang from: on fixed joints as
//!     they are, on movable joints held rigid at q = 0 clamped into the joint's limits
//!     (a notice names each such joint and its value; mimic joints are held the same way,
//!     their `<mimic>` ignored); `floating`/`planar`/`spherical` side joints are held at
//!     the identity;
//!   - links above the base (when the base is not the root) are ignored, with a notice.
//! * Inertials: each `<inertial>` becomes the pair `(pose, Inertial)` where `pose` is its
//!   `<origin>` frame (xyz and rpy) in the chain link frame, and the [`Inertial`](crate::Inertial) is
//!   expressed in that frame: `com` is zero and `inertia_com` is the URDF tensor as
//!   written (in the inertial frame's axes; the pose carries the rotation). A link
//!   without `<inertial>` (or with mass 0 and a zero tensor) contributes none.
//! * Mesh file names are resolved with a [`PackageResolver`]; the mesh file need not
//!   exist yet, only its package.
//!
//! Three parts, each depending only on the one before it: `scan` looks at the XML text
//! itself (nesting, root, the first unreadable `<geometry>`) without parsing it; `tree`
//! reads the text with urdf-rs into a checked, indexed tree; `build` walks that tree
//! from the base to the tip and merges everything else into the chain's links. urdf-rs
//! types stay private to this module.

mod build;
mod scan;
mod tree;

use std::path::Path;

use crate::description::{LoadOptions, RobotDescription, Settings};
use crate::error::{KinematicsError, Result};
use crate::package::PackageResolver;

use tree::Urdf;

/// Reads a URDF and extracts the serial chain from the base link to the tip link (see the
/// module docs for the rules).
pub fn load_urdf(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let text = crate::read::read_text_limited(path)
        .map_err(|source| KinematicsError::Io { path: path.to_path_buf(), source })?;
    parse_urdf(&text, path, options)
}

/// Parses URDF text; `path` names the file in errors and anchors relative mesh paths and
/// the package search (see [`PackageResolver::new`]).
/// URDF states neither gravity nor configurations: the settings are the defaults.
pub fn parse_urdf(text: &str, path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let urdf = Urdf::parse(text, path)?;
    let resolver = PackageResolver::new(path, &options.package_paths);
    let chain = urdf.build_chain(options, &resolver)?;
    Ok(RobotDescription { chain, settings: Settings::default() })
}
