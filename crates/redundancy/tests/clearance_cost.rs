//! The clearance criterion against the clearance query it is made of: its value is minus the
//! least joint severity, the soft-min lies within τ log n below the hard min, and its
//! central-difference gradient agrees with a wider central difference of the value.

use std::path::Path;

use faultline_clearance::{load_scene, ClearanceModel, ClearanceScratch, JointClearance, MeshMode};
use faultline_failures::parse_failure;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_redundancy::{ClearanceCost, Criterion};

fn panda() -> Robot {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf");
    Robot::load(&urdf, &LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() }).unwrap()
}

#[test]
fn value_soft_min_and_gradient() {
    let robot = panda();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let scene = load_scene(&root.join("fixtures/scenes/panda-cell.toml")).unwrap();
    let model = || ClearanceModel::new(&robot.chain, &scene, MeshMode::Hull).unwrap();
    let failure = || parse_failure("calibration:0.3", &robot).unwrap();
    let hard = ClearanceCost::new(robot.chain.clone(), failure(), model(), true);
    let tau = 0.005;
    let soft = ClearanceCost::new(robot.chain.clone(), failure(), model(), true).smoothed(tau);
    let q = [0.3, -0.2, 0.1, -1.2, 0.2, 1.0, 0.4];
    let frames = Frames::at(&robot.chain, &q).unwrap();
    // the hard value is minus the least severity of the query's own results
    let m = model();
    let errors = [0.3; 7];
    let direct = m.clearances(&frames, &errors, true, &mut ClearanceScratch::new(&m)).unwrap();
    let least = direct.iter().map(JointClearance::severity).fold(f64::INFINITY, f64::min);
    assert_eq!(hard.value(&frames, &q), -least);
    // soft-min: below the min by at most τ log n (the cost, its negative, above by as much)
    let (h, s) = (hard.value(&frames, &q), soft.value(&frames, &q));
    assert!(s >= h && s <= h + tau * 7f64.ln() + 1e-15, "{h} {s}");
    // the gradient (central differences, step 1e-6) against a 1e-4 central difference of the value
    let mut g = [0.0; 7];
    soft.gradient(&frames, &q, &mut g);
    for i in 0..7 {
        let mut f = [0.0; 2];
        for (k, step) in [1e-4, -1e-4].into_iter().enumerate() {
            let mut qq = q;
            qq[i] += step;
            f[k] = soft.value(&Frames::at(&robot.chain, &qq).unwrap(), &qq);
        }
        let wide = (f[0] - f[1]) / 2e-4;
        assert!((g[i] - wide).abs() < 1e-3 * (1.0 + wide.abs()), "joint {}: {} vs {wide}", i + 1, g[i]);
    }
}
