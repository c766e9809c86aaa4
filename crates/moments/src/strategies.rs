//! proptest strategies for moments, poses and sources (feature `proptest`, and in this
//! crate's tests).

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;

use crate::moments::Moments;
use crate::sources::{Cuboid, Points};

/// A finite vector with entries in [-r, r], m.
pub fn vector(r: f64) -> impl Strategy<Value = Vector3<f64>> {
    (-r..=r, -r..=r, -r..=r).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// A rigid pose: rotation uniform enough (any unit quaternion), translation in [-2, 2]³ m.
pub fn isometry() -> impl Strategy<Value = Isometry3<f64>> {
    (vector(2.0), (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)).prop_map(|(t, (w, i, j, k))| {
        let q = nalgebra::Quaternion::new(w, i, j, k);
        let rot =
            if q.norm() > 1e-3 { UnitQuaternion::from_quaternion(q) } else { UnitQuaternion::identity() };
        Isometry3::from_parts(Translation3::from(t), rot)
    })
}

/// Weighted points (1..8 points in [-1, 1]³ m, weights in [0.1, 2]).
pub fn points() -> impl Strategy<Value = Points> {
    prop::collection::vec((vector(1.0), 0.1..2.0f64), 1..8).prop_map(|v| {
        let (p, w): (Vec<_>, Vec<_>) = v.into_iter().map(|(p, w)| (Point3::from(p), w)).unzip();
        Points::new(p, w).unwrap_or_default()
    })
}

/// Physically valid moments: those of a random set of weighted points.
pub fn moments() -> impl Strategy<Value = Moments> {
    points().prop_map(|p| crate::sources::Source::moments(&p, 1.0))
}

/// A posed box with edges in [0.05, 1] m.
pub fn cuboid() -> impl Strategy<Value = Cuboid> {
    (0.05..1.0f64, 0.05..1.0f64, 0.05..1.0f64, isometry())
        .prop_map(|(a, b, c, pose)| Cuboid { pose, size: Vector3::new(a, b, c) })
}

/// A random rigid-body inertial: mass in [0.1, 5] kg, centre of mass within 0.5 m of the
/// frame origin, and a valid inertia about the centre of mass (kg·m²: principal moments
/// of a box-like body, which always satisfy the triangle inequality, in random axes).
pub fn inertial() -> impl Strategy<Value = (f64, Vector3<f64>, nalgebra::Matrix3<f64>)> {
    (0.1..5.0f64, vector(0.5), (0.01..1.0f64, 0.01..1.0f64, 0.01..1.0f64), vector(3.0)).prop_map(
        |(m, c, (sx, sy, sz), r)| {
            let d = nalgebra::Matrix3::from_diagonal(&Vector3::new(sy + sz, sx + sz, sx + sy));
            let rot = nalgebra::Rotation3::new(r);
            (m, c, rot.matrix() * d * rot.matrix().transpose())
        },
    )
}
