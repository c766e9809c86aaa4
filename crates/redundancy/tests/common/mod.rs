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
    let opts = LoadOptions { base: None, tip: tip.map(String::from), package_paths: vec![] };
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

/// A deterministic generator of uniforms in [0, 1) (splitmix64).
pub struct Rng(pub u64);

impl Rng {
    /// The next uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A configuration drawn inside `chain`'s limits (±π / ±1 where unlimited), `margin` in from each limit.
    pub fn q_inside(&mut self, chain: &Chain, margin: f64) -> Vec<f64> {
        chain
            .joints
            .iter()
            .map(|j| {
                let (lo, hi) = match j.limits {
                    Some(l) => (l.lower + margin, l.upper - margin),
                    None => (-std::f64::consts::PI, std::f64::consts::PI),
                };
                lo + self.uniform() * (hi - lo)
            })
            .collect()
    }
}

/// The PROPTEST_CASES override or `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}
