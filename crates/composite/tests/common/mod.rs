//! Helpers shared by the composite crate's tests.

use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

/// A rigid-body inertial: mass (kg), centre of mass (m) and inertia about it (kg·m²).
pub type Inertial = (f64, Vector3<f64>, Matrix3<f64>);

/// Link moments from `inertials` (links 1..n), frame 0 (the base) carrying a mass too: no
/// joint moves it, so no outboard sum may hold it.
pub fn with_base(inertials: &[Inertial]) -> Vec<Moments> {
    let base = Moments::from_inertial(3.0, Vector3::new(0.1, 0.2, 0.3), Matrix3::identity());
    std::iter::once(base)
        .chain(inertials.iter().map(|(m, c, i)| Moments::from_inertial(*m, *c, *i)))
        .collect()
}
