//! The TOML scene file: the vendored cell parses to its shapes, and every bad input is a
//! typed error naming the file and the obstacle.

use std::path::Path;

use faultline_clearance::{load_scene, parse_scene, ClearanceError, ObstacleProblem, ObstacleShape};

fn parse(text: &str) -> Result<faultline_clearance::Scene, ClearanceError> {
    parse_scene(text, Path::new("cell.toml"), Path::new("."))
}

fn problem(text: &str) -> (String, ObstacleProblem) {
    match parse(text) {
        Err(ClearanceError::Obstacle { file, obstacle, problem }) => {
            assert_eq!(file.as_deref(), Some(Path::new("cell.toml")));
            (obstacle, problem)
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_vendored_cell_parses() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/scenes/panda-cell.toml");
    let scene = load_scene(&path).unwrap();
    let names: Vec<&str> = scene.obstacles().iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names, ["table", "wall", "bin", "lamp"]);
    assert!(
        matches!(scene.obstacles()[0].shape, ObstacleShape::Box { size } if size.x == 1.4 && size.z == 0.04)
    );
    assert!(matches!(scene.obstacles()[1].shape, ObstacleShape::HalfSpace { normal } if normal.x == 1.0));
    assert!(matches!(scene.obstacles()[3].shape, ObstacleShape::Sphere { radius } if radius == 0.08));
    // rpy is roll, pitch, yaw about fixed axes: the bin's yaw turns x towards y
    let x = scene.obstacles()[2].pose.rotation * nalgebra::Vector3::x();
    assert!((x.y - 0.3f64.sin()).abs() < 1e-15);
}

#[test]
fn every_shape_and_its_alternative_spellings() {
    let s = parse(
        r#"
        [[obstacle]]
        name = "c"
        shape = "cylinder"
        radius = 0.1
        length = 0.5
        [[obstacle]]
        name = "c2"
        shape = "capsule"
        size = [0.1, 0.5]
        [[obstacle]]
        name = "s"
        shape = "sphere"
        size = [0.2]
        [[obstacle]]
        name = "m"
        shape = "mesh"
        file = "x.stl"
        scale = 0.001
        "#,
    )
    .unwrap();
    assert_eq!(s.obstacles()[0].shape, ObstacleShape::Cylinder { radius: 0.1, length: 0.5 });
    assert_eq!(s.obstacles()[1].shape, ObstacleShape::Capsule { radius: 0.1, length: 0.5 });
    assert_eq!(s.obstacles()[2].shape, ObstacleShape::Sphere { radius: 0.2 });
    assert!(
        matches!(&s.obstacles()[3].shape, ObstacleShape::Mesh { path, scale } if path.ends_with("x.stl") && scale.x == 0.001)
    );
}

#[test]
fn bad_obstacles_are_typed_errors_naming_file_and_obstacle() {
    let (o, p) = problem("[[obstacle]]\nname = \"a\"\nshape = \"cone\"\n");
    assert_eq!((o.as_str(), p), ("a", ObstacleProblem::UnknownShape { shape: "cone".into() }));
    let (o, p) = problem("[[obstacle]]\nname = \"t\"\nshape = \"box\"\n");
    assert_eq!((o.as_str(), p), ("t", ObstacleProblem::Missing { field: "size" }));
    let (_, p) = problem("[[obstacle]]\nname = \"t\"\nshape = \"box\"\nsize = [1, -2, 3]\n");
    assert_eq!(p, ObstacleProblem::NotPositive { field: "size", value: -2.0 });
    let (_, p) = problem("[[obstacle]]\nname = \"w\"\nshape = \"half-space\"\nnormal = [0, 0, 0]\n");
    assert_eq!(p, ObstacleProblem::ZeroNormal);
    let (_, p) = problem("[[obstacle]]\nname = \"s\"\nshape = \"sphere\"\nradius = 0.1\ncolour = \"red\"\n");
    assert_eq!(p, ObstacleProblem::UnknownKey { key: "colour".into() });
    let (_, p) = problem("[[obstacle]]\nname = \"s\"\nshape = \"sphere\"\nradius = 0.1\nsize = [1, 2, 3]\n");
    assert_eq!(p, ObstacleProblem::WrongLength { field: "size", expected: 1, got: 3 });
    let (_, p) = problem("[[obstacle]]\nname = \"m\"\nshape = \"mesh\"\n");
    assert_eq!(p, ObstacleProblem::Missing { field: "file" });
    let (o, p) = problem("[[obstacle]]\nshape = \"sphere\"\nradius = 1\n");
    assert_eq!((o.as_str(), p), ("#1", ObstacleProblem::NoName));
    let (_, p) = problem("[[obstacle]]\nname = \"a\"\nshape = \"sphere\"\nradius = 1\n[[obstacle]]\nname = \"a\"\nshape = \"sphere\"\nradius = 2\n");
    assert_eq!(p, ObstacleProblem::DuplicateName);
    let (_, p) = problem("[[obstacle]]\nname = \"a\"\nshape = \"sphere\"\nradius = \"big\"\n");
    assert_eq!(p, ObstacleProblem::NotANumber { field: "radius" });
    assert!(matches!(parse(""), Err(ClearanceError::EmptyScene { .. })));
    assert!(matches!(parse("obstacle = 3"), Err(ClearanceError::Syntax { .. })));
    assert!(matches!(parse("[[obstacle]]\nname = \"a\"\n["), Err(ClearanceError::Syntax { .. })));
    let e = load_scene(Path::new("/nonexistent/cell.toml")).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/cell.toml"), "{e}");
}

#[test]
fn a_missing_mesh_names_the_obstacle() {
    let scene =
        parse("[[obstacle]]\nname = \"fixture\"\nshape = \"mesh\"\nfile = \"no-such.stl\"\n").unwrap();
    let chain =
        faultline_kinematics::dh_chain("one", &[faultline_kinematics::DhLink::revolute(1.0, 0.0, 0.0)])
            .unwrap();
    let e = faultline_clearance::ClearanceModel::new(&chain, &scene, faultline_clearance::MeshMode::Surface)
        .unwrap_err();
    assert!(matches!(&e, ClearanceError::ObstacleMesh { obstacle, .. } if obstacle == "fixture"), "{e}");
    assert!(e.to_string().contains("no-such.stl"), "{e}");
}
