//! `Robot::load` chooses the loader by extension; a format whose feature is off, or an
//! unknown extension, is a typed error naming the file.

use std::path::Path;

use faultline_kinematics::{KinematicsError, LoadOptions, Robot};

#[test]
fn an_unknown_extension_is_unknown_file_type() {
    let e = Robot::load(Path::new("robots/arm.yaml"), &LoadOptions::default()).unwrap_err();
    assert!(
        matches!(&e, KinematicsError::UnknownFileType { path, extension } if path == Path::new("robots/arm.yaml") && extension == "yaml"),
        "{e}"
    );
    assert!(e.to_string().contains("robots/arm.yaml"), "{e}");
    let e = Robot::load(Path::new("robots/arm"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(&e, KinematicsError::UnknownFileType { extension, .. } if extension.is_empty()), "{e}");
}

#[cfg(not(feature = "dh-file"))]
#[test]
fn dh_files_need_the_dh_file_feature() {
    let e = Robot::load(Path::new("robots/arm.toml"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(&e, KinematicsError::FormatDisabled { feature: "dh-file", .. }), "{e}");
}

#[cfg(not(feature = "urdf"))]
#[test]
fn urdf_files_need_the_urdf_feature() {
    for file in ["robots/arm.urdf", "robots/arm.XML"] {
        let e = Robot::load(Path::new(file), &LoadOptions::default()).unwrap_err();
        assert!(matches!(&e, KinematicsError::FormatDisabled { feature: "urdf", .. }), "{file}: {e}");
    }
}

#[cfg(feature = "dh-file")]
#[test]
fn a_dh_file_loads_with_home_added() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/link12.toml");
    let robot = Robot::load(&path, &LoadOptions::default()).unwrap();
    assert_eq!(robot.source, path);
    assert_eq!(robot.configurations["home"].len(), 12);
}
