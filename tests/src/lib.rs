//! Shared helpers for the workspace tests: fixture paths and reference JSON.

use std::path::PathBuf;

/// The repository root (one folder above this crate).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A file under `fixtures/`.
pub fn fixture(rel: &str) -> PathBuf {
    repo_root().join("fixtures").join(rel)
}

/// The vendored Franka Panda URDF.
pub fn panda_urdf() -> PathBuf {
    fixture("robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf")
}

/// Reads and parses a JSON file under `fixtures/reference/`.
pub fn reference_json(name: &str) -> serde_json::Value {
    let path = fixture("reference").join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A JSON array of numbers as a Vec.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

/// The paper's hand pose (37) for the K-1207i.
pub fn pose37() -> nalgebra::Isometry3<f64> {
    let r = nalgebra::Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(-0.25, -0.60, 0.0),
        nalgebra::UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(r)),
    )
}

/// Constant joint errors (one value per joint, zero gradient) for the measures' oracles.
pub fn constant_errors(
    values: &[f64],
) -> faultline_composite::check::Result<faultline_composite::JointErrors> {
    let n = values.len();
    faultline_composite::JointErrors::new(values.to_vec(), vec![0.0; n * n])
}
