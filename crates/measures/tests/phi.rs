//! φ: even, non-negative, zero at zero, and its derivative equals finite differences.

use faultline_measures::{EuclideanDistance, PathLength, Phi, PhiKind};
use proptest::prelude::*;

proptest! {
    #[test]
    fn phi_properties(q in -6.0..6.0f64) {
        for phi in [&PathLength as &dyn Phi, &EuclideanDistance] {
            prop_assert!(phi.value(q) >= 0.0);
            prop_assert!((phi.value(q) - phi.value(-q)).abs() <= 1e-15 * phi.value(q).max(1.0));
            let h = 1e-6;
            let fd = (phi.value(q + h) - phi.value(q - h)) / (2.0 * h);
            prop_assert!((fd - phi.derivative(q)).abs() < 1e-7 * (1.0 + fd.abs()), "{}: {} vs {}", phi.name(), fd, phi.derivative(q));
        }
        // (3) as printed, 2(1 − cos q̃), equals the cancellation-free 4 sin²(q̃/2).
        prop_assert!((EuclideanDistance.value(q) - 2.0 * (1.0 - q.cos())).abs() < 1e-14);
    }
}

#[test]
fn names_parse_back() {
    for (name, kind) in [("euclidean", PhiKind::Euclidean), ("path-length", PhiKind::PathLength)] {
        assert_eq!(name.parse::<PhiKind>().unwrap(), kind);
        assert_eq!(kind.phi().name(), name);
    }
    assert!("cubic".parse::<PhiKind>().is_err());
    assert_eq!(PathLength.value(0.0), 0.0);
    assert_eq!(EuclideanDistance.value(0.0), 0.0);
    // Euclidean distance of a point at unit radius turned by π is the diameter: e² = 4.
    assert!((EuclideanDistance.value(std::f64::consts::PI) - 4.0).abs() < 1e-15);
}

proptest! {
    /// The batch forms give what one joint at a time gives, bit for bit: every half angle
    /// within π/4 (the polynomial batch), or some beyond it (`trig::sin_cos` per joint).
    #[test]
    fn batches_equal_one_joint_at_a_time(q in proptest::collection::vec(-1.5..1.5f64, 0..12), far in -7.0..7.0f64) {
        for q in [q.clone(), [q.as_slice(), &[far]].concat()] {
            for phi in [&PathLength as &dyn Phi, &EuclideanDistance] {
                let (mut v, mut dv, mut d) = (vec![0.0; q.len()], vec![0.0; q.len()], vec![0.0; q.len()]);
                phi.values(&q, &mut v);
                phi.values_and_derivatives(&q, &mut dv, &mut d);
                for (i, qi) in q.iter().enumerate() {
                    prop_assert_eq!(v[i].to_bits(), phi.value(*qi).to_bits(), "{} at {}", phi.name(), qi);
                    prop_assert_eq!((dv[i], d[i]), phi.value_and_derivative(*qi));
                    prop_assert_eq!(d[i], phi.derivative(*qi));
                }
            }
        }
    }
}
