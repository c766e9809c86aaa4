//! URDF serial chains (to be written).

use std::path::Path;

use crate::error::{KinematicsError, Result};
use crate::robot::{LoadOptions, Robot};

/// Reads a URDF and extracts the serial chain from the base link to the tip link.
pub fn load_urdf(path: &Path, _options: &LoadOptions) -> Result<Robot> {
    Err(KinematicsError::Urdf { path: path.to_path_buf(), message: "URDF loading is not built yet".into() })
}
