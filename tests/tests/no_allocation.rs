//! The hot path does not allocate once its workspaces exist: forward kinematics
//! (`Frames::update`), Jacobians, failure models and measures with gradients — everything a
//! 1 kHz loop runs per tick. Counted with dhat's heap profiler as the global allocator
//! (this test binary only).

use faultline_composite::JointErrors;
use faultline_failures::parse_failure;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::{
    multi_object_gradients, EuclideanDistance, MeasureScratch, Measures, Object, PathLength,
};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_tests::panda_urdf;
use nalgebra::{Matrix6xX, Point3};

#[global_allocator]
static ALLOC: dhat::Alloc = dhat::Alloc;

#[test]
fn control_loop_tick_does_not_allocate() {
    let options = LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() };
    let robot = Robot::load(&panda_urdf(), &options).unwrap();
    let chain = &robot.chain;
    let n = chain.dof();
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let models = [
        parse_failure("free-swinging", &robot).unwrap(),
        parse_failure("calibration:0.1", &robot).unwrap(),
        parse_failure("locked:4=-1.5", &robot).unwrap(),
    ];
    let mut frames = Frames::new(chain);
    let mut jac = Matrix6xX::zeros(n);
    // made by the free-swinging model, so that its scratch exists before the first tick
    let mut fws = models[0].new_scratch();
    let mut errors = JointErrors::zeros(n);
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let qs = [[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], [0.3, 0.2, -0.4, -1.9, 0.5, 2.0, -0.3]];

    let _profiler = dhat::Profiler::builder().testing().build();
    let before = dhat::HeapStats::get();
    for q in &qs {
        frames.update(chain, q).unwrap();
        let p = Point3::from(frames.tool_pose().translation.vector);
        frames.jacobian_into(n, &p, &mut jac).unwrap();
        for model in &models {
            model.evaluate(&frames, &mut fws, &mut errors).unwrap();
            multi_object_gradients(&frames, &moments, &PathLength, &errors, &mut ws, &mut out).unwrap();
            multi_object_gradients(
                &frames,
                &Object { link: n, moments: &moments[n] },
                &EuclideanDistance,
                &errors,
                &mut ws,
                &mut out,
            )
            .unwrap();
        }
    }
    let after = dhat::HeapStats::get();
    dhat::assert_eq!(after.total_blocks - before.total_blocks, 0);
    // The check can fail: the allocating convenience form is seen.
    let _ = Frames::at(chain, &qs[0]).unwrap();
    let later = dhat::HeapStats::get();
    dhat::assert!(later.total_blocks > after.total_blocks);
}
