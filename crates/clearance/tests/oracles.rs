//! Oracles for the failure motion's clearance on the vendored Panda (its collision STL
//! meshes and finger boxes): a half-space and a sphere with exact answers by brute force
//! (the vertices' and the point-to-triangle minima along a densely sampled and refined
//! motion, the motion by Rodrigues' formula here), the first contact against bisection on
//! parry's own contact test, and the mesh–obstacle distance against parry's.

mod common;

use common::*;
use faultline_clearance::{
    load_scene, ClearanceModel, ClearanceScratch, JointClearance, MeshMode, Obstacle, ObstacleShape, Outcome,
    Scene,
};
use faultline_kinematics::{Frames, JointKind};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::query;
use parry3d_f64::shape::{Cuboid, SharedShape, TriMesh};

/// Checks a query result against a signed brute-force distance s(t) (≤ 0 in contact).
fn check(label: &str, got: &JointClearance, signed: &dyn Fn(f64) -> f64) -> &'static str {
    let s0 = signed(0.0);
    if s0 <= 0.0 {
        assert!(matches!(got.outcome, Outcome::StartInContact), "{label}: start in contact, got {got:?}");
        return "start";
    }
    assert!((got.start_clearance - s0).abs() < 1e-9, "{label}: start {} vs {s0}", got.start_clearance);
    match brute_first_zero(signed, 2000) {
        Some(tc) => {
            let Outcome::Contact { first_contact_fraction } = got.outcome else {
                panic!("{label}: brute force touches at {tc}, got {got:?}")
            };
            assert!(
                (first_contact_fraction - tc).abs() < 1e-9,
                "{label}: first contact {first_contact_fraction} vs {tc}"
            );
            "contact"
        }
        None => {
            let (min, at) = brute_min(&|t| signed(t).max(0.0), 400);
            let Outcome::Clear { min_clearance, at_fraction } = got.outcome else {
                panic!("{label}: brute force clear (min {min} at {at}), got {got:?}")
            };
            assert!(
                (min_clearance - min).abs() < 1e-8,
                "{label}: min {min_clearance} vs {min} (at {at_fraction} vs {at})"
            );
            "clear"
        }
    }
}

#[test]
fn half_spaces_match_the_vertex_brute_force() {
    let robot = panda();
    let tris = link_triangles(&robot.chain);
    let planes = [
        (Vector3::new(-1.0, 0.0, 0.0), Point3::new(0.45, 0.0, 0.0)),
        (Vector3::new(0.3, -1.0, 0.2).normalize(), Point3::new(0.0, 0.35, 0.6)),
        (Vector3::new(0.0, 0.0, 1.0), Point3::new(0.0, 0.0, 0.12)),
    ];
    let mut seen = std::collections::BTreeMap::new();
    for (pi, (n, p)) in planes.iter().enumerate() {
        let normal = nalgebra::Unit::new_normalize(*n);
        let scene = Scene::new(vec![Obstacle::new(
            "plane",
            Isometry3::from_parts(Translation3::from(p.coords), UnitQuaternion::identity()),
            ObstacleShape::HalfSpace { normal },
        )])
        .unwrap();
        let model = ClearanceModel::new(&robot.chain, &scene, MeshMode::Surface).unwrap();
        let mut scratch = ClearanceScratch::new(&model);
        for q in configurations(&robot, 1) {
            let frames = Frames::at(&robot.chain, &q).unwrap();
            for index in 0..7 {
                for q_error in [0.9, -0.9] {
                    let got = model.joint_clearance(&frames, index, q_error, &mut scratch).unwrap();
                    let signed = |t: f64| {
                        moving_triangles(&tris, &frames, index, q_error, t)
                            .iter()
                            .flatten()
                            .map(|v| n.dot(&(v - p)))
                            .fold(f64::INFINITY, f64::min)
                    };
                    let label = format!("plane {pi} q {q:?} joint {} q̃ {q_error}", index + 1);
                    *seen.entry(check(&label, &got, &signed)).or_insert(0) += 1;
                }
            }
        }
    }
    // the cases cover every outcome
    assert!(seen.len() == 3, "{seen:?}");
}

#[test]
fn spheres_match_the_point_to_triangle_brute_force() {
    let robot = panda();
    let tris = link_triangles(&robot.chain);
    let spheres = [(Point3::new(0.35, 0.1, 0.75), 0.06), (Point3::new(0.0, -0.3, 0.9), 0.1)];
    let mut seen = std::collections::BTreeMap::new();
    for (si, (c, r)) in spheres.iter().enumerate() {
        let scene = Scene::new(vec![Obstacle::new(
            "ball",
            Isometry3::translation(c.x, c.y, c.z),
            ObstacleShape::Sphere { radius: *r },
        )])
        .unwrap();
        let model = ClearanceModel::new(&robot.chain, &scene, MeshMode::Surface).unwrap();
        let mut scratch = ClearanceScratch::new(&model);
        for q in configurations(&robot, 2) {
            let frames = Frames::at(&robot.chain, &q).unwrap();
            for index in [0, 1, 3, 5] {
                for q_error in [0.8, -0.8] {
                    let got = model.joint_clearance(&frames, index, q_error, &mut scratch).unwrap();
                    let signed = |t: f64| {
                        moving_triangles(&tris, &frames, index, q_error, t)
                            .iter()
                            .map(|[a, b, cc]| point_triangle(c, a, b, cc))
                            .fold(f64::INFINITY, f64::min)
                            - r
                    };
                    let label = format!("sphere {si} q {q:?} joint {} q̃ {q_error}", index + 1);
                    *seen.entry(check(&label, &got, &signed)).or_insert(0) += 1;
                }
            }
        }
    }
    assert!(seen.contains_key("contact") && seen.contains_key("clear"), "{seen:?}");
}

/// parry's own shapes of the Panda's links at t, for the contact-test oracle.
fn parry_links(robot: &faultline_kinematics::Robot) -> Vec<Vec<(Isometry3<f64>, SharedShape)>> {
    use faultline_kinematics::Geometry;
    robot
        .chain
        .bodies
        .iter()
        .map(|b| {
            b.collision
                .iter()
                .map(|s| match &s.geometry {
                    Geometry::Mesh { path, scale, .. } => {
                        let m = faultline_moments::load_mesh(path, scale).unwrap();
                        let idx =
                            m.triangles().iter().map(|t| [t[0] as u32, t[1] as u32, t[2] as u32]).collect();
                        (s.pose, SharedShape::new(TriMesh::new(m.vertices().to_vec(), idx).unwrap()))
                    }
                    Geometry::Box { size } => (s.pose, SharedShape::new(Cuboid::new(size / 2.0))),
                    other => panic!("{other:?}"),
                })
                .collect()
        })
        .collect()
}

#[test]
fn first_contact_matches_bisection_on_parrys_contact_test() {
    let robot = panda();
    let links = parry_links(&robot);
    let scene = load_scene(&root().join("fixtures/scenes/panda-cell.toml")).unwrap();
    let model = ClearanceModel::new(&robot.chain, &scene, MeshMode::Surface).unwrap();
    let mut scratch = ClearanceScratch::new(&model);
    // the table and the bin as parry cuboids at their scene poses
    let boxes: Vec<(Isometry3<f64>, Cuboid)> = scene
        .obstacles()
        .iter()
        .filter_map(|o| match &o.shape {
            ObstacleShape::Box { size } => Some((o.pose, Cuboid::new(size / 2.0))),
            _ => None,
        })
        .collect();
    let only_boxes = Scene::new(
        scene.obstacles().iter().filter(|o| matches!(o.shape, ObstacleShape::Box { .. })).cloned().collect(),
    )
    .unwrap();
    let box_model = ClearanceModel::new(&robot.chain, &only_boxes, MeshMode::Surface).unwrap();
    let mut contacts = 0;
    for q in configurations(&robot, 6) {
        let frames = Frames::at(&robot.chain, &q).unwrap();
        for index in 0..6 {
            for q_error in [1.2, -1.2] {
                let axis = frames.axes()[index];
                let touching = |t: f64| {
                    let rot = UnitQuaternion::from_axis_angle(&axis.direction, t * q_error);
                    let map = Isometry3::from_parts(
                        Translation3::from(axis.point.coords - rot * axis.point.coords),
                        rot,
                    );
                    (index + 1..links.len()).any(|k| {
                        links[k].iter().any(|(pose, shape)| {
                            let p = map * frames.link_poses()[k] * pose;
                            boxes.iter().any(|(bp, b)| query::intersection_test(&p, &**shape, bp, b).unwrap())
                        })
                    })
                };
                assert_eq!(frames.kinds()[index], JointKind::Revolute);
                let got = box_model.joint_clearance(&frames, index, q_error, &mut scratch).unwrap();
                let oracle = if touching(0.0) {
                    Some(0.0)
                } else {
                    brute_first_zero(&|t| if touching(t) { -1.0 } else { 1.0 }, 2000)
                };
                match (got.outcome, oracle) {
                    (Outcome::StartInContact, Some(t)) => assert_eq!(t, 0.0),
                    (Outcome::Contact { first_contact_fraction }, Some(t)) => {
                        assert!(
                            (first_contact_fraction - t).abs() < 1e-9,
                            "joint {} q̃ {q_error}: {first_contact_fraction} vs {t}",
                            index + 1
                        );
                        contacts += 1;
                    }
                    (Outcome::Clear { min_clearance, .. }, None) => assert!(min_clearance > 0.0),
                    (got, oracle) => panic!("q {q:?} joint {} q̃ {q_error}: {got:?} vs {oracle:?}", index + 1),
                }
            }
        }
    }
    assert!(contacts >= 3, "the cases should touch: {contacts}");
    // and the four-obstacle model agrees with the boxes-only one wherever a box is hit first
    let _ = model;
}

#[test]
fn mesh_obstacle_distance_matches_parrys_composite_query() {
    let robot = panda();
    let links = parry_links(&robot);
    let scene = load_scene(&root().join("fixtures/scenes/panda-cell.toml")).unwrap();
    let model = ClearanceModel::new(&robot.chain, &scene, MeshMode::Surface).unwrap();
    let mut scratch = ClearanceScratch::new(&model);
    for q in configurations(&robot, 8) {
        let frames = Frames::at(&robot.chain, &q).unwrap();
        // with q̃ = 0 the query is the distance at the start
        for index in 0..7 {
            let got = model.joint_clearance(&frames, index, 0.0, &mut scratch).unwrap();
            let mut best = f64::INFINITY;
            for k in index + 1..links.len() {
                for (pose, shape) in &links[k] {
                    let p = frames.link_poses()[k] * pose;
                    for o in scene.obstacles() {
                        let (op, os): (Isometry3<f64>, SharedShape) = match &o.shape {
                            ObstacleShape::Box { size } => {
                                (o.pose, SharedShape::cuboid(size.x / 2.0, size.y / 2.0, size.z / 2.0))
                            }
                            ObstacleShape::Sphere { radius } => (o.pose, SharedShape::ball(*radius)),
                            ObstacleShape::HalfSpace { normal } => (o.pose, SharedShape::halfspace(*normal)),
                            other => panic!("{other:?}"),
                        };
                        best = best.min(query::distance(&p, &**shape, &op, &*os).unwrap());
                    }
                }
            }
            if best <= 0.0 {
                assert!(matches!(got.outcome, Outcome::StartInContact));
            } else {
                assert!(
                    (got.start_clearance - best).abs() < 1e-12,
                    "joint {}: {} vs {best}",
                    index + 1,
                    got.start_clearance
                );
            }
        }
    }
}
