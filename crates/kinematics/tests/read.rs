//! Tests of `src/read.rs`. One test only: it sets the process-wide limit variable.

use std::io::ErrorKind;
use std::path::Path;

use faultline_kinematics::read::{read_limited, MAX_FILE_BYTES_VAR};
#[cfg(feature = "dh-file")]
use faultline_kinematics::{KinematicsError, LoadOptions, Robot};

/// Loading a robot file over the limit is the kinematics crate's I/O error, naming the variable.
#[cfg(feature = "dh-file")]
fn robot_file_over_the_limit(big: &Path) {
    let e = Robot::load(big, &LoadOptions::default()).unwrap_err();
    assert!(
        matches!(&e, KinematicsError::Io { source, .. } if source.kind() == ErrorKind::FileTooLarge),
        "{e}"
    );
    assert!(e.to_string().contains(MAX_FILE_BYTES_VAR), "{e}");
}

/// Without the D-H loader there is no robot file to load.
#[cfg(not(feature = "dh-file"))]
fn robot_file_over_the_limit(_: &Path) {}

/// Regression: a robot or mesh path that is `/dev/zero` (or any huge file) was read until
/// memory ran out; a file over the limit is an I/O error of kind `FileTooLarge`.
#[test]
fn files_over_the_limit_and_endless_devices_are_refused() {
    // Edition 2021: set_var is safe; this binary has no other test reading the variable.
    std::env::set_var(MAX_FILE_BYTES_VAR, "100");
    let dir = std::env::temp_dir().join(format!("faultline-read-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let big = dir.join("big.toml");
    std::fs::write(&big, format!("name = \"x\"\n# {}\n", "y".repeat(200))).unwrap();
    assert_eq!(read_limited(&big).unwrap_err().kind(), ErrorKind::FileTooLarge);
    robot_file_over_the_limit(&big);
    if Path::new("/dev/zero").exists() {
        assert_eq!(read_limited(Path::new("/dev/zero")).unwrap_err().kind(), ErrorKind::FileTooLarge);
    }
    let small = dir.join("small.txt");
    std::fs::write(&small, "ok").unwrap();
    assert_eq!(read_limited(&small).unwrap(), b"ok");
    std::env::remove_var(MAX_FILE_BYTES_VAR);
}
