//! `parallel-rows [N ...]`: all-joint ∇δ̂ (`multi_object_gradients`, calibration q̃ = 0.1,
//! Euclidean φ, frames given) on seeded random revolute chains of each N joints, inside a
//! rayon pool of 1 thread and of 2, best of 7 timed loops each; prints both and the
//! speed-up. On one thread the rows are computed inside the backward pass; on more, from
//! `PARALLEL_FROM` joints on, they are split over the pool (docs/performance.md, "Large n").
//!
//!     cargo run --release -p faultline-peers --bin parallel-rows -- 100 128 200 500 1000

use std::time::Instant;

use faultline_composite::{JointErrors, LinkMoments};
use faultline_kinematics::{dh_chain, DhLink, Frames};
use faultline_measures::{multi_object_gradients, EuclideanDistance, Measures, Workspace, PARALLEL_FROM};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut sizes = std::env::args().skip(1).map(|a| a.parse::<usize>()).collect::<Result<Vec<_>, _>>()?;
    if sizes.is_empty() {
        sizes = vec![100, 128, 160, 200, 256, 400, 500, 1000, 2000];
    }
    println!("all-joint ∇δ̂, best of 7 loops; rows split over the pool from n = {PARALLEL_FROM}");
    for n in sizes.into_iter().filter(|&n| n > 0) {
        let mut s = 0x9e37_79b9_7f4a_7c15u64 ^ n as u64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let scale = 4.0 / n as f64;
        let links: Vec<DhLink> =
            (0..n).map(|_| DhLink::revolute(next() * scale, next() * scale, 3.0 * next())).collect();
        let chain = dh_chain("random", &links)?;
        let inertia = Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4)) * scale * scale;
        let moments: Vec<Moments> = (0..=n)
            .map(|_| {
                let com = Vector3::new(next(), next(), next()) * scale;
                Moments::from_inertial(1.0 + next().abs(), com, inertia)
            })
            .collect();
        let links = LinkMoments::new(moments)?;
        let q: Vec<f64> = (0..n).map(|_| 2.5 * next()).collect();
        let frames = Frames::at(&chain, &q)?;
        let errors = JointErrors::new(vec![0.1; n], vec![0.0; n * n])?;
        let mut best = [f64::MAX; 2];
        for (threads, best) in [1usize, 2].into_iter().zip(&mut best) {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build()?;
            let (mut ws, mut out) = (Workspace::new(n), Measures::new(n));
            let calls = (2_000_000 / (n * n)).max(3);
            pool.install(|| -> Result<(), faultline_measures::MeasuresError> {
                for _ in 0..7 {
                    let start = Instant::now();
                    for _ in 0..calls {
                        multi_object_gradients(
                            &frames,
                            &links,
                            &EuclideanDistance,
                            &errors,
                            &mut ws,
                            &mut out,
                        )?;
                    }
                    *best = best.min(start.elapsed().as_secs_f64() / calls as f64);
                }
                Ok(())
            })?;
        }
        println!(
            "n = {n:5}   1 thread {:>10.1} µs   2 threads {:>10.1} µs   speed-up {:.2}×",
            best[0] * 1e6,
            best[1] * 1e6,
            best[0] / best[1]
        );
    }
    Ok(())
}
