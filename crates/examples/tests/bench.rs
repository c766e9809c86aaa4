//! `faultline bench --json`: every case on every robot, with sane numbers, in a very short
//! run (the hidden `--samples`); and the finite-difference baseline computes what the
//! analytic gradients do.

mod common;

use common::{json, keys};
use serde_json::Value;

const CASES: [&str; 7] = [
    "fk",
    "fk_jacobian",
    "delta_values",
    "delta_gradients",
    "delta_gradients_fd",
    "free_swinging_tick",
    "gp_step",
];

const ROBOTS: [(&str, u64); 5] =
    [("panda", 7), ("k1207i", 7), ("random-12", 12), ("random-100", 100), ("random-1000", 1000)];

fn bench() -> Value {
    json(&["bench", "--quick", "--json", "--samples", "2"])
}

#[test]
fn every_case_on_every_robot_with_ordered_positive_times() {
    let v = bench();
    for key in ["cases", "machine", "quick", "ratios", "robots", "skipped"] {
        assert!(keys(&v).contains(&key), "no {key} in {:?}", keys(&v));
    }
    assert_eq!(v["quick"], true);
    assert!(v["skipped"].as_array().unwrap().is_empty(), "{}", v["skipped"]);
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), CASES.len() * ROBOTS.len());
    for (robot, n) in ROBOTS {
        for name in CASES {
            let c = cases
                .iter()
                .find(|c| c["name"] == name && c["robot"] == robot)
                .unwrap_or_else(|| panic!("no case {name} on {robot}"));
            for k in ["name", "robot", "n", "median_ns", "min_ns", "max_ns"] {
                assert!(c.get(k).is_some(), "{name} on {robot}: no {k}");
            }
            assert_eq!(c["n"], n, "{name} on {robot}");
            assert_eq!(c["samples"], 2);
            let t = |k: &str| c[k].as_f64().unwrap();
            let (min, median, max) = (t("min_ns"), t("median_ns"), t("max_ns"));
            assert!(min > 0.0 && min <= median && median <= max, "{name} on {robot}: {min} {median} {max}");
            assert!(c["iterations_per_sample"].as_u64().unwrap() >= 1);
        }
    }
    let ratios = v["ratios"].as_array().unwrap();
    assert_eq!(ratios.len(), ROBOTS.len());
    assert!(ratios.iter().all(|r| r["fd_over_analytic"].as_f64().unwrap() > 0.0));
    // The baseline measures the right thing: central differences of FK + δ̂ agree with the
    // analytic ∇δ̂ (relative to its largest entry) on every robot, the Panda included.
    for r in v["robots"].as_array().unwrap() {
        let e = r["fd_max_rel_error"].as_f64().unwrap();
        assert!(e < 1e-6, "{}: finite differences off the analytic gradients by {e:e}", r["name"]);
    }
    let panda = v["robots"].as_array().unwrap().iter().find(|r| r["name"] == "panda").unwrap();
    assert_eq!(panda["n"], 7);
    assert_eq!(panda["q"].as_array().unwrap().len(), 7);
}

#[test]
fn a_users_robot_is_benched_alone_and_a_task_it_cannot_hold_is_skipped_with_the_reason() {
    // planar3: 3 joints, no redundancy for the 6-D pose task of gp_step.
    let v = json(&["bench", "--robot", "fixtures/robots/planar3.toml", "--json", "--samples", "1"]);
    let cases = v["cases"].as_array().unwrap();
    assert!(cases.iter().all(|c| c["n"] == 3));
    let names: Vec<&str> = cases.iter().map(|c| c["name"].as_str().unwrap()).collect();
    assert_eq!(names, &CASES[..6]);
    let skipped = v["skipped"].as_array().unwrap();
    assert_eq!(skipped.len(), 1);
    assert_eq!(skipped[0]["name"], "gp_step");
    assert!(skipped[0]["reason"].as_str().unwrap().contains("redundancy"), "{}", skipped[0]);
}
