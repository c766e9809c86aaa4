//! Tests of `src/robot.rs`: per-link moments of a chain, against trimesh's numbers for the
//! vendored Franka Panda's collision meshes and Pinocchio's merged inertials.

use std::path::PathBuf;

use faultline_kinematics::{Chain, Geometry, Inertial, LinkBody, LoadOptions, Robot, Shape};
use faultline_moments::{
    convex_hull, link_moments, load_mesh, load_mesh_object, MeshNotice, MeshPolicy, Moments, MomentsError,
    Notice, Solid, Source, Weighting,
};
use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
use serde_json::Value;

mod common;
use common::{assert_close, rel, rel_m, repo};

fn json(name: &str) -> Value {
    let text = std::fs::read_to_string(repo().join("fixtures/reference").join(name)).expect("reference JSON");
    serde_json::from_str(&text).unwrap()
}

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::from_iterator(v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
}

fn mat3(v: &Value) -> Matrix3<f64> {
    let rows: Vec<Vector3<f64>> = v.as_array().unwrap().iter().map(vec3).collect();
    Matrix3::from_rows(&[rows[0].transpose(), rows[1].transpose(), rows[2].transpose()])
}

/// Volume, centroid, inertia about the centroid and about the mesh origin of every Panda
/// collision mesh equal trimesh's to 1e-6 relative (they are all watertight); their convex
/// hulls equal trimesh's hulls too (the hull policy's numbers).
#[test]
fn panda_collision_meshes_match_trimesh() {
    let reference = json("panda_trimesh.json");
    let meshes = reference["meshes"].as_object().unwrap();
    assert!(meshes.len() >= 9);
    for (rel_path, e) in meshes {
        let path = repo().join(rel_path);
        let scale = vec3(&e["scale"]);
        let mut notices = Vec::new();
        let check = |what: &str, m: &Moments, r: &Value| {
            let (v, c, ic, io) = (
                r["volume"].as_f64().unwrap(),
                vec3(&r["center_mass"]),
                mat3(&r["inertia_com"]),
                mat3(&r["inertia_origin"]),
            );
            println!(
                "{rel_path} {what}: volume rel {:.1e}, inertia_com rel {:.1e}",
                rel(m.m, v),
                rel_m(&m.inertia_centroid().unwrap(), &ic)
            );
            assert!(rel(m.m, v) < 1e-6, "{rel_path} {what}: volume {} vs {v}", m.m);
            let size = ic.norm().sqrt().max(c.norm());
            assert!(
                (m.centroid().unwrap() - c).norm() < 1e-6 * size.max(1e-3),
                "{rel_path} {what}: centroid"
            );
            assert!(
                rel_m(&m.inertia_centroid().unwrap(), &ic) < 1e-6,
                "{rel_path} {what}: inertia_com {}",
                rel_m(&m.inertia_centroid().unwrap(), &ic)
            );
            assert!(rel_m(&m.inertia, &io) < 1e-6, "{rel_path} {what}: inertia_origin");
        };
        let watertight = e["is_watertight"].as_bool().unwrap();
        let obj = load_mesh_object(
            &path,
            &scale,
            if watertight { MeshPolicy::Error } else { MeshPolicy::Hull },
            &mut notices,
        )
        .unwrap();
        if watertight {
            check("mesh", &obj.moments(1.0), e);
        } else {
            check("hull policy", &obj.moments(1.0), &e["hull"]);
            assert!(notices
                .iter()
                .any(|n| matches!(n, Notice::Mesh { kind: MeshNotice::ConvexHull { .. }, .. })));
        }
        let mesh = load_mesh(&path, &scale).unwrap();
        let hull = Solid::new(&convex_hull(mesh.vertices(), &path).unwrap()).unwrap();
        check("hull", &hull.moments(1.0), &e["hull"]);
        assert_eq!(
            mesh.vertices().len() as u64,
            e["vertices"].as_u64().unwrap(),
            "{rel_path}: welded vertices"
        );
    }
}

fn panda() -> Robot {
    let urdf =
        repo().join("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf");
    let options = LoadOptions {
        base: Some("panda_link0".into()),
        tip: Some("panda_hand".into()),
        package_paths: vec![repo().join("fixtures/robots/panda")],
        xacro_args: vec![],
    };
    Robot::load(&urdf, &options).expect("the vendored Panda URDF loads")
}

/// Per-link m at ρ = 1 m⁻³ of the Panda URDF (collision geometry) against the trimesh
/// volumes: links 0..=6 are one mesh each; link 7 holds link7.stl, hand.stl (merged through
/// the fixed joints) and the finger boxes.
#[test]
fn panda_link_moments_geometry() {
    let robot = panda();
    let reference = json("panda_trimesh.json");
    let (moments, notices) = link_moments(&robot.chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    assert_eq!(moments.len(), robot.chain.dof() + 1);
    let volume = |file: &str| {
        reference["meshes"]
            .as_object()
            .unwrap()
            .iter()
            .find(|(k, _)| k.ends_with(&format!("collision/{file}")))
            .map(|(_, e)| e["volume"].as_f64().unwrap())
            .unwrap()
    };
    for k in 0..=6 {
        let v = volume(&format!("link{k}.stl"));
        println!("link {k} ({}): m = {:.9e}, trimesh {:.9e}", robot.chain.bodies[k].name, moments[k].m, v);
        assert!(rel(moments[k].m, v) < 1e-6, "link {k}");
    }
    let fingers: f64 = robot.chain.bodies[7]
        .collision
        .iter()
        .filter_map(|s| match s.geometry {
            Geometry::Box { size } => Some(size.x * size.y * size.z),
            _ => None,
        })
        .sum();
    let v7 = volume("link7.stl") + volume("hand.stl") + fingers;
    println!(
        "link 7 ({}): m = {:.9e}, trimesh link7 + hand + finger boxes {:.9e}",
        robot.chain.bodies[7].name, moments[7].m, v7
    );
    assert!(rel(moments[7].m, v7) < 1e-6);
    println!("notices: {notices:?}");
}

/// Full moments (m, h, I about the link origin) of the Panda's collision geometry against
/// trimesh's mass properties, each mesh placed where the URDF puts it: links 0..=6 hold
/// their mesh at the link origin; link 7 holds link7.stl there and hand.stl at the hand
/// frame Tz(0.107)·Rz(−π/4) (panda_joint8, panda_hand_joint), plus the finger boxes.
#[test]
fn panda_link_moments_geometry_place_every_mesh() {
    let robot = panda();
    let reference = json("panda_trimesh.json");
    let (moments, _) = link_moments(&robot.chain, Weighting::Geometry, MeshPolicy::Error).unwrap();
    let trimesh = |file: &str| {
        let (_, e) = reference["meshes"]
            .as_object()
            .unwrap()
            .iter()
            .find(|(k, _)| k.ends_with(&format!("collision/{file}")))
            .unwrap();
        Moments::from_inertial(
            e["volume"].as_f64().unwrap(),
            vec3(&e["center_mass"]),
            mat3(&e["inertia_com"]),
        )
    };
    for k in 0..=6 {
        assert_close(&moments[k], &trimesh(&format!("link{k}.stl")), 1e-6);
    }
    let hand =
        Isometry3::new(Vector3::new(0.0, 0.0, 0.107), Vector3::new(0.0, 0.0, -std::f64::consts::FRAC_PI_4));
    let boxes: Moments = robot.chain.bodies[7]
        .collision
        .iter()
        .filter_map(|s| match s.geometry {
            Geometry::Box { size } => {
                Some(faultline_moments::Cuboid::new(size).unwrap().moments(1.0).transformed(&s.pose))
            }
            _ => None,
        })
        .sum();
    let expect = trimesh("link7.stl") + trimesh("hand.stl").transformed(&hand) + boxes;
    assert_close(&moments[7], &expect, 1e-6);
    // the hand's mesh matters: without its placement the sum would be far off
    let misplaced = trimesh("link7.stl") + trimesh("hand.stl") + boxes;
    assert!(moments[7].relative_difference(&misplaced) > 1e-3);
}

/// A rotated `<inertial><origin rpy>` is applied once: the URDF tensor is in the rotated
/// inertial frame, so the link-frame inertia is R I Rᵀ about the placed centre of mass.
#[test]
fn rotated_inertial_origin_is_applied_once() {
    let urdf = r#"<robot name="r">
      <link name="base"/>
      <link name="arm">
        <inertial>
          <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
          <mass value="2"/>
          <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
        </inertial>
      </link>
      <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
        <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>"#;
    let robot = faultline_kinematics::parse_urdf(urdf, "r.urdf".as_ref(), &LoadOptions::default()).unwrap();
    let (m, _) = link_moments(&robot.chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
    // yaw 90°: the inertial frame's x is the link's y, so I_xx and I_yy swap
    let expect = Moments::from_inertial(
        2.0,
        Vector3::new(0.1, 0.2, 0.3),
        Matrix3::from_diagonal(&Vector3::new(2.0, 1.0, 3.0)),
    );
    assert_close(&m[1], &expect, 1e-12);
}

/// With the inertial weighting, each link's moments are its merged URDF inertials, which
/// Pinocchio's reference gives in the chain link frames.
#[test]
fn panda_link_moments_inertial_match_pinocchio() {
    let robot = panda();
    let reference = json("panda_pinocchio.json");
    let (moments, _) = link_moments(&robot.chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
    for li in reference["link_inertials"].as_array().unwrap() {
        let k = li["link"].as_u64().unwrap() as usize;
        let expect =
            Moments::from_inertial(li["mass"].as_f64().unwrap(), vec3(&li["com"]), mat3(&li["inertia_com"]));
        assert_close(&moments[k], &expect, 1e-9);
    }
}

fn shape(geometry: Geometry, pose: Isometry3<f64>, density: Option<f64>) -> Shape {
    Shape { pose, geometry, density }
}

#[test]
fn interest_object_precedence_and_densities() {
    let cube = |s: f64| Geometry::Box { size: Vector3::repeat(s) };
    let pose = Isometry3::translation(0.0, 0.0, 1.0);
    let bodies = vec![
        LinkBody { name: "base".into(), visual: vec![shape(cube(1.0), pose, None)], ..Default::default() },
        LinkBody {
            name: "objects-win".into(),
            objects: vec![shape(
                Geometry::Points { points: vec![Point3::new(1.0, 0.0, 0.0)], weights: vec![2.0] },
                Isometry3::identity(),
                Some(3.0),
            )],
            collision: vec![shape(cube(1.0), pose, None)],
            visual: vec![shape(cube(2.0), pose, None)],
            inertials: vec![(
                pose,
                Inertial { mass: 5.0, com: Vector3::x(), inertia_com: Matrix3::identity() },
            )],
            ..Default::default()
        },
        LinkBody {
            name: "collision-wins".into(),
            collision: vec![
                shape(cube(1.0), pose, Some(2.0)),
                shape(Geometry::Sphere { radius: 0.1 }, Isometry3::identity(), None),
            ],
            visual: vec![shape(cube(2.0), pose, None)],
            ..Default::default()
        },
        LinkBody { name: "empty".into(), ..Default::default() },
    ];
    let joints = (0..3)
        .map(|i| faultline_kinematics::Joint {
            name: format!("j{i}"),
            kind: faultline_kinematics::JointKind::Revolute,
            limits: None,
            before: Isometry3::identity(),
            axis: Vector3::z_axis(),
            after: Isometry3::identity(),
        })
        .collect();
    let chain = Chain::new("test", joints, bodies, Isometry3::identity()).unwrap();
    let (m, notices) = link_moments(&chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    assert_eq!(m.len(), 4);
    assert!((m[0].m - 1.0).abs() < 1e-15 && (m[0].h.z - 1.0).abs() < 1e-15);
    assert!(notices.iter().any(|n| matches!(n, Notice::VisualFallback { link } if link == "base")));
    assert!(notices
        .iter()
        .any(|n| n.to_string() == "link base: no collision geometry: using its visual geometry"));
    assert_eq!(m[1].m, 6.0);
    let sphere = 4.0 / 3.0 * std::f64::consts::PI * 1e-3;
    assert!((m[2].m - (2.0 + sphere)).abs() < 1e-15);
    assert_eq!(m[3], Moments::zero());
    assert!(notices.iter().any(|n| matches!(n, Notice::NoGeometry { link } if link == "empty")));
    let (inertial, _) = link_moments(&chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
    let expect = Moments::from_inertial(5.0, Vector3::new(1.0, 0.0, 1.0), Matrix3::identity());
    assert_close(&inertial[1], &expect, 1e-15);
}

#[test]
fn errors_name_the_link_and_the_file() {
    let missing = PathBuf::from("/nonexistent/mesh.stl");
    let body = LinkBody {
        name: "broken".into(),
        collision: vec![shape(
            Geometry::Mesh { path: missing.clone(), uri: "x".into(), scale: Vector3::repeat(1.0) },
            Isometry3::identity(),
            None,
        )],
        ..Default::default()
    };
    let chain = Chain::new("bad", vec![], vec![body], Isometry3::identity()).unwrap();
    let e = link_moments(&chain, Weighting::Geometry, MeshPolicy::Hull).unwrap_err();
    let MomentsError::Link { index: 0, link, source } = &e else { panic!("{e}") };
    assert_eq!(link, "broken");
    assert!(matches!(**source, MomentsError::Io { ref path, .. } if path == &missing));
    assert!(e.to_string().contains("broken") && e.to_string().contains("mesh.stl"));
    // a bad primitive
    let body = LinkBody {
        name: "neg".into(),
        collision: vec![shape(Geometry::Sphere { radius: -1.0 }, Isometry3::identity(), None)],
        ..Default::default()
    };
    let chain = Chain::new("bad", vec![], vec![body], Isometry3::identity()).unwrap();
    assert!(matches!(
        link_moments(&chain, Weighting::Geometry, MeshPolicy::Hull),
        Err(MomentsError::Link { .. })
    ));
}

#[test]
fn weighting_names() {
    assert_eq!("inertial".parse::<Weighting>().unwrap(), Weighting::Inertial);
    assert_eq!(Weighting::default().as_str(), "geometry");
    assert!(matches!("x".parse::<Weighting>(), Err(MomentsError::UnknownWeighting { text }) if text == "x"));
    assert_eq!("Geometry".parse::<Weighting>().unwrap(), Weighting::Geometry);
}

/// The mesh cache was keyed by file and scale only: a mesh read under one policy was
/// reused under another (an open mesh accepted as its hull under `Error`), and a mesh's
/// notices (the policy warning naming it) reached only the first link that used it.
#[test]
fn mesh_cache_keys_on_the_policy_and_repeats_notices() {
    let dir = common::temp_dir("cache");
    let cube = faultline_moments::Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let v = cube.vertices();
    let mut stl = String::from("solid open\n");
    for t in &cube.triangles()[1..] {
        stl += "facet normal 0 0 0\nouter loop\n";
        for &i in t {
            stl += &format!("vertex {} {} {}\n", v[i].x, v[i].y, v[i].z);
        }
        stl += "endloop\nendfacet\n";
    }
    stl += "endsolid open\n";
    let path = dir.join("open.stl");
    std::fs::write(&path, stl).unwrap();
    let mesh = Shape {
        pose: Isometry3::identity(),
        geometry: Geometry::Mesh { path: path.clone(), uri: "open.stl".into(), scale: Vector3::repeat(1.0) },
        density: None,
    };
    let body =
        |name: &str| LinkBody { name: name.into(), collision: vec![mesh.clone()], ..Default::default() };
    let mut cache = faultline_moments::MeshCache::default();
    let mut notices = Vec::new();
    let hull = faultline_moments::body_moments(
        &body("a"),
        Weighting::Geometry,
        MeshPolicy::Hull,
        &mut cache,
        &mut notices,
    )
    .unwrap();
    assert!((hull.m - 1.0).abs() < 1e-12);
    let e = faultline_moments::body_moments(
        &body("b"),
        Weighting::Geometry,
        MeshPolicy::Error,
        &mut cache,
        &mut notices,
    );
    assert!(matches!(e, Err(MomentsError::OpenMesh { .. })), "{e:?}");
    // both links using the mesh report the hull choice
    let joint = faultline_kinematics::Joint {
        name: "j".into(),
        kind: faultline_kinematics::JointKind::Revolute,
        limits: None,
        before: Isometry3::identity(),
        axis: Vector3::z_axis(),
        after: Isometry3::identity(),
    };
    let chain =
        Chain::new("two", vec![joint], vec![body("first"), body("second")], Isometry3::identity()).unwrap();
    let (_, notices) = link_moments(&chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    for link in ["first", "second"] {
        assert!(
            notices.iter().any(|n| n.link() == Some(link)
                && matches!(n, Notice::Mesh { path, kind: MeshNotice::ConvexHull { .. }, .. } if path.ends_with("open.stl"))
                && n.to_string().starts_with(&format!("link {link}: "))),
            "{link}: {notices:?}"
        );
    }
}
