//! Shared helpers for the measures tests: random weighted point clouds as objects, their
//! exact moments, and brute-force point motion.
#![allow(dead_code)]

use faultline_kinematics::{Chain, Frames, JointKind};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Point3, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// A weighted point cloud in one link frame.
pub type Cloud = Vec<(Point3<f64>, f64)>;

/// Exact moments of a cloud: m = Σw, h = Σw r, I = Σw(‖r‖²E − r rᵀ).
pub fn cloud_moments(cloud: &Cloud) -> Moments {
    let mut m = 0.0;
    let mut h = Vector3::zeros();
    let mut i = Matrix3::zeros();
    for (p, w) in cloud {
        let r = p.coords;
        m += w;
        h += r * *w;
        i += (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * *w;
    }
    Moments { m, h, inertia: i }
}

/// A random cloud of 1-4 points within 1 m of the frame origin, weights in (0.1, 2).
pub fn cloud() -> impl Strategy<Value = Cloud> {
    proptest::collection::vec(
        (proptest::array::uniform3(-1.0..1.0f64), 0.1..2.0f64).prop_map(|(p, w)| (Point3::from(p), w)),
        1..=4,
    )
}

/// A random chain, configuration, per-link clouds and per-joint error magnitudes.
pub fn scene(min: usize, max: usize) -> impl Strategy<Value = (Chain, Vec<f64>, Vec<Cloud>, Vec<f64>)> {
    faultline_kinematics::strategies::chain_and_q(min, max).prop_flat_map(|(chain, q)| {
        let n = chain.dof();
        (
            Just(chain),
            Just(q),
            proptest::collection::vec(cloud(), n),
            proptest::collection::vec(-1.5..1.5f64, n),
        )
    })
}

/// Where the world point x goes when joint i (0-based) of `frames` takes error `qe`,
/// all other joints held: a true rotation about, or translation along, the joint axis.
pub fn moved(frames: &Frames, i: usize, qe: f64, x: &Point3<f64>) -> Point3<f64> {
    let ax = &frames.axes()[i];
    match frames.kinds()[i] {
        JointKind::Revolute => ax.point + UnitQuaternion::from_axis_angle(&ax.direction, qe) * (x - ax.point),
        JointKind::Prismatic => x + ax.direction.into_inner() * qe,
    }
}

/// Brute-force e² of a world point for joint i: Euclidean from the true motion, or the
/// arc length |q̃|·(distance to the axis) for path length.
pub fn brute_e2(frames: &Frames, i: usize, qe: f64, x: &Point3<f64>, euclidean: bool) -> f64 {
    let ax = &frames.axes()[i];
    match (frames.kinds()[i], euclidean) {
        (JointKind::Prismatic, _) => (moved(frames, i, qe, x) - x).norm_squared(),
        (JointKind::Revolute, true) => (moved(frames, i, qe, x) - x).norm_squared(),
        (JointKind::Revolute, false) => {
            let v = x - ax.point;
            let radial = v - ax.direction.into_inner() * v.dot(&ax.direction);
            (qe * radial.norm()).powi(2)
        }
    }
}

/// Relative closeness with an absolute floor of `scale`.
pub fn close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * (a.abs().max(b.abs()).max(scale))
}

/// Constant joint errors (one value per joint, zero gradient) for the measures' oracles.
pub fn constant_errors(
    values: &[f64],
) -> faultline_composite::check::Result<faultline_composite::JointErrors> {
    let n = values.len();
    faultline_composite::JointErrors::new(values.to_vec(), vec![0.0; n * n])
}

/// Moments for frames 0..=n: a base object (a 5-unit point off the origin, which no joint
/// moves and so no measure may count), then each link's cloud.
pub fn chain_moments(clouds: &[Cloud]) -> Vec<Moments> {
    let base = cloud_moments(&vec![(Point3::new(0.3, -0.2, 0.1), 5.0)]);
    std::iter::once(base).chain(clouds.iter().map(cloud_moments)).collect()
}
