//! MJCF (MuJoCo XML) serial chains: the chain from a base body to a tip body of the
//! `<worldbody>` tree, with everything else rigidly merged into the chain's links, as
//! MuJoCo's own compiler would place it.
//!
//! * Chain joint k is the k-th `hinge` or `slide` on the path from the base body (default
//!   the world) to the tip body (default the one leaf whose path carries a hinge or slide;
//!   otherwise [`KinematicsError::Ambiguous`] lists the candidates). Chain link frame k is
//!   the frame of the body of joint k (a body with several joints gets one link per joint,
//!   the earlier ones named `BODY:JOINT`); frame 0 is the base body's.
//! * A joint moves its body about/along its `axis` through its `pos` by q − `ref`, as
//!   MuJoCo's qpos does: `before` = body frame · Trans(pos) · motion(−ref), `after` =
//!   Trans(−pos); `range` (degrees unless `<compiler angle="radian">`) is the limit when
//!   `limited` (or `autolimits` and a range given). `ball` joints on the chain are refused;
//!   a `free` joint at the top of the tree is a fixed base (a notice).
//! * Bodies without joints are welded to their parent; side bodies with joints are held at
//!   their `ref` (MuJoCo's qpos0) — a notice per joint — and merged into the chain link
//!   they hang from; bodies outside the base's subtree are ignored (a notice).
//! * Inertials: `<inertial>` (pos, orientation, mass, diaginertia or fullinertia), or, by
//!   `inertiafromgeom` (auto: when a body has none), each geom's solid of `density`
//!   (default 1000) or `mass`, as MuJoCo computes it; mesh inertia is not computed (a
//!   typed error asks for an `<inertial>`).
//! * Geoms: `size` as MuJoCo defines it (radii, half-lengths, half-sizes) made full
//!   lengths for [`Geometry`](crate::Geometry); `fromto`; meshes through `<asset><mesh file scale>`
//!   (`meshdir`, `assetdir`), checked to exist. A geom with `contype` and `conaffinity`
//!   both 0 is visual, every other one collision (groups only filter rendering in MuJoCo).
//!   Planes are skipped (a notice).
//! * `<default>` classes (nested, `class`, `childclass`), `<include file>` (cycles refused),
//!   `<compiler angle meshdir assetdir autolimits eulerseq inertiafromgeom>`, orientations
//!   `quat` (w x y z), `axisangle`, `euler`, `xyaxes`, `zaxis`; `<option gravity>` and
//!   `<keyframe><key name qpos>` (the chain joints' entries) as [`Settings`](crate::Settings).
//!
//! Parts: `xml` (the text into an owned tree, includes expanded), `defaults` (classes and
//! typed attribute reading), `orient` (compiler and frames), `model` (bodies, joints,
//! geoms, inertials), `build` (the chain), `problem` ([`MjcfProblem`]).

mod build;
mod defaults;
mod model;
mod orient;
mod problem;
mod xml;

use std::path::Path;

pub use problem::MjcfProblem;
pub use xml::is_mjcf;

use crate::description::{LoadOptions, RobotDescription};
use crate::error::{KinematicsError, Result};

/// Reads an MJCF file and extracts the serial chain from the base body to the tip body
/// (see the module docs for the rules).
pub fn load_mjcf(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let text = crate::read::read_text_limited(path)
        .map_err(|source| KinematicsError::Io { path: path.to_path_buf(), source })?;
    parse_mjcf(&text, path, options)
}

/// Parses MJCF text; `path` names the file in errors and anchors `<include>` and mesh paths.
pub fn parse_mjcf(text: &str, path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let mjcf = |problem| KinematicsError::Mjcf { path: path.to_path_buf(), problem: Box::new(problem) };
    let root = xml::parse_tree(text, path).map_err(mjcf)?;
    let model = model::Model::read(&root, path).map_err(mjcf)?;
    let (chain, settings) = model.build(options, path)?;
    Ok(RobotDescription { chain, settings })
}
