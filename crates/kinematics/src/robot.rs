//! A robot: its chain plus what the files say around it (gravity, named configurations).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::Vector3;

use crate::chain::Chain;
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
    /// The file's weighting choice (`geometry` or `inertial`), if it states one.
    pub weighting: Option<String>,
}

/// How to pick the chain out of a robot description, and where to find packages.
#[derive(Debug, Clone, Default)]
pub struct LoadOptions {
    /// The base link (URDF); default the root link.
    pub base: Option<String>,
    /// The tip link (URDF); default the end of the longest chain of movable joints.
    pub tip: Option<String>,
    /// Extra folders searched for `package://NAME/...` (before `FAULTLINE_PACKAGE_PATH` and `ROS_PACKAGE_PATH`).
    pub package_paths: Vec<PathBuf>,
}

impl Robot {
    /// Loads a robot file: `.toml` is a D-H robot file, `.urdf`/`.xml` a URDF.
    pub fn load(path: &Path, options: &LoadOptions) -> Result<Self> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        let mut robot = match ext.as_str() {
            "toml" => crate::dh::load_dh_file(path)?,
            "urdf" | "xml" => crate::urdf::load_urdf(path, options)?,
            _ => {
                return Err(KinematicsError::RobotFile {
                    path: path.to_path_buf(),
                    message: "unknown robot file type: expected .toml (D-H) or .urdf".into(),
                })
            }
        };
        robot.ensure_home();
        Ok(robot)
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
                    s.trim().parse::<f64>().map_err(|e| KinematicsError::BadConfiguration {
                        text: text.to_string(),
                        message: format!("'{}': {e}", s.trim()),
                    })
                })
                .collect::<Result<Vec<_>>>()?
        };
        self.chain.check_q(&q)?;
        Ok(q)
    }
}
