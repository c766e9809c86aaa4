//! The timing harness of `faultline bench`: warm-up, an iteration count calibrated so a
//! sample lasts at least the target (or one call when a call is longer), then a number of
//! samples bounded by a time budget per case; per-call nanoseconds of each sample.

use std::time::{Duration, Instant};

use super::super::common::CliResult;

/// How long and how often one case is timed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// Calls are repeated until this much time has passed (at least one call).
    pub warmup: Duration,
    /// A sample repeats the call until it lasts at least this long (one call if longer).
    pub target_sample: Duration,
    /// Samples are taken until this much time is spent, within `min_samples..=max_samples`.
    pub budget: Duration,
    /// Fewest samples, however long a call takes.
    pub min_samples: usize,
    /// Most samples, however short a call is.
    pub max_samples: usize,
}

impl Plan {
    /// The default run: 0.2 s warm-up, samples of ≥ 1 ms, ≤ 1 s and 5..=500 samples per case.
    pub const DEFAULT: Plan = Plan {
        warmup: Duration::from_millis(200),
        target_sample: Duration::from_millis(1),
        budget: Duration::from_secs(1),
        min_samples: 5,
        max_samples: 500,
    };

    /// `--quick`: 20 ms warm-up, samples of ≥ 1 ms, ≤ 0.1 s and 3..=50 samples per case.
    pub const QUICK: Plan = Plan {
        warmup: Duration::from_millis(20),
        target_sample: Duration::from_millis(1),
        budget: Duration::from_millis(100),
        min_samples: 3,
        max_samples: 50,
    };

    /// Exactly `samples` samples after a single warm-up call (the hidden `--samples`, for tests).
    pub fn exactly(samples: usize) -> Plan {
        Plan { warmup: Duration::ZERO, min_samples: samples, max_samples: samples, ..Plan::QUICK }
    }
}

/// The per-call times of one case, ns.
#[derive(Debug, Clone, PartialEq)]
pub struct Timing {
    /// Median over the samples of the per-call time, ns.
    pub median_ns: f64,
    /// Fastest sample's per-call time, ns.
    pub min_ns: f64,
    /// Slowest sample's per-call time, ns.
    pub max_ns: f64,
    /// Samples taken.
    pub samples: usize,
    /// Calls per sample.
    pub iterations_per_sample: u64,
}

/// Times `call` under `plan`; the first error of a call stops the timing and is returned.
pub fn time<F: FnMut() -> CliResult<()>>(plan: &Plan, mut call: F) -> CliResult<Timing> {
    let start = Instant::now();
    let mut calls = 0u64;
    loop {
        call()?;
        calls += 1;
        if start.elapsed() >= plan.warmup {
            break;
        }
    }
    let per_call = (start.elapsed().as_secs_f64() / calls as f64).max(1e-9);
    let iterations = ((plan.target_sample.as_secs_f64() / per_call).ceil() as u64).max(1);
    let sample = per_call * iterations as f64;
    let samples =
        ((plan.budget.as_secs_f64() / sample).floor() as usize).clamp(plan.min_samples, plan.max_samples);
    let mut per = Vec::with_capacity(samples);
    for _ in 0..samples {
        let t = Instant::now();
        for _ in 0..iterations {
            call()?;
        }
        per.push(t.elapsed().as_nanos() as f64 / iterations as f64);
    }
    Ok(summary(per, iterations))
}

/// Median, min and max of per-call sample times (ns); the median of an even count is the
/// mean of the middle two.
fn summary(mut per: Vec<f64>, iterations: u64) -> Timing {
    per.sort_by(f64::total_cmp);
    let k = per.len();
    let median = if k % 2 == 1 { per[k / 2] } else { 0.5 * (per[k / 2 - 1] + per[k / 2]) };
    Timing {
        median_ns: median,
        min_ns: per[0],
        max_ns: per[k - 1],
        samples: k,
        iterations_per_sample: iterations,
    }
}

/// A duration in ns as an engineer reads it: 3 significant digits in ns, µs, ms or s.
pub fn human(ns: f64) -> String {
    let (v, unit) = if ns < 1e3 {
        (ns, "ns")
    } else if ns < 1e6 {
        (ns / 1e3, "µs")
    } else if ns < 1e9 {
        (ns / 1e6, "ms")
    } else {
        (ns / 1e9, "s")
    };
    let decimals = if v >= 100.0 {
        0
    } else if v >= 10.0 {
        1
    } else {
        2
    };
    format!("{v:.decimals$} {unit}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_orders_and_takes_the_middle() {
        let t = summary(vec![3.0, 1.0, 2.0], 7);
        assert_eq!(
            (t.min_ns, t.median_ns, t.max_ns, t.samples, t.iterations_per_sample),
            (1.0, 2.0, 3.0, 3, 7)
        );
        assert_eq!(summary(vec![4.0, 1.0, 2.0, 3.0], 1).median_ns, 2.5);
    }

    #[test]
    fn a_plan_bounds_samples_and_calibrates_iterations() {
        let mut calls = 0u64;
        let t = time(&Plan::exactly(4), || {
            calls += 1;
            std::hint::black_box(calls);
            Ok(())
        })
        .unwrap();
        assert_eq!(t.samples, 4);
        assert!(t.iterations_per_sample > 1, "a trivial call needs many per 1 ms sample");
        assert_eq!(calls, 1 + 4 * t.iterations_per_sample);
        assert!(t.min_ns <= t.median_ns && t.median_ns <= t.max_ns);
    }

    #[test]
    fn durations_read_in_their_unit() {
        assert_eq!(human(251.4), "251 ns");
        assert_eq!(human(1_234.0), "1.23 µs");
        assert_eq!(human(35_100.0), "35.1 µs");
        assert_eq!(human(3_380_000.0), "3.38 ms");
        assert_eq!(human(2.5e9), "2.50 s");
    }
}
