//! Tasks: the task Jacobian is the derivative of the tool's task coordinates (central
//! differences of position and of the rotation vector relative to the start, on random
//! D-H chains), the error is target − current on the task rows only, the default target
//! is the start's tool.

mod common;

use common::cases;
use faultline_kinematics::strategies::chain_and_q;
use faultline_kinematics::Frames;
use faultline_redundancy::{Task, TaskKind};
use nalgebra::Matrix6xX;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(48), ..ProptestConfig::default() })]

    #[test]
    fn task_jacobian_is_minus_the_derivative_of_the_error((chain, q) in chain_and_q(2, 8), kind in 0..3usize) {
        let kind = [TaskKind::Plane, TaskKind::Position, TaskKind::Pose][kind];
        let task = Task::at(kind, &chain, &q).unwrap();
        let f = Frames::at(&chain, &q).unwrap();
        prop_assert!(task.error_norm(&f) < 1e-12, "the default target is the start's tool");
        let mut jac = Matrix6xX::zeros(chain.dof());
        task.jacobian_into(&f, &mut jac).unwrap();
        let mask = kind.mask();
        let h = 1e-6;
        let mut x = q.clone();
        for c in 0..chain.dof() {
            x[c] = q[c] + h;
            let ep = task.error(&Frames::at(&chain, &x).unwrap());
            x[c] = q[c] - h;
            let em = task.error(&Frames::at(&chain, &x).unwrap());
            x[c] = q[c];
            for r in 0..6 {
                let fd = -(ep[r] - em[r]) / (2.0 * h);
                prop_assert!((jac[(r, c)] - fd).abs() < 1e-6 * (1.0 + jac[(r, c)].abs()), "row {r} joint {}: {} vs {fd}", c + 1, jac[(r, c)]);
                if mask[r] == 0.0 {
                    prop_assert_eq!(jac[(r, c)], 0.0);
                    prop_assert_eq!(ep[r], 0.0);
                }
            }
        }
    }
}

#[test]
fn rows_and_names() {
    assert_eq!([TaskKind::Pose.rows(), TaskKind::Position.rows(), TaskKind::Plane.rows()], [6, 3, 2]);
    assert_eq!(TaskKind::Plane.as_str(), "plane");
}
