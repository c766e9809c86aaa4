//! Costs over several anticipated failures.

use faultline_composite::{Input, InputError, Quantity};
use faultline_measures::{weighted_cost, Measures, MeasuresError};

#[test]
fn weighted_sum_of_values_and_gradients() {
    let mut m = Measures::new(2);
    m.value = vec![1.0, 10.0];
    m.gradient = vec![1.0, 2.0, 3.0, 4.0];
    let mut g = vec![0.0; 2];
    let f = weighted_cost(&[2.0, 0.5], &m, &mut g).unwrap();
    assert_eq!(f, 7.0);
    assert_eq!(g, vec![3.5, 6.0]);
    assert!(matches!(
        weighted_cost(&[1.0], &m, &mut g),
        Err(MeasuresError::Input(InputError::WrongLength { input: Input::Weights, expected: 2, got: 1 }))
    ));
    assert!(matches!(
        weighted_cost(&[1.0, f64::NAN], &m, &mut g),
        Err(MeasuresError::Input(InputError::NonFinite { quantity: Quantity::Weight, joint: 2, .. }))
    ));
}
