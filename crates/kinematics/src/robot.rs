//! A robot: its chain plus what its file says around it (gravity, named configurations),
//! loaded from a D-H robot file or a URDF by [`Robot::load`] on top of the parsers.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::Vector3;

use crate::chain::Chain;
use crate::description::{LoadOptions, RobotDescription, Surrounding};
use crate::error::{KinematicsError, Result};

/// A loaded robot: the kinematic chain and the robot-level settings of its file.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// The serial chain.
    pub chain: Chain,
    /// Gravity in the base frame, m/s² (default `[0, 0, -9.81]`).
    pub gravity: Vector3<f64>,
    /// Named configurations (each of n values, rad or m); always holds `home`.
    pub configurations: BTreeMap<String, Vec<f64>>,
    /// The file it was read from.
    pub source: PathBuf,
    /// What the file places around the robot, in the base frame (an MJCF worldbody's
    /// collision geoms off the chain; empty for D-H and URDF): scene obstacles.
    pub surroundings: Vec<Surrounding>,
}

impl Robot {
    /// Loads a robot file: `.toml` is a D-H robot file (feature `dh-file`), `.urdf` a URDF
    /// (feature `urdf`), `.xml` an MJCF when its root element is `<mujoco>` (feature `mjcf`)
    /// and a URDF otherwise, `.xacro` (and `.urdf.xacro`) a xacro file expanded to URDF by
    /// the `xacro` command (feature `xacro`); xacro arguments for any other file are
    /// [`KinematicsError::XacroArgumentsUnused`]; a format whose feature is off is
    /// [`KinematicsError::FormatDisabled`], any other extension
    /// [`KinematicsError::UnknownFileType`].
    pub fn load(path: &Path, options: &LoadOptions) -> Result<Self> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        if ext != "xacro" && !options.xacro_args.is_empty() {
            return Err(KinematicsError::XacroArgumentsUnused {
                path: path.to_path_buf(),
                arguments: options.xacro_args.join(", "),
            });
        }
        let description = match ext.as_str() {
            "toml" => load_dh(path)?,
            "urdf" => load_urdf(path, options)?,
            "xml" if sniff_mjcf(path) => load_mjcf(path, options)?,
            "xml" => load_urdf(path, options)?,
            "xacro" => load_xacro(path, options)?,
            _ => return Err(KinematicsError::UnknownFileType { path: path.to_path_buf(), extension: ext }),
        };
        Ok(Robot::from_description(description, path))
    }

    /// The robot of a parsed description read from `source`, with a `home` configuration
    /// added when the file names none ([`Robot::ensure_home`]).
    pub fn from_description(description: RobotDescription, source: &Path) -> Self {
        let RobotDescription { chain, settings } = description;
        let mut robot = Robot {
            chain,
            gravity: settings.gravity,
            configurations: settings.configurations,
            source: source.to_path_buf(),
            surroundings: settings.surroundings,
        };
        robot.ensure_home();
        robot
    }

    /// Adds a `home` configuration when the file names none: q = 0 clamped into the limits.
    pub fn ensure_home(&mut self) {
        if !self.configurations.contains_key("home") {
            let mut q = vec![0.0; self.chain.dof()];
            self.chain.clamp_to_limits(&mut q);
            self.configurations.insert("home".into(), q);
        }
    }

    /// Parses a configuration: `zeros`, a named configuration (e.g. `home`), or n
    /// comma-separated numbers (rad or m). Checks length and finiteness.
    pub fn parse_q(&self, text: &str) -> Result<Vec<f64>> {
        let t = text.trim();
        let q = if t == "zeros" {
            vec![0.0; self.chain.dof()]
        } else if let Some(q) = self.configurations.get(t) {
            q.clone()
        } else if t.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && !t.contains(',')
            && t.parse::<f64>().is_err()
        {
            return Err(KinematicsError::UnknownConfiguration {
                name: t.to_string(),
                known: std::iter::once("zeros")
                    .chain(self.configurations.keys().map(String::as_str))
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        } else {
            t.split(',')
                .map(|s| {
                    s.trim().parse::<f64>().map_err(|source| KinematicsError::BadConfiguration {
                        text: text.to_string(),
                        entry: s.trim().to_string(),
                        source,
                    })
                })
                .collect::<Result<Vec<_>>>()?
        };
        self.chain.check_q(&q)?;
        Ok(q)
    }
}

#[cfg(feature = "dh-file")]
fn load_dh(path: &Path) -> Result<RobotDescription> {
    crate::dh_file::load_dh_file(path)
}

#[cfg(not(feature = "dh-file"))]
fn load_dh(path: &Path) -> Result<RobotDescription> {
    Err(KinematicsError::FormatDisabled {
        path: path.to_path_buf(),
        format: "D-H robot file",
        feature: "dh-file",
    })
}

#[cfg(feature = "urdf")]
fn load_urdf(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    crate::urdf::load_urdf(path, options)
}

#[cfg(not(feature = "urdf"))]
fn load_urdf(path: &Path, _options: &LoadOptions) -> Result<RobotDescription> {
    Err(KinematicsError::FormatDisabled { path: path.to_path_buf(), format: "URDF", feature: "urdf" })
}

/// Whether the `.xml` file at `path` has a `<mujoco>` root (its first 64 KiB read; an
/// unreadable file is left to the URDF loader's error).
fn sniff_mjcf(path: &Path) -> bool {
    use std::io::Read;
    let mut head = Vec::new();
    let Ok(file) = std::fs::File::open(path) else { return false };
    if file.take(64 << 10).read_to_end(&mut head).is_err() {
        return false;
    }
    let text = String::from_utf8_lossy(&head);
    root_is_mujoco(&text)
}

#[cfg(feature = "mjcf")]
fn root_is_mujoco(text: &str) -> bool {
    crate::mjcf::is_mjcf(text)
}

#[cfg(not(feature = "mjcf"))]
fn root_is_mujoco(text: &str) -> bool {
    let t = text.trim_start_matches('\u{feff}');
    t.find("<mujoco").is_some_and(|m| t.find("<robot").is_none_or(|r| m < r))
}

#[cfg(feature = "mjcf")]
fn load_mjcf(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    crate::mjcf::load_mjcf(path, options)
}

#[cfg(not(feature = "mjcf"))]
fn load_mjcf(path: &Path, _options: &LoadOptions) -> Result<RobotDescription> {
    Err(KinematicsError::FormatDisabled { path: path.to_path_buf(), format: "MJCF", feature: "mjcf" })
}

#[cfg(feature = "xacro")]
fn load_xacro(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    crate::xacro::load_xacro(path, options)
}

#[cfg(not(feature = "xacro"))]
fn load_xacro(path: &Path, _options: &LoadOptions) -> Result<RobotDescription> {
    Err(KinematicsError::FormatDisabled { path: path.to_path_buf(), format: "xacro", feature: "xacro" })
}
