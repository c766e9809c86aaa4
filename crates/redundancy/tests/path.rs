//! Path tracking with gradient projection, the extended and the augmented Jacobian: the
//! task error stays below 1e-9 at every pose, the joint values inside the limits, and
//! each method's invariant holds (extended: ∇f ⟂ null space by an independent SVD;
//! augmented: f equals its start value).

mod common;

use common::planar3;
use faultline_kinematics::{Frames, Limits};
use faultline_redundancy::{
    track, ClosureCriterion, Criterion, GpOptions, NewtonOptions, TaskKind, TrackMethod, TrackOptions,
    TrackStop,
};
use nalgebra::{DMatrix, DVector, Isometry3};

fn wave() -> ClosureCriterion {
    ClosureCriterion::new("wave", |q: &[f64]| {
        (q[0] - 0.3).cos() + 0.5 * q[1].sin() * q[2].cos() + 0.2 * (2.0 * q[2]).sin()
    })
}

fn path() -> Vec<Isometry3<f64>> {
    (0..=40).map(|k| Isometry3::translation(0.61 + 0.004 * k as f64, -1.92 + 0.006 * k as f64, 0.0)).collect()
}

#[test]
fn every_method_tracks_the_path_and_keeps_its_invariant() {
    let mut chain = planar3();
    for j in &mut chain.joints {
        j.limits = Some(Limits { lower: -3.0, upper: 3.0 });
    }
    let c = wave();
    let start = [-0.9, -1.0323, 1.7];
    let start = {
        // Onto the first pose first (any point on its loop).
        let t = faultline_redundancy::Task::new(TaskKind::Plane, path()[0]);
        let mut q = start.to_vec();
        let mut f = Frames::new(&chain);
        let mut s = faultline_redundancy::ProjectionScratch::new(3);
        faultline_redundancy::project_onto_task(&chain, &t, &mut q, &mut f, &mut s, &Default::default())
            .unwrap();
        q
    };
    let f0 = c.value(&Frames::at(&chain, &start).unwrap(), &start);
    for method in
        [TrackMethod::GradientProjection { steps_per_pose: 5 }, TrackMethod::Extended, TrackMethod::Augmented]
    {
        let tr = track(
            &chain,
            TaskKind::Plane,
            &path(),
            &c,
            &start,
            &TrackOptions { method, gp: GpOptions::default(), newton: NewtonOptions::default() },
        )
        .unwrap();
        assert_eq!(tr.stop, TrackStop::Completed, "{method:?}: {:?}", tr.stop);
        assert_eq!(tr.q.len(), path().len());
        for k in 0..tr.q.len() {
            assert!(tr.task_error[k] < 1e-9, "{method:?} pose {k}: {}", tr.task_error[k]);
            assert!(chain.within_limits(&tr.q[k]));
            match method {
                TrackMethod::Augmented => assert!((tr.value[k] - f0).abs() < 1e-9),
                TrackMethod::Extended => {
                    let f = Frames::at(&chain, &tr.q[k]).unwrap();
                    let full = f.tool_jacobian();
                    let j = DMatrix::from_fn(2, 3, |r, s| full[(r, s)]);
                    let pinv = j.clone().svd(true, true).pseudo_inverse(1e-12).unwrap();
                    let mut g = vec![0.0; 3];
                    c.gradient(&f, &tr.q[k], &mut g);
                    let g = DVector::from_vec(g);
                    let pg = (&g - &pinv * (&j * &g)).norm();
                    assert!(pg < 1e-7, "pose {k}: projected gradient {pg}");
                }
                TrackMethod::GradientProjection { .. } => {
                    if k > 0 {
                        // Monotone improvement is not guaranteed along a moving target, but f
                        // should not jump.
                        assert!((tr.value[k] - tr.value[k - 1]).abs() < 0.2);
                    }
                }
            }
        }
    }
}
