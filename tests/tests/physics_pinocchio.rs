//! Identity 5: with ρ the links' mass density (URDF `<inertial>`), φ = path length and a
//! 1 rad bound, δ̂_i equals M_ii of Pinocchio's CRBA for the vendored Franka Panda
//! (`fixtures/reference/panda_pinocchio.json`, made by `fixtures/reference/pinocchio_reference.py`),
//! both from the frames and straight from q ([`multi_object_measures_from_q`]).

use faultline_composite::LocalChain;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::{
    multi_object_measures, multi_object_measures_from_q, MeasureScratch, Measures, PathLength,
};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_tests::{floats, panda_urdf, reference_json};

#[test]
fn panda_delta_hat_equals_crba_diagonal() {
    let reference = reference_json("panda_pinocchio.json");
    let options = LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() };
    let robot = Robot::load(&panda_urdf(), &options).unwrap();
    let n = robot.chain.dof();
    assert_eq!(n, 7);
    let (moments, _) = link_moments(&robot.chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
    let errors = faultline_tests::constant_errors(&[1.0; 7]).unwrap();
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let mut fused = Measures::new(n);
    let local = LocalChain::new(&robot.chain);
    // every Panda joint placement is a right angle: the pass turns nothing but the joints
    assert_eq!(local.permutations(), 2 * n - 1);
    let configs = reference["configurations"].as_array().unwrap();
    assert!(configs.len() >= 20);
    for (c, config) in configs.iter().enumerate() {
        let q = floats(&config["q"]);
        let frames = Frames::at(&robot.chain, &q).unwrap();
        multi_object_measures(&frames, &moments, &PathLength, &errors, &mut ws, &mut out).unwrap();
        multi_object_measures_from_q(&local, &q, &moments, &PathLength, &errors, &mut ws, &mut fused)
            .unwrap();
        let mass = config["mass_matrix"].as_array().unwrap();
        for i in 0..n {
            let mii = mass[i].as_array().unwrap()[i].as_f64().unwrap();
            for (how, value) in [("from the frames", out.value[i]), ("straight from q", fused.value[i])] {
                let rel = (value - mii).abs() / mii.abs();
                assert!(
                    rel < 1e-9,
                    "configuration {c}, joint {}: δ̂ {how} {value} vs M_ii {mii} (rel {rel:e})",
                    i + 1
                );
            }
        }
    }
}
