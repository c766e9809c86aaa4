//! JointErrors: shapes, the row accessor against the row-major layout, typed errors.

use faultline_composite::{Input, InputError, JointErrors, Quantity};

#[test]
fn rows_are_the_row_major_layout() {
    let e = JointErrors::new(vec![0.1, 0.2, 0.3], (0..9).map(f64::from).collect()).unwrap();
    assert_eq!(e.dof(), 3);
    for i in 0..3 {
        let want: Vec<f64> = (0..3).map(|j| (i * 3 + j) as f64).collect();
        assert_eq!(e.gradient_row(i), want.as_slice());
    }
}

#[test]
fn bad_shapes_and_values_are_typed_errors() {
    assert_eq!(
        JointErrors::new(vec![0.1, 0.2], vec![0.0; 3]),
        Err(InputError::WrongLength { input: Input::JointErrorGradient, expected: 4, got: 3 })
    );
    assert!(matches!(
        JointErrors::new(vec![0.1, f64::INFINITY], vec![0.0; 4]),
        Err(InputError::NonFinite { quantity: Quantity::JointError, joint: 2, .. })
    ));
    // Entry (row 2, column 1) of the gradient names joint 2, the row.
    assert!(matches!(
        JointErrors::new(vec![0.1, 0.2], vec![0.0, 0.0, f64::NAN, 0.0]),
        Err(InputError::NonFinite { quantity: Quantity::JointErrorGradient, joint: 2, .. })
    ));
    let e = JointErrors::zeros(2);
    assert!(e.check(2).is_ok());
    assert_eq!(e.check(3), Err(InputError::WrongLength { input: Input::JointErrors, expected: 3, got: 2 }));
}
