//! Arguments and helpers shared by every command.

use std::path::PathBuf;

use faultline_kinematics::{LoadOptions, Robot};

/// The error type of the commands: any library error, shown as one line.
pub type CliResult<T> = Result<T, Box<dyn std::error::Error>>;

/// Which robot to load and how to cut its chain.
#[derive(Debug, Clone, clap::Args)]
pub struct RobotArgs {
    /// Robot file: a D-H robot file (.toml) or a URDF (.urdf).
    #[arg(long)]
    pub robot: PathBuf,
    /// URDF base link (default: the root link).
    #[arg(long)]
    pub base: Option<String>,
    /// URDF tip link (default: the end of the longest chain of movable joints).
    #[arg(long)]
    pub tip: Option<String>,
    /// Extra folders to search for `package://NAME/...` meshes (repeatable).
    #[arg(long = "package-path")]
    pub package_path: Vec<PathBuf>,
}

impl RobotArgs {
    /// Loads the robot these arguments name.
    pub fn load(&self) -> CliResult<Robot> {
        let options = LoadOptions {
            base: self.base.clone(),
            tip: self.tip.clone(),
            package_paths: self.package_path.clone(),
        };
        Ok(Robot::load(&self.robot, &options)?)
    }
}

/// A 3-vector as a JSON-friendly array.
pub fn arr3(v: &nalgebra::Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// A 3×3 matrix as rows.
pub fn rows3(m: &nalgebra::Matrix3<f64>) -> [[f64; 3]; 3] {
    [[m[(0, 0)], m[(0, 1)], m[(0, 2)]], [m[(1, 0)], m[(1, 1)], m[(1, 2)]], [m[(2, 0)], m[(2, 1)], m[(2, 2)]]]
}
