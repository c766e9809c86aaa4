//! Shared helpers for the redundancy tests: fixtures, central differences, random starts.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use faultline_kinematics::{Chain, Frames, LoadOptions, Robot};
use faultline_redundancy::Criterion;

/// The workspace root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A fixture robot (D-H TOML or URDF) with an optional URDF tip.
pub fn robot(rel: &str, tip: Option<&str>) -> Robot {
    let opts =
        LoadOptions { base: None, tip: tip.map(String::from), package_paths: vec![], xacro_args: vec![] };
    Robot::load(&repo().join(rel), &opts).expect("fixture robot loads")
}

/// The paper's Sec. V planar arm (links 1 m, no limits).
pub fn planar3() -> Chain {
    robot("fixtures/robots/planar3.toml", None).chain
}

/// The Panda to `panda_hand`.
pub fn panda() -> Chain {
    robot(
        "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
        Some("panda_hand"),
    )
    .chain
}

/// Central finite-difference gradient of a criterion's *value*, frames recomputed.
pub fn fd_gradient(chain: &Chain, c: &dyn Criterion, q: &[f64], h: f64) -> Vec<f64> {
    let mut x = q.to_vec();
    (0..q.len())
        .map(|i| {
            x[i] = q[i] + h;
            let fp = c.value(&Frames::at(chain, &x).unwrap(), &x);
            x[i] = q[i] - h;
            let fm = c.value(&Frames::at(chain, &x).unwrap(), &x);
            x[i] = q[i];
            (fp - fm) / (2.0 * h)
        })
        .collect()
}

/// The workspace's seeded generator (these tests draw from its splitmix64 stream).
pub use faultline_kinematics::rng::SeededRng;

/// A configuration drawn by `rng` inside `chain`'s limits (±π / ±1 where unlimited),
/// `margin` in from each limit.
pub fn q_inside(rng: &mut SeededRng, chain: &Chain, margin: f64) -> Vec<f64> {
    chain
        .joints
        .iter()
        .map(|j| {
            let (lo, hi) = match j.limits {
                Some(l) => (l.lower + margin, l.upper - margin),
                None => (-std::f64::consts::PI, std::f64::consts::PI),
            };
            lo + rng.uniform() * (hi - lo)
        })
        .collect()
}

/// The PROPTEST_CASES override or `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

/// o_i of the interest object on the chain's last link under a fixed error q̃ (Euclidean
/// distance, φ = 2(1 − cos q̃)), computed here independently of the measures crate from the
/// object's exact moments (m, h, I about the link-frame origin): with z the joint-i axis
/// through o, c = t − o (t the last frame's origin), h_w = R h, I_w = R I Rᵀ,
/// o_i = φ [zᵀI_w z + 2c·h_w − 2(c·z)(h_w·z) + m(‖c‖² − (c·z)²)]. Its gradient is analytic:
/// joints inboard of i move axis and object rigidly (∂o_i = 0); joint k ≥ i turns the
/// object by ω = z_k about o_k (δh_w = ω × h_w, zᵀδI_w z = 2z·(ω × I_w z), δc = ω × (t − o_k)).
pub struct ObjectError {
    /// The failing joint i (1..n).
    pub joint: usize,
    name: String,
    phi: f64,
    m: f64,
    h: nalgebra::Vector3<f64>,
    inertia: nalgebra::Matrix3<f64>,
}

impl ObjectError {
    /// o_i for the boxes on the last link of `chain`, joint error `error` rad.
    pub fn new(chain: &Chain, joint: usize, error: f64) -> Self {
        use nalgebra::{Matrix3, Vector3};
        let (mut m, mut h, mut inertia) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for s in &chain.bodies[chain.dof()].objects {
            let faultline_kinematics::Geometry::Box { size } = &s.geometry else {
                panic!("the L is made of boxes")
            };
            let v = size.x * size.y * size.z;
            let c = s.pose.translation.vector;
            let d = Vector3::new(
                size.y * size.y + size.z * size.z,
                size.x * size.x + size.z * size.z,
                size.x * size.x + size.y * size.y,
            );
            m += v;
            h += c * v;
            inertia += (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * v
                + Matrix3::from_diagonal(&d) * (v / 12.0);
        }
        ObjectError { joint, name: format!("o_{joint}"), phi: 2.0 * (1.0 - error.cos()), m, h, inertia }
    }

    /// φ λ_min(I − (1/m)HᵀH): the global minimum of o_i over all axis placements (38).
    pub fn global_minimum(&self) -> f64 {
        let c = self.h / self.m;
        let ic =
            self.inertia - (nalgebra::Matrix3::identity() * c.norm_squared() - c * c.transpose()) * self.m;
        self.phi * ic.symmetric_eigenvalues().min()
    }

    fn parts(
        &self,
        frames: &Frames,
    ) -> (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>, nalgebra::Vector3<f64>, nalgebra::Matrix3<f64>)
    {
        let ax = &frames.axes()[self.joint - 1];
        let z = ax.direction.into_inner();
        let t = frames.link_poses()[frames.dof()];
        let r = t.rotation.to_rotation_matrix().into_inner();
        (z, t.translation.vector - ax.point.coords, r * self.h, r * self.inertia * r.transpose())
    }

    fn eval(&self, frames: &Frames) -> f64 {
        let (z, c, hw, iw) = self.parts(frames);
        let cz = c.dot(&z);
        self.phi
            * (z.dot(&(iw * z)) + 2.0 * c.dot(&hw) - 2.0 * cz * hw.dot(&z)
                + self.m * (c.norm_squared() - cz * cz))
    }
}

impl Criterion for ObjectError {
    fn name(&self) -> &str {
        &self.name
    }

    fn value(&self, frames: &Frames, _q: &[f64]) -> f64 {
        self.eval(frames)
    }

    fn gradient(&self, frames: &Frames, _q: &[f64], grad: &mut [f64]) -> f64 {
        let (z, c, hw, iw) = self.parts(frames);
        let t = frames.link_poses()[frames.dof()].translation.vector;
        let cz = c.dot(&z);
        let hz = hw.dot(&z);
        for k in 0..grad.len() {
            grad[k] = 0.0;
            if k + 1 < self.joint {
                continue;
            }
            let axk = &frames.axes()[k];
            let w = axk.direction.into_inner();
            let (dc, dhw, zdiz) = match frames.kinds()[k] {
                faultline_kinematics::JointKind::Revolute => {
                    (w.cross(&(t - axk.point.coords)), w.cross(&hw), 2.0 * z.dot(&w.cross(&(iw * z))))
                }
                faultline_kinematics::JointKind::Prismatic => (w, nalgebra::Vector3::zeros(), 0.0),
            };
            let dcz = dc.dot(&z);
            grad[k] = self.phi
                * (zdiz + 2.0 * dc.dot(&hw) + 2.0 * c.dot(&dhw) - 2.0 * dcz * hz - 2.0 * cz * dhw.dot(&z)
                    + 2.0 * self.m * (c.dot(&dc) - cz * dcz));
        }
        self.eval(frames)
    }
}

/// Richardson-extrapolated central differences (4 D(h/2) − D(h)) / 3: error O(h⁴).
pub fn fd_gradient_richardson(chain: &Chain, c: &dyn Criterion, q: &[f64], h: f64) -> Vec<f64> {
    let a = fd_gradient(chain, c, q, h);
    let b = fd_gradient(chain, c, q, h / 2.0);
    a.iter().zip(&b).map(|(x, y)| (4.0 * y - x) / 3.0).collect()
}
