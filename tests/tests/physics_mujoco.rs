//! Identity 5 against MuJoCo on MJCF arms: with ρ the links' mass density (MJCF
//! `<inertial>`, or MuJoCo's inertia from the geoms), φ = path length and a 1 rad (1 m)
//! bound, δ̂_i equals M_ii of MuJoCo's joint-space inertia (`mj_fullM`, armature 0), and its
//! gradient equals central differences of M_ii, for the robosuite Jaco and xArm7, the
//! gymnasium Pusher and the synthetic `primitives.xml` at 20 configurations each
//! (`fixtures/reference/mjcf_mujoco.json`, made by `fixtures/reference/mujoco_reference.py`).

use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, MeasureScratch, Measures, PathLength,
};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_tests::{floats, reference_json, repo_root};

#[test]
fn mjcf_delta_hat_equals_mujoco_mass_diagonal_and_its_gradient() {
    let reference = reference_json("mjcf_mujoco.json");
    let models = reference["models"].as_object().unwrap();
    assert_eq!(models.len(), 4);
    let (mut worst_value, mut worst_gradient) = (0.0f64, 0.0f64);
    for (name, model) in models {
        let options =
            LoadOptions { tip: Some(model["tip"].as_str().unwrap().into()), ..LoadOptions::default() };
        let robot = Robot::load(&repo_root().join(model["file"].as_str().unwrap()), &options).unwrap();
        let n = robot.chain.dof();
        let (moments, _) = link_moments(&robot.chain, Weighting::Inertial, MeshPolicy::Hull).unwrap();
        let errors = faultline_tests::constant_errors(&vec![1.0; n]).unwrap();
        let mut ws = MeasureScratch::new(n);
        let (mut out, mut grad) = (Measures::new(n), Measures::new(n));
        for (c, config) in model["configurations"].as_array().unwrap().iter().enumerate() {
            let q = floats(&config["q"]);
            let frames = Frames::at(&robot.chain, &q).unwrap();
            multi_object_measures(&frames, &moments, &PathLength, &errors, &mut ws, &mut out).unwrap();
            multi_object_gradients(&frames, &moments, &PathLength, &errors, &mut ws, &mut grad).unwrap();
            let mii = floats(&config["mass_diagonal"]);
            for i in 0..n {
                let rel = (out.value[i] - mii[i]).abs() / mii[i].abs();
                worst_value = worst_value.max(rel);
                assert!(
                    rel < 1e-8,
                    "{name}, configuration {c}, joint {}: δ̂ {} vs M_ii {} (rel {rel:e})",
                    i + 1,
                    out.value[i],
                    mii[i]
                );
                let fd = floats(&config["mass_diagonal_gradient"][i]);
                // central differences of h = 1e-6 carry ~1e-10 of M_ii's size in rounding
                let scale = mii[i].abs() + fd.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                for j in 0..n {
                    let e = (grad.gradient[i * n + j] - fd[j]).abs() / scale;
                    worst_gradient = worst_gradient.max(e);
                    assert!(
                        e < 1e-6,
                        "{name}, configuration {c}: ∂δ̂_{}/∂q_{} = {} vs MuJoCo differences {} (rel {e:e})",
                        i + 1,
                        j + 1,
                        grad.gradient[i * n + j],
                        fd[j]
                    );
                }
            }
        }
    }
    eprintln!("worst relative error: δ̂ vs M_ii {worst_value:e}, gradient vs differences {worst_gradient:e}");
}
