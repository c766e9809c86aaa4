//! Distances on the vendored Panda (collision STL meshes, finger boxes) against the
//! panda-cell obstacles, compared with Pinocchio + coal (fixtures/reference/
//! clearance_coal_reference.py writes fixtures/reference/panda_cell_coal.json).
//!
//! For each configuration, obstacle and joint i, the query's start clearance (q̃ = 0: the
//! least distance of links i..7 to that obstacle) against the least coal distance over the
//! same links. Tolerance 1e-9 m (measured: 2.4e-11 m): both compute exact triangle–primitive distances by GJK
//! (coal on its BVH triangle model, parry on its triangles), so they agree to GJK's
//! convergence (1e-7 relative or better); coal signs penetration negative, parry reports 0,
//! so a non-positive coal distance must be a start in contact.

mod common;

use common::*;
use faultline_clearance::{load_scene, ClearanceModel, ClearanceScratch, MeshMode, Outcome, Scene};
use faultline_kinematics::Frames;

#[test]
fn start_distances_match_coal() {
    let robot = panda();
    let text = std::fs::read_to_string(root().join("fixtures/reference/panda_cell_coal.json")).unwrap();
    let reference: serde_json::Value = serde_json::from_str(&text).unwrap();
    let cell = load_scene(&root().join("fixtures/scenes/panda-cell.toml")).unwrap();
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for obstacle in cell.obstacles() {
        let scene = Scene::new(vec![obstacle.clone()]).unwrap();
        let model = ClearanceModel::new(&robot.chain, &scene, MeshMode::Surface).unwrap();
        let mut scratch = ClearanceScratch::new(&model);
        for c in reference["configurations"].as_array().unwrap() {
            let q: Vec<f64> = c["q"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
            let frames = Frames::at(&robot.chain, &q).unwrap();
            for index in 0..7 {
                let coal = (index + 1..=7)
                    .map(|k| c["distances"][format!("panda_link{k}")][&obstacle.name].as_f64().unwrap())
                    .fold(f64::INFINITY, f64::min);
                let got = model.joint_clearance(&frames, index, 0.0, &mut scratch).unwrap();
                if coal <= 0.0 {
                    assert_eq!(
                        got.outcome,
                        Outcome::StartInContact,
                        "{} q {q:?} joint {}",
                        obstacle.name,
                        index + 1
                    );
                } else {
                    let err = (got.start_clearance - coal).abs();
                    assert!(
                        err < 1e-9,
                        "{} q {q:?} joint {}: {} vs coal {coal}",
                        obstacle.name,
                        index + 1,
                        got.start_clearance
                    );
                    worst = worst.max(err);
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 300, "{compared}");
    eprintln!("coal: {compared} distances, largest difference {worst:.3e} m");
}
