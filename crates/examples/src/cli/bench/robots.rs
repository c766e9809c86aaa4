//! The robots `faultline bench` times: the vendored Franka Panda (URDF, collision meshes),
//! the K-1207i (compiled in), deterministic random chains, or a user's robot file.

use std::path::{Path, PathBuf};

use faultline_failures::FreeSwinging;
use faultline_kinematics::rng::{random_chain, SeededRng};
use faultline_kinematics::{Chain, Inertial, LoadOptions, Robot};
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use nalgebra::{Isometry3, Matrix3, Vector3};

use super::super::common::CliResult;
use super::super::paper::shared::fixture;

/// The vendored Panda URDF, resolved at compile time from this crate's folder (its meshes
/// are beside it, so it cannot be compiled in).
pub const PANDA_URDF: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf"
);

/// The Panda's "ready" configuration (rad), as the library benches use it.
pub const PANDA_READY: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

/// The degrees of freedom of the built-in random chains.
pub const RANDOM_CHAIN_DOFS: [usize; 3] = [12, 100, 1000];

/// A robot ready to be timed: chain, configuration, interest moments, failure model.
#[derive(Debug)]
pub struct BenchRobot {
    /// The name in the output (`panda`, `k1207i`, `random-12`, or the file's chain name).
    pub name: String,
    /// The chain.
    pub chain: Chain,
    /// The configuration every case runs at (rad or m).
    pub q: Vec<f64>,
    /// Interest moments of links 0..=n, link k's at `[k]` in link frame k (ρ-units).
    pub moments: Vec<Moments>,
    /// What the interest moments are, in words.
    pub objects: String,
    /// Where the robot came from (a path, `compiled in`, or `generated`).
    pub source: String,
    /// The free-swinging model from the chain's inertials and gravity, or why there is none.
    pub free_swinging: Result<FreeSwinging, String>,
}

/// A robot that could not be set up: every case of it is skipped for this reason.
#[derive(Debug, Clone, PartialEq)]
pub struct Missing {
    /// Its name in the output.
    pub name: String,
    /// Why (one line).
    pub reason: String,
}

/// The built-in set: Panda (skipped with a reason if its file is gone), K-1207i, random chains.
pub fn built_in() -> CliResult<(Vec<BenchRobot>, Vec<Missing>)> {
    let mut robots = Vec::new();
    let mut missing = Vec::new();
    let panda = Path::new(PANDA_URDF);
    if panda.exists() {
        let options = LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() };
        let robot = Robot::load(panda, &options)?;
        robots.push(from_robot("panda", robot, PANDA_READY.to_vec(), display(panda))?);
    } else {
        missing.push(Missing {
            name: "panda".into(),
            reason: format!(
                "the vendored Panda is not at {} (binary moved from its source tree?); bench it with --robot FILE --tip panda_hand",
                display(panda)
            ),
        });
    }
    let k1207i = fixture("k1207i")?;
    let home = k1207i.configurations["home"].clone();
    robots.push(from_robot("k1207i", k1207i, home, "fixtures/robots/k1207i.toml (compiled in)".into())?);
    for n in RANDOM_CHAIN_DOFS {
        robots.push(random(n)?);
    }
    Ok((robots, missing))
}

/// A loaded robot at `q`: interest moments from its geometry (objects, else collision, else
/// visual; ρ = 1 unless the file gives one), or its inertials when no link has geometry.
pub fn from_robot(name: &str, robot: Robot, q: Vec<f64>, source: String) -> CliResult<BenchRobot> {
    let chain = &robot.chain;
    let n = chain.dof();
    let (geometry, _notices) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull)?;
    let with_geometry = geometry[1..].iter().filter(|m| m.m != 0.0).count();
    let (moments, objects) = if with_geometry > 0 {
        (geometry, format!("geometry (objects, else collision, else visual), ρ = 1 unless the file says; geometry on {with_geometry} of {n} links"))
    } else {
        let (inertial, _) = link_moments(chain, Weighting::Inertial, MeshPolicy::Hull)?;
        (inertial, "the links' inertials (ρ = mass density): no link has geometry".into())
    };
    let free_swinging = free_swinging(chain, FreeSwinging::from_robot(&robot));
    Ok(BenchRobot { name: name.into(), chain: robot.chain, q, moments, objects, source, free_swinging })
}

/// A model, or why the free-swinging cases make no sense for this chain.
fn free_swinging(
    chain: &Chain,
    model: faultline_failures::Result<FreeSwinging>,
) -> Result<FreeSwinging, String> {
    let mass: f64 = chain.bodies[1..].iter().flat_map(|b| &b.inertials).map(|(_, i)| i.mass).sum();
    if mass <= 0.0 {
        return Err("no link has an inertial: free-swinging q̃ needs masses".into());
    }
    model.map_err(|e| format!("no free-swinging model: {e}"))
}

/// A deterministic pseudo-random revolute chain of n joints (limits ±3 rad, links of
/// about 4/n m so the arm stays ~2 m long at any n), each link with a unit-ish mass, at a
/// q inside the limits; its interest moments are its inertials.
pub fn random(n: usize) -> CliResult<BenchRobot> {
    let mut rng = SeededRng::xorshift(0x2545_f491_4f6c_dd1d);
    let scale = 4.0 / n as f64;
    let mut chain = random_chain(&mut rng, &format!("random-{n}"), n, scale)?;
    for body in chain.bodies.iter_mut().skip(1) {
        let mass = 1.0 + rng.signed().abs();
        let com = Vector3::new(rng.signed(), rng.signed(), rng.signed()) * 0.5 * scale;
        let inertia = Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4)) * mass * scale * scale;
        body.inertials.push((Isometry3::identity(), Inertial { mass, com, inertia_com: inertia }));
    }
    let q: Vec<f64> = (0..n).map(|_| 2.5 * rng.signed()).collect();
    let (moments, _) = link_moments(&chain, Weighting::Inertial, MeshPolicy::Hull)?;
    let model = FreeSwinging::from_chain(&chain, Vector3::new(0.0, 0.0, -9.81));
    let free_swinging = free_swinging(&chain, model);
    Ok(BenchRobot {
        name: format!("random-{n}"),
        chain,
        q,
        moments,
        objects: "the links' inertials (ρ = mass density)".into(),
        source: format!("generated (seeded xorshift, n = {n})"),
        free_swinging,
    })
}

/// A path as printed, with `..` segments resolved when the file exists.
fn display(path: &Path) -> String {
    std::fs::canonicalize(path).unwrap_or_else(|_| PathBuf::from(path)).display().to_string()
}
