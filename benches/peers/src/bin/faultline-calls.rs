//! `faultline-calls CASE N`: calls one of faultline's hot-path cases N times on the Panda,
//! cycling the 64 configurations `faultline-peers` times, for an instruction count under
//! callgrind (`benches/peers/callgrind.sh` runs it at two N and divides the difference, so
//! the URDF and moment loading cancel). Cases: `fk`, `fk_jacobian`, `delta_values`
//! (calibration q̃ = 0.1, Euclidean φ, frames given), `delta_values_at` (the same values
//! straight from q, no frames), `delta_gradients` (the same, ∇δ̂ too),
//! `free_swinging_tick` (FK, free-swinging q̃ and ∇q̃, δ̂ and ∇δ̂ with path-length φ), and
//! `delta_gradients_100`: `delta_gradients` on a 100-joint random revolute chain ([`LongChain`]) (the size
//! of the n = 100 finite-difference target), where the O(n²) pair terms dominate, and
//! `delta_values_1000`, `delta_values_at_1000`: the values on a 1000-joint one.

use std::hint::black_box;

use faultline_composite::{JointErrors, LocalChain};
use faultline_failures::{FailureModel, FailureScratch, FreeSwinging};
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, multi_object_measures_from_q, EuclideanDistance,
    MeasureScratch, Measures, PathLength,
};
use faultline_peers::{configurations, panda_urdf, Faultline, LongChain, BASE, TIP};
use nalgebra::{Matrix6xX, Point3};

/// The cases: the Panda's in the order `callgrind.sh` counts them by default, then the
/// long chains' `delta_gradients_100`, `delta_values_1000` and `delta_values_at_1000`
/// (asked for by name).
const CASES: [&str; 9] = [
    "fk",
    "fk_jacobian",
    "delta_values",
    "delta_values_at",
    "delta_gradients",
    "free_swinging_tick",
    "delta_gradients_100",
    "delta_values_1000",
    "delta_values_at_1000",
];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (case, calls) = match args.as_slice() {
        [case, calls] if CASES.contains(&case.as_str()) => (case.as_str(), calls.parse::<usize>()?),
        _ => return Err(format!("usage: faultline-calls CASE N, CASE one of {}", CASES.join(", ")).into()),
    };
    match case {
        "delta_gradients_100" => return long_chain(case, 100, calls),
        "delta_values_1000" | "delta_values_at_1000" => return long_chain(case, 1000, calls),
        _ => {}
    }
    let urdf = panda_urdf();
    let fl = Faultline::load(&urdf)?;
    let options = LoadOptions {
        base: Some(BASE.into()),
        tip: Some(TIP.into()),
        package_paths: vec![],
        xacro_args: vec![],
    };
    let model = FreeSwinging::from_robot(&Robot::load(&urdf, &options)?)?;
    let (chain, n) = (&fl.chain, fl.chain.dof());
    let qs = configurations(chain, 64);
    let all: Vec<Frames> = qs.iter().map(|q| Frames::at(chain, q)).collect::<Result<_, _>>()?;
    let mut frames = Frames::new(chain);
    let mut jac = Matrix6xX::zeros(n);
    let calibration = JointErrors::new(vec![0.1; n], vec![0.0; n * n])?;
    let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
    // the calibration cases' errors never change: keep the distance φ's values (opt-in)
    ws.memoize(&EuclideanDistance);
    let local = LocalChain::new(chain);
    let (mut fws, mut swing) = (FailureScratch::new(n), JointErrors::zeros(n));
    for k in 0..calls {
        let (q, given) = (black_box(&qs[k % qs.len()]), black_box(&all[k % all.len()]));
        match case {
            "fk" => frames.update(chain, q)?,
            "fk_jacobian" => {
                frames.update(chain, q)?;
                let p = Point3::from(frames.tool_pose().translation.vector);
                frames.jacobian_into(n, &p, &mut jac)?;
            }
            "delta_values" => {
                multi_object_measures(given, &fl.links, &EuclideanDistance, &calibration, &mut ws, &mut out)?
            }
            "delta_values_at" => multi_object_measures_from_q(
                &local,
                q,
                &fl.links,
                &EuclideanDistance,
                &calibration,
                &mut ws,
                &mut out,
            )?,
            "delta_gradients" => {
                multi_object_gradients(given, &fl.links, &EuclideanDistance, &calibration, &mut ws, &mut out)?
            }
            _ => {
                frames.update(chain, q)?;
                model.evaluate(&frames, &mut fws, &mut swing)?;
                multi_object_gradients(&frames, &fl.links, &PathLength, &swing, &mut ws, &mut out)?;
            }
        }
    }
    black_box((&frames, &jac, &out));
    Ok(())
}

/// `case` (`delta_gradients_*`, `delta_values_*` or `delta_values_at_*`) on the seeded
/// random revolute chain of n joints ([`LongChain`]), 16 configurations cycled.
fn long_chain(case: &str, n: usize, calls: usize) -> Result<(), Box<dyn std::error::Error>> {
    let long = LongChain::new(n, 16)?;
    let all: Vec<Frames> =
        long.configurations.iter().map(|q| Frames::at(&long.chain, q)).collect::<Result<_, _>>()?;
    let calibration = JointErrors::new(vec![0.1; n], vec![0.0; n * n])?;
    let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
    ws.memoize(&EuclideanDistance);
    let local = LocalChain::new(&long.chain);
    for k in 0..calls {
        let (q, given) = (black_box(&long.configurations[k % all.len()]), black_box(&all[k % all.len()]));
        let (links, phi) = (&long.links, &EuclideanDistance);
        if case.starts_with("delta_gradients") {
            multi_object_gradients(given, links, phi, &calibration, &mut ws, &mut out)?;
        } else if case.starts_with("delta_values_at") {
            multi_object_measures_from_q(&local, q, links, phi, &calibration, &mut ws, &mut out)?;
        } else {
            multi_object_measures(given, links, phi, &calibration, &mut ws, &mut out)?;
        }
    }
    black_box(&out);
    Ok(())
}
