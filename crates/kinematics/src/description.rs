//! What the robot-file parsers return ([`RobotDescription`]: a chain plus the file's
//! [`Settings`]) and what they take ([`LoadOptions`]). The parsers (`dh`, `urdf`) build
//! these; `robot` builds a [`Robot`](crate::Robot) on top of them.

use std::collections::BTreeMap;
use std::path::PathBuf;

use nalgebra::Vector3;

use crate::chain::{Chain, Shape};

/// The robot-level settings a robot file may state besides its chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Gravity in the base frame, m/s² (default `[0, 0, -9.81]`).
    pub gravity: Vector3<f64>,
    /// Named configurations (each of n values, rad or m), as the file gives them.
    pub configurations: BTreeMap<String, Vec<f64>>,
    /// What the file places around the robot, fixed in the base frame (an MJCF worldbody's
    /// own collision geoms and its static side bodies'); empty for D-H files and URDF.
    pub surroundings: Vec<Surrounding>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            gravity: Vector3::new(0.0, 0.0, -9.81),
            configurations: BTreeMap::new(),
            surroundings: Vec::new(),
        }
    }
}

/// A named collision shape fixed in the robot's base frame that is not part of the robot
/// (a table, a wall, an object on a side body of an MJCF worldbody): a scene obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct Surrounding {
    /// The geom's name in the file (an MJCF `name`, else `BODY:geomK`).
    pub name: String,
    /// The body it belongs to in the file.
    pub body: String,
    /// The shape, its pose in the base frame (m).
    pub shape: Shape,
}

/// A parsed robot file: its chain and its settings (no defaults added beyond gravity).
#[derive(Debug, Clone, PartialEq)]
pub struct RobotDescription {
    /// The serial chain.
    pub chain: Chain,
    /// Gravity and named configurations.
    pub settings: Settings,
}

/// How to pick the chain out of a robot description, and where to find packages.
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// The base link (URDF) or body (MJCF); default the root link (URDF), the world (MJCF).
    pub base: Option<String>,
    /// The tip link (URDF) or body (MJCF); default the end of the longest chain of movable
    /// joints (URDF), the one leaf whose path carries a hinge or slide (MJCF).
    pub tip: Option<String>,
    /// Extra folders searched for `package://NAME/...` (before `FAULTLINE_PACKAGE_PATH` and `ROS_PACKAGE_PATH`).
    pub package_paths: Vec<PathBuf>,
    /// Arguments of a xacro file, each `NAME=VALUE` (passed to xacro as `NAME:=VALUE`).
    pub xacro_args: Vec<String>,
}
