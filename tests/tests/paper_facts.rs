//! Identity 6 (paper facts): with the hand fixed at pose (37), o_1 and o_n of an object in
//! the K-1207i's last frame do not change along the self-motion, while o_5 does.

use faultline_kinematics::rng::SeededRng;
use faultline_kinematics::{solve_ik, Frames, IkOptions, LoadOptions, Robot};
use faultline_measures::{multi_object_gradients, EuclideanDistance, MeasureScratch, Measures, Object};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_tests::{fixture, pose37};
use nalgebra::DVector;

/// A unit vector spanning the Jacobian's null space (6 × 7, rank 6).
fn null_direction(frames: &Frames) -> DVector<f64> {
    let jac = frames.tool_jacobian();
    let m = jac.transpose() * &jac; // 7 × 7, one zero eigenvalue
    let eig = m.symmetric_eigen();
    let (k, _) =
        eig.eigenvalues.iter().enumerate().fold(
            (0, f64::INFINITY),
            |best, (i, &v)| {
                if v < best.1 {
                    (i, v)
                } else {
                    best
                }
            },
        );
    eig.eigenvectors.column(k).into_owned()
}

/// An IK solution of pose (37) at least 0.3 rad inside every joint limit, so that the
/// self-motion is free to move (deterministic starts).
fn interior_solution(robot: &Robot) -> Vec<f64> {
    let chain = &robot.chain;
    let margin = |q: &[f64]| {
        q.iter()
            .zip(&chain.joints)
            .map(|(v, j)| j.limits.map_or(f64::INFINITY, |l| (v - l.lower).min(l.upper - v)))
            .fold(f64::INFINITY, f64::min)
    };
    let mut rng = SeededRng::xorshift(12345);
    for _ in 0..200 {
        let start = rng.q_inside(chain);
        if let Ok(sol) = solve_ik(chain, &pose37(), &start, &IkOptions::default()) {
            if margin(&sol.q) > 0.3 {
                return sol.q;
            }
        }
    }
    panic!("no interior IK solution of pose (37) found");
}

#[test]
fn first_and_last_joint_measures_are_constant_along_self_motion() {
    let robot = Robot::load(&fixture("robots/k1207i.toml"), &LoadOptions::default()).unwrap();
    let chain = &robot.chain;
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let l = moments[7];
    assert!((l.m - 4.0 * 0.06f64.powi(3)).abs() < 1e-15, "the L is four 0.06 m cubes");
    let errors = faultline_tests::constant_errors(&[0.1; 7]).unwrap();
    let mut ws = MeasureScratch::new(7);
    let mut out = Measures::new(7);
    let mut q = interior_solution(&robot);
    let frames = Frames::at(chain, &q).unwrap();
    multi_object_gradients(
        &frames,
        &Object { link: 7, moments: &l },
        &EuclideanDistance,
        &errors,
        &mut ws,
        &mut out,
    )
    .unwrap();
    let start = out.value.clone();
    // The gradients of o_1 and o_7 are orthogonal to the self-motion; o_5's is not.
    let v = null_direction(&frames);
    let along = |i: usize, out: &Measures| {
        out.gradient_row(i - 1).iter().zip(v.iter()).map(|(g, v)| g * v).sum::<f64>()
    };
    assert!(along(1, &out).abs() < 1e-12 * start[0], "∇o_1 · v = {}", along(1, &out));
    assert!(along(7, &out).abs() < 1e-12 * start[0].max(start[6]), "∇o_7 · v = {}", along(7, &out));
    assert!(along(5, &out).abs() > 1e-6 * start[4], "o_5 should change along the self-motion");
    // A finite self-motion: step along the null space, project back onto pose (37) by IK.
    let mut moved_o5 = false;
    let mut previous = v.clone();
    for _ in 0..10 {
        let f = Frames::at(chain, &q).unwrap();
        let mut v = null_direction(&f);
        if v.dot(&previous) < 0.0 {
            v = -v; // keep going the same way round the self-motion
        }
        previous = v.clone();
        let trial: Vec<f64> = q.iter().zip(v.iter()).map(|(a, b)| a + 0.05 * b).collect();
        q = solve_ik(chain, &pose37(), &trial, &IkOptions::default()).unwrap().q;
        let f = Frames::at(chain, &q).unwrap();
        multi_object_gradients(
            &f,
            &Object { link: 7, moments: &l },
            &EuclideanDistance,
            &errors,
            &mut ws,
            &mut out,
        )
        .unwrap();
        assert!((out.value[0] - start[0]).abs() < 1e-9 * start[0], "o_1 {} vs {}", out.value[0], start[0]);
        assert!((out.value[6] - start[6]).abs() < 1e-9 * start[6], "o_7 {} vs {}", out.value[6], start[6]);
        moved_o5 |= (out.value[4] - start[4]).abs() > 1e-3 * start[4];
    }
    assert!(moved_o5, "the self-motion should change o_5");
}
