//! Paper Sec. VII, Fig. 9: algorithmic redundancy. The 12-link arm of Table IV holds hand
//! pose (39); a fixed 0.1 rad error on joint 6 moves the L-shaped object on link 12 by
//! o_6(Ω_12). By (38), o_6 is smallest when the joint-6 axis passes through the L's
//! centroid along the eigenvector v_3 of I − (1/m)HᵀH's least eigenvalue, where it equals
//! φ·λ_min(I − (1/m)HᵀH) (H = [h]×, the cross-product matrix of h). A line has four
//! degrees of freedom, the arm has 12 − 6 = 6 of self-motion: two remain at the optimum,
//! the null space of [J; H_6] (H_6 the Hessian of o_6).
//!
//! ```text
//! cargo run --release --example sec7_link12 [-- --quick]
//! ```
//!
//! Prints `name = value` lines: the o_6 that gradient projection reaches, the closed form
//! of (38), their relative gap, and the dimension of the null space of [J; H_6].

use std::error::Error;
use std::path::Path;

use faultline_failures::Calibration;
use faultline_kinematics::{solve_ik_restarts, IkOptions, LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{
    algorithmic_null_space, optimize, CostMeasure, FailureCost, GpOptions, Optimum, Task, TaskKind,
};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};

/// The hand pose (39): approach axis z_12 along −x_0, hand at (−1.10, −0.60, 0.40) m.
fn pose39() -> Isometry3<f64> {
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Isometry3::from_parts(Translation3::new(-1.10, -0.60, 0.40), rotation)
}

fn main() -> Result<(), Box<dyn Error>> {
    // `--quick`: one IK start instead of several.
    let quick = std::env::args().skip(1).any(|a| a == "--quick");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/link12.toml");
    let robot = Robot::load(Path::new(path), &LoadOptions::default())?;
    let chain = &robot.chain;
    let home = robot.configurations.get("home").ok_or("link12.toml names no home")?;
    let (moments, _notices) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;

    // The closed form (38) from link 12's moments (link frame 12; λ_min is frame-free):
    // I − (1/m)HᵀH is the L's inertia tensor about its centroid.
    let l = &moments[12];
    let hx = l.h.cross_matrix();
    let about_centroid = l.inertia - hx.transpose() * hx / l.m;
    let phi = PhiKind::Euclidean.phi().value(0.1); // 2(1 − cos 0.1), eq. (3)
    let closed_form = phi * about_centroid.symmetric_eigenvalues().min();

    // o_6(Ω_12) under a fixed 0.1 rad bound on joint 6 (others 0: they do not enter o_6).
    let mut bounds = vec![0.0; 12];
    bounds[5] = 0.1;
    let model = Calibration::new(bounds)?;
    let object = CostMeasure::Object { link: 12 };
    let cost = FailureCost::single(Box::new(model), PhiKind::Euclidean, moments, object, 5)?;

    // Reach (39) from home (damped least-squares IK with seeded restarts), then minimise o_6
    // by gradient projection. The minimum is degenerate (two flat directions), where
    // first-order steps crawl: a few reduced-Newton steps finish it.
    let target = pose39();
    let task = Task::new(TaskKind::Pose, target);
    let options = GpOptions { max_iterations: 2000, newton_polish: 50, ..GpOptions::default() };
    let mut best: Option<Optimum> = None;
    for seed in 0..if quick { 1 } else { 6 } {
        let ik = solve_ik_restarts(chain, &target, home, &IkOptions::default(), 20, seed)?;
        let opt = optimize(chain, &task, &cost, &ik.q, &options)?;
        if best.as_ref().is_none_or(|b| opt.value < b.value) {
            best = Some(opt);
        }
    }
    let best = best.ok_or("no IK start")?;

    // Algorithmic redundancy: joint rates that keep the hand and, to first order, ∇o_6.
    let null = algorithmic_null_space(chain, &task, &cost, &best.q, 1e4)?;

    println!("o6_min = {:e}", best.value);
    println!("closed_form = {closed_form:e}");
    println!("relative_gap = {:e}", (best.value - closed_form) / closed_form);
    println!("stop = {}", best.stop.as_str());
    println!("iterations = {}", best.iterations);
    println!("task_error = {:e}", best.task_error);
    println!("nullity = {}", null.dimension);
    println!("singular_values = {:?}", null.singular_values.as_slice());
    Ok(())
}
