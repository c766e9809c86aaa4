//! `PackageResolver`: search order, `package.xml` names, environment variables, URI forms.

use std::path::{Path, PathBuf};

use faultline_kinematics::urdf::parse_urdf;
use faultline_kinematics::{Geometry, KinematicsError, LoadOptions, PackageResolver};

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("faultline-package-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn manifest(dir: &Path, name: &str) {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("package.xml"),
        format!("<package format=\"3\">\n  <name>{name}</name>\n</package>\n"),
    )
    .unwrap();
}

fn fixture_urdf() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/robots/urdf-tests/merge_description/urdf/merge.urdf")
        .canonicalize()
        .unwrap()
}

#[test]
fn explicit_folders_come_first() {
    let dir = scratch("explicit");
    std::fs::create_dir_all(dir.join("merge_demo")).unwrap();
    let urdf = fixture_urdf();
    // Without the folder, the fixture's own package (found walking up) is used ...
    let own = PackageResolver::with_search_path(&urdf, vec![]).resolve("package://merge_demo/m.stl").unwrap();
    assert_eq!(own, urdf.parent().unwrap().parent().unwrap().join("m.stl"));
    // ... with it, the explicit folder wins.
    let r = PackageResolver::with_search_path(&urdf, vec![dir.clone()]);
    assert_eq!(r.resolve("package://merge_demo/meshes/m.stl").unwrap(), dir.join("merge_demo/meshes/m.stl"));
    // And through parse_urdf, LoadOptions::package_paths is that folder list.
    let text = std::fs::read_to_string(&urdf).unwrap();
    let options = LoadOptions { package_paths: vec![dir.clone()], ..LoadOptions::default() };
    let robot = parse_urdf(&text, &urdf, &options).unwrap();
    let base_mesh = robot.chain.bodies[0]
        .collision
        .iter()
        .find_map(|s| match &s.geometry {
            Geometry::Mesh { path, .. } => Some(path.clone()),
            _ => None,
        })
        .unwrap();
    assert_eq!(base_mesh, dir.join("merge_demo/meshes/base.stl"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn search_folders_match_names_manifests_and_nested_manifests() {
    let dir = scratch("search");
    // The search folder itself is the package (by its manifest).
    manifest(&dir.join("self_pkg_folder"), "self_pkg");
    // A package two and three levels down in a workspace, named only by its manifest.
    manifest(&dir.join("ws/src/repo/deep_folder"), "deep_pkg");
    manifest(&dir.join("ws/src/shallow_folder"), "shallow_pkg");
    // Four levels down is too deep.
    manifest(&dir.join("ws/a/b/c/too_deep"), "too_deep_pkg");
    let urdf = dir.join("elsewhere/robot.urdf");
    let r = PackageResolver::with_search_path(&urdf, vec![dir.join("self_pkg_folder"), dir.join("ws")]);
    assert_eq!(r.resolve("package://self_pkg/x.stl").unwrap(), dir.join("self_pkg_folder/x.stl"));
    assert_eq!(r.resolve("package://deep_pkg/x.stl").unwrap(), dir.join("ws/src/repo/deep_folder/x.stl"));
    assert_eq!(r.resolve("package://shallow_pkg/x.stl").unwrap(), dir.join("ws/src/shallow_folder/x.stl"));
    // A folder called NAME inside a search folder needs no manifest.
    assert_eq!(r.resolve("package://src/x.stl").unwrap(), dir.join("ws/src/x.stl"));
    match r.resolve("package://too_deep_pkg/x.stl") {
        Err(KinematicsError::PackageNotFound { package, searched, path, .. }) => {
            assert_eq!(package, "too_deep_pkg");
            assert_eq!(path, urdf);
            let folders: Vec<&str> = searched.split(", ").collect();
            assert_eq!(folders[0], dir.join("self_pkg_folder").to_str().unwrap());
            assert_eq!(folders[1], dir.join("ws").to_str().unwrap());
            assert_eq!(folders[2], dir.join("elsewhere").to_str().unwrap());
            // The upward walk stops below the file-system root (issue 11).
            assert!(!folders.contains(&"/"), "{folders:?}");
        }
        other => panic!("expected PackageNotFound, got {other:?}"),
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn walking_up_finds_named_folders_manifests_and_siblings() {
    let dir = scratch("walk");
    manifest(&dir.join("my_robot_description"), "my_robot");
    std::fs::create_dir_all(dir.join("my_robot_description/urdf")).unwrap();
    std::fs::create_dir_all(dir.join("shared_meshes")).unwrap();
    let urdf = dir.join("my_robot_description/urdf/r.urdf");
    let r = PackageResolver::with_search_path(&urdf, vec![]);
    assert_eq!(r.resolve("package://my_robot/m.stl").unwrap(), dir.join("my_robot_description/m.stl"));
    assert_eq!(
        r.resolve("package://my_robot_description/m.stl").unwrap(),
        dir.join("my_robot_description/m.stl")
    );
    // A sibling folder of an ancestor.
    assert_eq!(r.resolve("package://shared_meshes/a/m.stl").unwrap(), dir.join("shared_meshes/a/m.stl"));
    // `package://NAME` alone names the package folder.
    assert_eq!(r.resolve("package://my_robot").unwrap(), dir.join("my_robot_description"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn uri_forms() {
    let r = PackageResolver::with_search_path(Path::new("/robots/arm/urdf/arm.urdf"), vec![]);
    assert_eq!(r.resolve("file:///abs/m.stl").unwrap(), PathBuf::from("/abs/m.stl"));
    assert_eq!(r.resolve("/abs/m.stl").unwrap(), PathBuf::from("/abs/m.stl"));
    assert_eq!(r.resolve("m.stl").unwrap(), PathBuf::from("/robots/arm/urdf/m.stl"));
    assert_eq!(r.resolve("./a/./m.stl").unwrap(), PathBuf::from("/robots/arm/urdf/a/m.stl"));
    assert_eq!(r.resolve("../meshes/m.stl").unwrap(), PathBuf::from("/robots/arm/urdf/../meshes/m.stl"));
    assert_eq!(r.resolve("file://relative/m.stl").unwrap(), PathBuf::from("/robots/arm/urdf/relative/m.stl"));
    assert!(matches!(
        r.resolve("https://example.invalid/m.stl"),
        Err(KinematicsError::UnsupportedUri { .. })
    ));
    // Relative robot file names give relative mesh paths.
    let rel = PackageResolver::with_search_path(Path::new("robots/r.urdf"), vec![]);
    assert_eq!(rel.resolve("./m.stl").unwrap(), PathBuf::from("robots/m.stl"));
    let bare = PackageResolver::with_search_path(Path::new("r.urdf"), vec![]);
    assert_eq!(bare.resolve("m.stl").unwrap(), PathBuf::from("m.stl"));
    assert_eq!(bare.resolve("./m.stl").unwrap(), PathBuf::from("./m.stl"));
}

#[test]
fn a_relative_robot_path_still_walks_up() {
    // Tests run in the crate folder; this relative path climbs to the fixture.
    let rel = Path::new("../../fixtures/robots/urdf-tests/merge_description/urdf/merge.urdf");
    assert!(rel.exists());
    let r = PackageResolver::new(rel, &[]);
    let p = r.resolve("package://merge_demo/meshes/base.stl").unwrap();
    let pkg = p.parent().unwrap().parent().unwrap().canonicalize().unwrap();
    assert_eq!(pkg, fixture_urdf().parent().unwrap().parent().unwrap());
}

/// Environment variables are read by `PackageResolver::new`. The variables are set only
/// in a child process (this test binary, rerun for `env_child`), never in this one.
#[test]
fn environment_variables_are_searched() {
    let dir = scratch("env");
    std::fs::create_dir_all(dir.join("faultline_env/env_pkg")).unwrap();
    std::fs::create_dir_all(dir.join("ros_env/ros_pkg")).unwrap();
    std::fs::create_dir_all(dir.join("ros_env/env_pkg")).unwrap();
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "env_child", "--ignored", "--nocapture", "--test-threads=1"])
        .env("FAULTLINE_PACKAGE_TEST_ROOT", &dir)
        .env("FAULTLINE_PACKAGE_PATH", format!("/nonexistent/a::{}", dir.join("faultline_env").display()))
        .env("ROS_PACKAGE_PATH", dir.join("ros_env"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "child failed:\n{stdout}\n{}", String::from_utf8_lossy(&out.stderr));
    assert!(stdout.contains("env_child checked"), "the child did not run its checks:\n{stdout}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The child of [`environment_variables_are_searched`]: ignored in a plain run (it needs the
/// variables the parent sets) and a failure when run without them, never a silent pass.
#[test]
#[ignore = "run in a child process by environment_variables_are_searched, which sets its variables"]
fn env_child() {
    let root = std::env::var_os("FAULTLINE_PACKAGE_TEST_ROOT").map(PathBuf::from).expect(
        "FAULTLINE_PACKAGE_TEST_ROOT unset: env_child is run by environment_variables_are_searched, not alone",
    );
    let r = PackageResolver::new(Path::new("/nonexistent/r.urdf"), &[root.join("explicit")]);
    // FAULTLINE_PACKAGE_PATH comes before ROS_PACKAGE_PATH; empty entries are skipped.
    assert_eq!(r.resolve("package://env_pkg/m.stl").unwrap(), root.join("faultline_env/env_pkg/m.stl"));
    assert_eq!(r.resolve("package://ros_pkg/m.stl").unwrap(), root.join("ros_env/ros_pkg/m.stl"));
    let searched = r.searched();
    assert_eq!(
        &searched[..4],
        [
            root.join("explicit"),
            PathBuf::from("/nonexistent/a"),
            root.join("faultline_env"),
            root.join("ros_env")
        ]
    );
    println!("env_child checked");
}

/// Regression: the upward walk went to the file-system root, so `package://etc/passwd`
/// resolved to `/etc/passwd`. The walk stops below the root (and at a repository's root).
#[test]
fn a_package_named_like_a_root_folder_does_not_resolve_to_it() {
    let dir = scratch("walk-root");
    let r = PackageResolver::with_search_path(&dir.join("robot.urdf"), vec![]);
    let e = r.resolve("package://etc/passwd").unwrap_err();
    assert!(matches!(e, KinematicsError::PackageNotFound { .. }), "{e}");
    assert!(r.searched().iter().all(|p| p.parent().is_some()), "{:?}", r.searched());
    // A repository root ends the walk: nothing above it is searched.
    std::fs::create_dir_all(dir.join("repo/.git")).unwrap();
    std::fs::create_dir_all(dir.join("repo/robots/arm")).unwrap();
    let r = PackageResolver::with_search_path(&dir.join("repo/robots/arm/arm.urdf"), vec![]);
    let last = r.searched().last().cloned().unwrap();
    assert!(last.ends_with("repo"), "{last:?}");
}
