//! Algorithmic redundancy on the paper's Sec. VII 12-link arm at hand pose (39): after
//! minimising o_6 (0.1 rad calibration error on the L), o_6 equals φ·λ_min(I − (1/m)HᵀH)
//! of (38) to 1e-9 relative (gradient projection with the reduced-Newton polish); the joint-6 axis passes through the L's centroid along the least-inertia
//! eigenvector (the predicted line); the null space of [J; H_6] has dimension 2, and
//! motion in it keeps the hand pose and o_6 while the axis stays on that line.

mod common;

use common::{robot, ObjectError};
use faultline_kinematics::{solve_ik_restarts, Frames, IkOptions};
use faultline_redundancy::{
    algorithmic_null_space, optimize, project_onto_task, Criterion, GpOptions, ProjectionOptions,
    ProjectionScratch, StopReason, Task, TaskKind,
};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

fn pose39() -> Isometry3<f64> {
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    Isometry3::from_parts(
        Translation3::new(-1.10, -0.60, 0.40),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

/// The distance from the L's centroid to the joint-6 axis line and 1 − |cos| of the angle
/// between the axis and the least-inertia direction, at q.
fn line_errors(chain: &faultline_kinematics::Chain, q: &[f64]) -> (f64, f64) {
    let f = Frames::at(chain, q).unwrap();
    let (mut m, mut h, mut inertia) = (0.0, Vector3::zeros(), Matrix3::zeros());
    for s in &chain.bodies[12].objects {
        let faultline_kinematics::Geometry::Box { size } = &s.geometry else { unreachable!() };
        let v = size.x * size.y * size.z;
        let c = s.pose.translation.vector;
        m += v;
        h += c * v;
        inertia += (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * v
            + Matrix3::identity() * (v * size.x * size.x / 6.0);
    }
    let c = h / m;
    let ic = inertia - (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
    let eig = ic.symmetric_eigen();
    let k = (0..3).min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b])).unwrap();
    let t = f.link_poses()[12];
    let centroid = t * nalgebra::Point3::from(c);
    let v3 = t.rotation * eig.eigenvectors.column(k).into_owned();
    let ax = &f.axes()[5];
    let z = ax.direction.into_inner();
    let d = (centroid - ax.point).cross(&z).norm();
    (d, 1.0 - z.dot(&v3).abs())
}

#[test]
fn sec7_o6_global_minimum_leaves_two_degrees_of_freedom() {
    let r = robot("fixtures/robots/link12.toml", None);
    let chain = &r.chain;
    let c = ObjectError::new(chain, 6, 0.1);
    let target = pose39();
    let task = Task::new(TaskKind::Pose, target);
    let ik = IkOptions::default();
    let global = c.global_minimum();
    // Gradient projection from several IK solutions: the best reaches (38)'s bound.
    let mut best: Option<faultline_redundancy::Optimum> = None;
    let mut reached = 0;
    for seed in 0..6u64 {
        let Ok(sol) = solve_ik_restarts(chain, &target, &r.configurations["home"], &ik, 20, seed) else {
            continue;
        };
        let opt = optimize(
            chain,
            &task,
            &c,
            &sol.q,
            &GpOptions { max_iterations: 2000, newton_polish: 50, ..GpOptions::default() },
        )
        .unwrap();
        reached += 1;
        assert!(opt.task_error < 1e-9);
        assert!(opt.value >= global * (1.0 - 1e-9), "{} below the bound {global}", opt.value);
        if best.as_ref().is_none_or(|b| opt.value < b.value) {
            best = Some(opt);
        }
    }
    // Every seed's restarts reach pose (39): six starts optimized and bounded below.
    assert_eq!(reached, 6, "seeds whose IK reached pose (39)");
    let best = best.expect("IK reached pose (39)");
    println!("stop {:?}, projected gradient {:e}", best.stop, best.projected_gradient_norm);
    // First-order gradient projection crawls along this degenerate minimum (35k iterations
    // to 4e-9 relative); the reduced-Newton polish converges.
    assert_eq!(best.stop, StopReason::Converged, "{best:?}");
    // The polish ends before its cap of 50, when no step lowers o_6 any more: this minimum
    // needs 15–23 steps depending on rounding, and a cap of 20 once ended the CLI's run at
    // `max-iterations` with joint 6's axis 5e-8 m off the line (`tests/paper.rs` checks it).
    assert!(best.polish_steps < 50, "the polish ran to its cap: {best:?}");
    let rel = (best.value - global) / global;
    println!(
        "12-link at (39): o_6 = {:.15e}, phi*lambda_min = {global:.15e}, relative {rel:e}, {} iterations",
        best.value, best.iterations
    );
    assert!(rel.abs() < 1e-9, "relative gap {rel}");
    let (d, ang) = line_errors(chain, &best.q);
    assert!(d < 1e-10 && ang < 1e-12, "axis 6 off the predicted line: distance {d}, 1-|cos| {ang}");
    // The null space of [J; H_6] at the optimum.
    let alg = algorithmic_null_space(chain, &task, &c, &best.q, 1e4).unwrap();
    println!("singular values of [J; H_6]: {:?}", alg.singular_values.as_slice());
    assert_eq!(alg.dimension, 2, "singular values {}", alg.singular_values);
    // Move along the null space, back onto the task: hand pose, o_6 and the line hold.
    let mut checked = 0;
    for col in 0..2 {
        for eps in [1e-3, -1e-3] {
            let mut q: Vec<f64> =
                best.q.iter().enumerate().map(|(i, v)| v + eps * alg.basis[(i, col)]).collect();
            let mut f = Frames::new(chain);
            let mut s = ProjectionScratch::new(12);
            project_onto_task(chain, &task, &mut q, &mut f, &mut s, &ProjectionOptions::default()).unwrap();
            let o6 = c.value(&Frames::at(chain, &q).unwrap(), &q);
            assert!((o6 - global) / global < 1e-5, "o_6 rose by {} relative", (o6 - global) / global);
            let (d, ang) = line_errors(chain, &q);
            assert!(d < 1e-5 && ang < 1e-5, "distance {d}, 1-|cos| {ang}");
            checked += 1;
        }
    }
    assert_eq!(checked, 4);
}
