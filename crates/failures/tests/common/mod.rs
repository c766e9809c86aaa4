//! Shared helpers for the failures tests: chains with random point masses and limits, an
//! independent damped-pendulum simulation of a free-swinging joint, finite differences.
#![allow(dead_code)]

use std::path::PathBuf;

use faultline_composite::JointErrors;
use faultline_failures::{FailureModel, FailureScratch, FreeSwinging, FreeSwingingScratch, Status};
use faultline_kinematics::{Chain, Frames, Inertial, JointKind, Limits, LoadOptions, Robot};
use nalgebra::{Isometry3, Matrix3, Point3, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// A fixture robot by file name (`planar3.toml`, `k1207i.toml`, ...).
pub fn fixture(name: &str) -> Robot {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots").join(name);
    Robot::load(&path, &LoadOptions::default()).expect("fixture loads")
}

/// Point masses per link 1..n: (mass kg, position m in the link frame).
pub type Masses = Vec<Vec<(f64, Vector3<f64>)>>;

/// `chain` with link k's inertials replaced by the point masses `masses[k-1]`.
pub fn with_point_masses(mut chain: Chain, masses: &Masses) -> Chain {
    for (k, body) in chain.bodies.iter_mut().enumerate() {
        body.inertials.clear();
        if k == 0 {
            continue;
        }
        for &(mass, com) in &masses[k - 1] {
            body.inertials
                .push((Isometry3::identity(), Inertial { mass, com, inertia_com: Matrix3::zeros() }));
        }
    }
    chain
}

/// A random free-swinging scene: a chain of `min..=max` joints with 1-3 point masses per
/// link (0.1-2 kg within 1 m of the frame origin), a configuration, random limits around
/// q on some revolute joints and on every prismatic one (so nothing slides forever), and
/// gravity of 1-10 m/s² in a random direction.
pub fn scene(min: usize, max: usize) -> impl Strategy<Value = (Chain, Vec<f64>, Vector3<f64>)> {
    faultline_kinematics::strategies::chain_and_q(min, max).prop_flat_map(|(chain, q)| {
        let n = chain.dof();
        let masses = proptest::collection::vec(
            proptest::collection::vec((0.1..2.0f64, proptest::array::uniform3(-1.0..1.0f64)), 1..=3),
            n,
        );
        let limits = proptest::collection::vec((0..3u8, 0.05..3.0f64, 0.05..3.0f64), n);
        let gravity = (proptest::array::uniform3(-1.0..1.0f64), 1.0..10.0f64);
        (Just(chain), Just(q), masses, limits, gravity).prop_filter_map(
            "gravity direction too short",
            |(chain, q, masses, limits, (gdir, gnorm))| {
                let gdir = Vector3::from(gdir);
                if gdir.norm() < 0.2 {
                    return None;
                }
                let masses: Masses = masses
                    .into_iter()
                    .map(|l| l.into_iter().map(|(m, c)| (m, Vector3::from(c))).collect())
                    .collect();
                let mut chain = with_point_masses(chain, &masses);
                for (i, (j, (pick, below, above))) in chain.joints.iter_mut().zip(limits).enumerate() {
                    if j.kind == JointKind::Prismatic || pick == 0 {
                        j.limits = Some(Limits { lower: q[i] - below, upper: q[i] + above });
                    }
                }
                Some((chain, q, gdir.normalize() * gnorm))
            },
        )
    })
}

/// Every model output at q for the chain's own inertials and `gravity`.
pub fn evaluate(chain: &Chain, q: &[f64], gravity: &Vector3<f64>) -> (JointErrors, FailureScratch) {
    let model = FreeSwinging::from_chain(chain, *gravity).expect("model");
    let frames = Frames::at(chain, q).expect("frames");
    model.joint_errors(&frames).expect("evaluate")
}

/// Fourth-order central finite differences (Richardson, steps ±h, ±2h) of `f` over q.
pub fn fd4(q: &[f64], h: f64, mut f: impl FnMut(&[f64]) -> Option<f64>) -> Option<Vec<f64>> {
    let mut row = Vec::with_capacity(q.len());
    for j in 0..q.len() {
        let mut at = |t: f64| {
            let mut x = q.to_vec();
            x[j] += t;
            f(&x)
        };
        let (p1, m1, p2, m2) = (at(h)?, at(-h)?, at(2.0 * h)?, at(-2.0 * h)?);
        row.push((8.0 * (p1 - m1) - (p2 - m2)) / (12.0 * h));
    }
    Some(row)
}

/// Finite differences of joint i's (0-based) q̃ over q (see [`fd4`]); `None` when the
/// status changes within the stencil (a stop or neutral boundary crossed).
pub fn fd_row(chain: &Chain, q: &[f64], gravity: &Vector3<f64>, i: usize, h: f64) -> Option<Vec<f64>> {
    let (_, ws0) = evaluate(chain, q, gravity);
    fd4(q, h, |x| {
        let (e, ws) = evaluate(chain, x, gravity);
        (ws.status[i] == ws0.status[i]).then_some(e.value[i])
    })
}

/// Proptest case count: `PROPTEST_CASES` from the environment, else `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

/// The outboard links' "spread" about joint i's axis point, √(U·½ tr I*) (kg·m): the
/// largest |h*| their masses could give; the neutral test's scale.
pub fn spread(ws: &FailureScratch, i: usize) -> f64 {
    let ob = &outboard(ws)[i];
    (ob.mass * ob.polar).max(0.0).sqrt()
}

/// The world positions and masses of the point masses that joint i (0-based) moves.
pub fn outboard_points(chain: &Chain, frames: &Frames, i: usize) -> Vec<(f64, Point3<f64>)> {
    let mut out = Vec::new();
    for k in (i + 1)..=chain.dof() {
        for (pose, inertial) in &chain.bodies[k].inertials {
            let x = frames.link_poses()[k] * (pose * Point3::from(inertial.com));
            out.push((inertial.mass, x));
        }
    }
    out
}

/// What the independent pendulum simulation found.
#[derive(Debug, Clone, Copy)]
pub struct Simulated {
    /// The rest displacement of the joint from its start, rad or m.
    pub rest: f64,
    /// Whether it ended against a stop.
    pub at_stop: bool,
    /// The gravity-torque amplitude |Σ m (x − p)_⊥| |g_⊥| (N·m), from the points.
    pub stiffness: f64,
}

/// Simulates free-swinging joint i (0-based, revolute) alone, every other joint held, as
/// a heavily damped pendulum of the outboard point masses, from rest at q: inertia about
/// the axis Σ m |(x − p)_⊥|², gravity torque Σ m ((R(x − p)) × g)·z, viscous damping 1.5×
/// critical (at the bottom), RK4 with bounded steps; a joint stop is a hard, inelastic
/// limit. Returns `None` when the points give no torque (neutral).
pub fn simulate_revolute(chain: &Chain, q: &[f64], gravity: &Vector3<f64>, i: usize) -> Option<Simulated> {
    let frames = Frames::at(chain, q).expect("frames");
    let ax = frames.axes()[i];
    let z = ax.direction;
    let points: Vec<(f64, Vector3<f64>)> =
        outboard_points(chain, &frames, i).into_iter().map(|(m, x)| (m, x - ax.point)).collect();
    let perp = |v: &Vector3<f64>| v - z.into_inner() * v.dot(&z);
    let inertia: f64 = points.iter().map(|(m, r)| m * perp(r).norm_squared()).sum();
    let first: Vector3<f64> = points.iter().map(|(m, r)| perp(r) * *m).sum();
    let stiffness = first.norm() * perp(gravity).norm();
    if inertia <= 0.0 || stiffness <= 1e-9 {
        return None;
    }
    let torque = |phi: f64| -> f64 {
        let rot = UnitQuaternion::from_axis_angle(&z, phi);
        points.iter().map(|(m, r)| m * (rot * r).cross(gravity).dot(&z)).sum()
    };
    let omega0 = (stiffness / inertia).sqrt();
    let damping = 1.5 * 2.0 * (inertia * stiffness).sqrt();
    let (lo, hi) = match chain.joints[i].limits {
        Some(l) => (l.lower - q[i], l.upper - q[i]),
        None => (f64::NEG_INFINITY, f64::INFINITY),
    };
    let accel = |phi: f64, w: f64| (torque(phi) - damping * w) / inertia;
    let dt = 0.02 / omega0;
    let (mut phi, mut w) = (0.0f64, 0.0f64);
    let mut at_stop = false;
    for _ in 0..20_000 {
        let k1 = (w, accel(phi, w));
        let k2 = (w + 0.5 * dt * k1.1, accel(phi + 0.5 * dt * k1.0, w + 0.5 * dt * k1.1));
        let k3 = (w + 0.5 * dt * k2.1, accel(phi + 0.5 * dt * k2.0, w + 0.5 * dt * k2.1));
        let k4 = (w + dt * k3.1, accel(phi + dt * k3.0, w + dt * k3.1));
        phi += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        w += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        at_stop = false;
        if phi >= hi {
            phi = hi;
            w = 0.0;
            at_stop = true;
        } else if phi <= lo {
            phi = lo;
            w = 0.0;
            at_stop = true;
        }
        if w.abs() < 1e-13 * omega0 && (at_stop || torque(phi).abs() < 1e-11 * stiffness) {
            break;
        }
    }
    Some(Simulated { rest: phi, at_stop, stiffness })
}

/// Relative closeness with an absolute floor of `scale`.
pub fn close(a: f64, b: f64, rel: f64, scale: f64) -> bool {
    (a - b).abs() <= rel * (a.abs().max(b.abs()).max(scale))
}

/// Whether a status is a settled swing.
pub fn settled(s: Status) -> bool {
    s == Status::Settled
}

/// The gravity loads a free-swinging evaluation left in `ws` (its model scratch).
pub fn loads(ws: &FailureScratch) -> &[f64] {
    &FreeSwingingScratch::of(ws).expect("a free-swinging model evaluated with this workspace").gravity_load
}

/// The outboard sums a free-swinging evaluation left in `ws` (its model scratch).
pub fn outboard(ws: &FailureScratch) -> &[faultline_composite::OutboardMass] {
    &FreeSwingingScratch::of(ws).expect("a free-swinging model evaluated with this workspace").outboard
}
