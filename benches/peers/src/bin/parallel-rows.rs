//! `parallel-rows [N ...]`: all-joint ∇δ̂ (`multi_object_gradients`, calibration q̃ = 0.1,
//! Euclidean φ, frames given) on the seeded random revolute chain of each N joints
//! (`faultline_peers::LongChain`), inside a rayon pool of 1 thread and of 2: one untimed
//! loop in each, then the best of 7 timed loops each, the two pools alternating which goes
//! first; prints both and the speed-up. On one thread the rows are computed inside the backward pass; on more, from
//! `MeasureScratch::PARALLEL_FROM` joints on, they are split over the pool (docs/performance.md, "Large n").
//!
//!     cargo run --release -p faultline-peers --bin parallel-rows -- 100 128 200 500 1000

use std::time::Instant;

use faultline_composite::JointErrors;
use faultline_kinematics::Frames;
use faultline_measures::{multi_object_gradients, EuclideanDistance, MeasureScratch, Measures};
use faultline_peers::LongChain;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut sizes = std::env::args().skip(1).map(|a| a.parse::<usize>()).collect::<Result<Vec<_>, _>>()?;
    if sizes.is_empty() {
        sizes = vec![100, 128, 160, 200, 256, 400, 500, 1000, 2000];
    }
    println!(
        "all-joint ∇δ̂, best of 7 loops; rows split over the pool from n = {}",
        MeasureScratch::PARALLEL_FROM
    );
    for n in sizes.into_iter().filter(|&n| n > 0) {
        let long = LongChain::new(n, 1)?;
        let frames = Frames::at(&long.chain, &long.configurations[0])?;
        let links = long.links;
        let errors = JointErrors::new(vec![0.1; n], vec![0.0; n * n])?;
        let pools = [1usize, 2].map(|threads| rayon::ThreadPoolBuilder::new().num_threads(threads).build());
        let pools =
            [pools[0].as_ref().map_err(|e| e.to_string())?, pools[1].as_ref().map_err(|e| e.to_string())?];
        let (mut ws, mut out) = (MeasureScratch::new(n), Measures::new(n));
        let calls = (2_000_000 / (n * n)).max(3);
        let mut timed = |pool: &rayon::ThreadPool| {
            pool.install(|| -> Result<f64, faultline_measures::MeasuresError> {
                let start = Instant::now();
                for _ in 0..calls {
                    multi_object_gradients(&frames, &links, &EuclideanDistance, &errors, &mut ws, &mut out)?;
                }
                Ok(start.elapsed().as_secs_f64() / calls as f64)
            })
        };
        // one untimed loop in each pool, then 7 rounds alternating which pool goes first
        for pool in pools {
            timed(pool)?;
        }
        let mut best = [f64::MAX; 2];
        for round in 0..7 {
            for k in [round % 2, 1 - round % 2] {
                best[k] = best[k].min(timed(pools[k])?);
            }
        }
        println!(
            "n = {n:5}   1 thread {:>10.1} µs   2 threads {:>10.1} µs   speed-up {:.2}×{}",
            best[0] * 1e6,
            best[1] * 1e6,
            best[0] / best[1],
            if n < MeasureScratch::PARALLEL_FROM { "   (below PARALLEL_FROM: both serial)" } else { "" }
        );
    }
    Ok(())
}
