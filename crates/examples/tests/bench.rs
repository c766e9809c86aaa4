//! `faultline bench --json`: every case on every robot, with sane numbers, in a very short
//! run (the hidden `--samples`); and the finite-difference baseline computes what the
//! analytic gradients do; `--scaling` times every size and writes a plot that renders.

mod common;

use common::{json, keys};
use serde_json::Value;

const CASES: [&str; 8] = [
    "fk",
    "fk_jacobian",
    "delta_values",
    "delta_values_at",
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
    let set = v["machine"]["instruction_set"].as_str().unwrap();
    assert_eq!(set, faultline_kinematics::vector::instruction_set(), "the set the library chose");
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
    assert_eq!(names, &CASES[..7]);
    let skipped = v["skipped"].as_array().unwrap();
    assert_eq!(skipped.len(), 1);
    assert_eq!(skipped[0]["name"], "gp_step");
    assert!(skipped[0]["reason"].as_str().unwrap().contains("redundancy"), "{}", skipped[0]);
}

/// `bench --scaling`: every size timed, finite exponents, and a plot resvg renders with
/// its axis labels and the fitted exponents in the legend.
#[test]
fn the_scaling_run_times_every_size_fits_finite_exponents_and_writes_a_plot() {
    let dir = std::env::temp_dir().join(format!("faultline-bench-scaling-{}", std::process::id()));
    let svg = dir.join("x.svg");
    let v =
        json(&["bench", "--scaling", "--quick", "--samples", "2", "--out", svg.to_str().unwrap(), "--json"]);
    for key in ["figure", "gradient_threads", "load_average", "machine", "quick", "scaling", "seconds"] {
        assert!(keys(&v).contains(&key), "no {key} in {:?}", keys(&v));
    }
    // rayon's pool: RAYON_NUM_THREADS when set (the child inherits it), else one per core
    let threads =
        std::env::var("RAYON_NUM_THREADS").ok().and_then(|t| t.parse::<u64>().ok()).filter(|&t| t > 0);
    assert_eq!(v["gradient_threads"].as_u64(), threads.or(v["machine"]["cores"].as_u64()));
    let s = &v["scaling"];
    let n: Vec<u64> = s["n"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap()).collect();
    assert_eq!(n, [10, 20, 50, 100, 200, 500, 1000], "--quick stops at 1000");
    for series in ["fk_ns", "values_ns", "gradients_ns"] {
        let t = s[series].as_array().unwrap();
        assert_eq!(t.len(), n.len(), "{series}");
        assert!(t.iter().all(|x| x.as_f64().unwrap() > 0.0), "{series}: {t:?}");
    }
    let e = &s["exponents"];
    assert_eq!(e["fit_from_n"], 100);
    for q in ["fk", "values", "gradients"] {
        for k in ["least_squares", "intercept", "two_point_100_1000"] {
            let x = e[q][k].as_f64().unwrap_or_else(|| panic!("{q}.{k}: {}", e[q][k]));
            assert!(x.is_finite(), "{q}.{k} = {x}");
        }
        // Sane, not tight: a debug-ish test build on a shared machine.
        let x = e[q]["least_squares"].as_f64().unwrap();
        assert!(x > 0.3 && x < 3.5, "{q}: exponent {x}");
    }
    assert_eq!(e["values"]["target"], 1.1);
    assert_eq!(e["gradients"]["target"], 2.1);
    assert!(e["fk"]["target"].is_null());
    assert_eq!(v["figure"], svg.to_str().unwrap());

    let data = std::fs::read(&svg).unwrap();
    let mut options = resvg::usvg::Options::default();
    options.fontdb_mut().load_system_fonts();
    options.fontdb_mut().set_sans_serif_family("DejaVu Sans");
    let tree = resvg::usvg::Tree::from_data(&data, &options).unwrap();
    let size = tree.size().to_int_size();
    assert!(size.width() >= 600 && size.height() >= 400, "{size:?}");
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, resvg::tiny_skia::Transform::default(), &mut pixmap.as_mut());
    let coloured = pixmap
        .pixels()
        .iter()
        .filter(|p| {
            let (r, g, b) = (p.red() as i32, p.green() as i32, p.blue() as i32);
            r.max(g).max(b) - r.min(g).min(b) > 60
        })
        .count();
    assert!(coloured > 500, "no coloured series drawn ({coloured} pixels)");
    let text = String::from_utf8(data).unwrap();
    for label in ["n (joints)", "time per call (µs)", "fitted exponent"] {
        assert!(text.contains(label), "no {label:?} in the SVG");
    }
    assert!(text.contains("release build") || text.contains("debug build"), "no build in the caption");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn scaling_flags_need_scaling_and_exclude_a_users_robot() {
    let out = common::faultline(&["bench", "--out", "x.svg"]);
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
    let out = common::faultline(&["bench", "--scaling", "--robot", "fixtures/robots/planar3.toml"]);
    assert_eq!(out.status.code(), Some(2), "{}", String::from_utf8_lossy(&out.stderr));
}
