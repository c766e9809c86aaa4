//! faultline against its peers on the Panda URDF: the robot loaded by faultline and by the
//! k crate, the configurations every library is timed on, the one timing method all three
//! use (Pinocchio's copy is `pinocchio/bench.cpp`), and faultline's all-joint δ̂ that the
//! Pinocchio `crba` diagonal is checked against. See `benches/peers/README.md`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use faultline_composite::{JointErrors, LinkMoments};
use faultline_kinematics::rng::{random_chain, SeededRng};
use faultline_kinematics::{Chain, Frames, LoadOptions, Robot};
use faultline_measures::{multi_object_measures, MeasureScratch, Measures, Phi};
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use nalgebra::{Matrix3, Vector3};

/// The chain's base link.
pub const BASE: &str = "panda_link0";
/// The chain's tip link.
pub const TIP: &str = "panda_hand";

/// The repository root (two folders above this crate).
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The vendored Panda URDF.
pub fn panda_urdf() -> PathBuf {
    repo().join("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf")
}

/// faultline's model of the Panda: the 7-joint chain `panda_link0` → `panda_hand` (fingers
/// held at 0 and merged into link 7, as Pinocchio's `buildReducedModel`) and each link's
/// moments from the URDF `<inertial>` tags (ρ = the mass density).
pub struct Faultline {
    /// The chain.
    pub chain: Chain,
    /// Link moments 0..=n, in each link frame.
    pub moments: Vec<Moments>,
    /// The same, checked once: what the timed cases pass (a control loop keeps its
    /// robot's moments so, as Pinocchio's `Model` keeps its inertias).
    pub links: LinkMoments,
}

impl Faultline {
    /// Loads the Panda from its URDF.
    pub fn load(urdf: &Path) -> Result<Self, Box<dyn std::error::Error>> {
        let options = LoadOptions {
            base: Some(BASE.into()),
            tip: Some(TIP.into()),
            package_paths: vec![],
            xacro_args: vec![],
        };
        let chain = Robot::load(urdf, &options)?.chain;
        let (moments, _notices) = link_moments(&chain, Weighting::Inertial, MeshPolicy::Hull)?;
        let links = LinkMoments::new(moments.clone())?;
        Ok(Faultline { chain, moments, links })
    }

    /// δ̂_i for every joint at q, with calibration error q̃_i = `error` on every joint and
    /// the point-error shape `phi`.
    pub fn delta_hat(
        &self,
        q: &[f64],
        phi: &dyn Phi,
        error: f64,
    ) -> Result<Vec<f64>, Box<dyn std::error::Error>> {
        let n = self.chain.dof();
        let frames = Frames::at(&self.chain, q)?;
        let errors = JointErrors::new(vec![error; n], vec![0.0; n * n])?;
        let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
        multi_object_measures(&frames, &self.moments, phi, &errors, &mut ws, &mut out)?;
        Ok(out.value)
    }
}

/// k's model of the Panda: `k::Chain::from_urdf_file`, then the serial chain from
/// `panda_link0` to `panda_hand` (k skips the fixed joints; the fingers are not on it).
pub fn k_arm(urdf: &Path) -> Result<k::SerialChain<f64>, Box<dyn std::error::Error>> {
    let tree = k::Chain::<f64>::from_urdf_file(urdf)?;
    let end = tree.find_link(TIP).ok_or("k: no link panda_hand")?;
    let root = tree.find_link(BASE).ok_or("k: no link panda_link0")?;
    let arm = k::SerialChain::from_end_to_root(end, root);
    if arm.dof() != 7 {
        return Err(format!("k: {} joints from {BASE} to {TIP}, expected 7", arm.dof()).into());
    }
    Ok(arm)
}

/// `count` deterministic configurations inside the chain's joint limits (the workspace's
/// `SeededRng`, xorshift64, uniform in [lower, upper] per joint), the first one the Panda's
/// home pose.
pub fn configurations(chain: &Chain, count: usize) -> Vec<Vec<f64>> {
    assert!(chain.joints.iter().all(|j| j.limits.is_some()), "the Panda's joints all have limits");
    let mut rng = SeededRng::xorshift(0x9e37_79b9_7f4a_7c15);
    let home = vec![0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];
    let mut out = vec![home];
    while out.len() < count {
        out.push(rng.q_inside(chain));
    }
    out.truncate(count);
    out
}

/// How long to warm up and sample.
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    /// Target duration of one sample, ns (the iteration count is calibrated to it).
    pub sample_ns: f64,
    /// Number of samples.
    pub samples: usize,
    /// Warm-up before calibrating, ns.
    pub warmup_ns: f64,
}

/// Per-call time of one case over the samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    /// Median over the samples of (sample time / iterations), ns.
    pub median_ns: f64,
    /// Fastest sample, ns per call.
    pub min_ns: f64,
    /// Slowest sample, ns per call.
    pub max_ns: f64,
    /// Calls per sample.
    pub iters: u64,
    /// Samples.
    pub samples: usize,
}

impl Stats {
    /// Several rounds of one case as one: the median of the rounds' medians, the min and
    /// max over every sample, the rounds' samples summed, the first round's count.
    pub fn pooled(rounds: &[Stats]) -> Stats {
        let mut medians: Vec<f64> = rounds.iter().map(|s| s.median_ns).collect();
        medians.sort_by(f64::total_cmp);
        Stats {
            median_ns: medians.get(medians.len() / 2).copied().unwrap_or(f64::NAN),
            min_ns: rounds.iter().map(|s| s.min_ns).fold(f64::INFINITY, f64::min),
            max_ns: rounds.iter().map(|s| s.max_ns).fold(f64::NEG_INFINITY, f64::max),
            iters: rounds.first().map_or(0, |s| s.iters),
            samples: rounds.iter().map(|s| s.samples).sum(),
        }
    }

    /// From the JSON of [`Stats::json`] (as `pinocchio/bench.cpp` prints it).
    pub fn from_json(v: &serde_json::Value) -> Option<Stats> {
        Some(Stats {
            median_ns: v["median_ns"].as_f64()?,
            min_ns: v["min_ns"].as_f64()?,
            max_ns: v["max_ns"].as_f64()?,
            iters: v["iters"].as_u64()?,
            samples: v["samples"].as_u64()? as usize,
        })
    }

    /// As JSON.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "median_ns": self.median_ns, "min_ns": self.min_ns, "max_ns": self.max_ns,
            "iters": self.iters, "samples": self.samples,
        })
    }
}

/// A case with its iteration count calibrated, ready to give samples.
struct Sampler<F: FnMut(usize)> {
    call: F,
    /// The next configuration.
    k: usize,
    nq: usize,
    /// Calls per sample.
    iters: u64,
}

impl<F: FnMut(usize)> Sampler<F> {
    /// Warm-up; double the iteration count until a run takes a tenth of the sample target,
    /// scale it by the fastest of three runs of that length (as `pinocchio/bench.cpp` does).
    fn new(call: F, nq: usize, timing: &Timing) -> Self {
        let mut s = Sampler { call, k: 0, nq, iters: 1 };
        let w0 = Instant::now();
        while (w0.elapsed().as_nanos() as f64) < timing.warmup_ns {
            s.run(64);
        }
        while s.run(s.iters) < timing.sample_ns / 10.0 {
            s.iters *= 2;
        }
        let t = s.run(s.iters).min(s.run(s.iters)).min(s.run(s.iters));
        s.iters = ((s.iters as f64 * timing.sample_ns / t) as u64).max(1);
        s
    }

    /// ns for `iters` calls, cycling the configurations.
    fn run(&mut self, iters: u64) -> f64 {
        let t0 = Instant::now();
        for _ in 0..iters {
            (self.call)(self.k);
            self.k += 1;
            if self.k == self.nq {
                self.k = 0;
            }
        }
        t0.elapsed().as_nanos() as f64
    }

    /// One sample: ns per call.
    fn sample(&mut self) -> f64 {
        self.run(self.iters) / self.iters as f64
    }
}

/// Times `call(k)` (the case on configuration k, cycling through 0..nq), exactly as
/// `pinocchio/bench.cpp` does: warm-up; double the iteration count until a run takes a
/// tenth of the sample target, scale it by the fastest of three runs of that length; then
/// `samples` runs, each giving ns per call; median, min and max.
pub fn time_case(call: impl FnMut(usize), nq: usize, timing: &Timing) -> Stats {
    let mut sampler = Sampler::new(call, nq, timing);
    let mut per_call: Vec<f64> = (0..timing.samples.max(1)).map(|_| sampler.sample()).collect();
    per_call.sort_by(f64::total_cmp);
    Stats {
        median_ns: per_call[per_call.len() / 2],
        min_ns: per_call[0],
        max_ns: per_call[per_call.len() - 1],
        iters: sampler.iters,
        samples: per_call.len(),
    }
}

/// Times `ours` and `peer` in alternating samples (ours, peer, ours, peer, …: each pair
/// within two sample lengths, ~4 ms), and returns the ratio peer / ours of each pair. On a
/// shared machine whose speed drifts between seconds, a ratio of two separately timed
/// medians carries that drift; the ratio within a pair does not.
pub fn time_pair(ours: impl FnMut(usize), peer: impl FnMut(usize), nq: usize, timing: &Timing) -> Vec<f64> {
    let mut a = Sampler::new(ours, nq, timing);
    let mut b = Sampler::new(peer, nq, timing);
    (0..timing.samples.max(1))
        .map(|_| {
            let t = a.sample();
            b.sample() / t
        })
        .collect()
}

/// Median, min and max of paired ratios (from [`time_pair`], pooled over rounds).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ratios {
    /// Median ratio.
    pub median: f64,
    /// Smallest ratio.
    pub min: f64,
    /// Largest ratio.
    pub max: f64,
    /// Number of pairs.
    pub pairs: usize,
}

impl Ratios {
    /// Of the given ratios (NaN statistics for none).
    pub fn of(ratios: &[f64]) -> Ratios {
        let mut r = ratios.to_vec();
        r.sort_by(f64::total_cmp);
        Ratios {
            median: r.get(r.len() / 2).copied().unwrap_or(f64::NAN),
            min: r.first().copied().unwrap_or(f64::NAN),
            max: r.last().copied().unwrap_or(f64::NAN),
            pairs: r.len(),
        }
    }

    /// As JSON.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({ "median": self.median, "min": self.min, "max": self.max, "pairs": self.pairs })
    }
}

/// A seeded random revolute chain for the long-chain cases (`faultline-calls
/// delta_gradients_100`, `parallel-rows`): the workspace's random chain (`rng::random_chain`,
/// n D-H links of about 4/n m, limits ±3 rad), one unit-ish bob per
/// link off its joint axis, and `count` configurations in (−2.5, 2.5) rad.
pub struct LongChain {
    /// The chain.
    pub chain: Chain,
    /// Link moments 0..=n, checked.
    pub links: LinkMoments,
    /// The configurations.
    pub configurations: Vec<Vec<f64>>,
}

impl LongChain {
    /// The chain of n joints (the same for a given n in every tool).
    pub fn new(n: usize, count: usize) -> Result<Self, Box<dyn std::error::Error>> {
        let mut rng = SeededRng::xorshift(0x9e37_79b9_7f4a_7c15 ^ n as u64);
        let scale = 4.0 / n.max(1) as f64;
        let chain = random_chain(&mut rng, "random", n, scale)?;
        let inertia = Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4)) * scale * scale;
        let moments: Vec<Moments> = (0..=n)
            .map(|_| {
                let com = Vector3::new(rng.signed(), rng.signed(), rng.signed()) * scale;
                Moments::from_inertial(1.0 + rng.signed().abs(), com, inertia)
            })
            .collect();
        let links = LinkMoments::new(moments)?;
        let configurations = (0..count).map(|_| (0..n).map(|_| 2.5 * rng.signed()).collect()).collect();
        Ok(LongChain { chain, links, configurations })
    }
}
