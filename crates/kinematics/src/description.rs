//! What the robot-file parsers return ([`RobotDescription`]: a chain plus the file's
//! [`Settings`]) and what they take ([`LoadOptions`]). The parsers (`dh`, `urdf`) build
//! these; `robot` builds a [`Robot`](crate::Robot) on top of them.

use std::collections::BTreeMap;
use std::path::PathBuf;

use nalgebra::Vector3;

use crate::chain::Chain;

/// The robot-level settings a robot file may state besides its chain.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Gravity in the base frame, m/s² (default `[0, 0, -9.81]`).
    pub gravity: Vector3<f64>,
    /// Named configurations (each of n values, rad or m), as the file gives them.
    pub configurations: BTreeMap<String, Vec<f64>>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { gravity: Vector3::new(0.0, 0.0, -9.81), configurations: BTreeMap::new() }
    }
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
