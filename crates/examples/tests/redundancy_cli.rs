//! The redundancy commands end to end (`optimize`, `self-motion`, `track`): JSON shapes
//! (contracts), the orderings worst ≥ start ≥ best, the task held, q inside the limits,
//! and one-line errors with a non-zero exit on bad input.
// The fixtures' joint limits are written as their files give them (3.141, 6.28), not π.
#![allow(clippy::approx_constant)]

use serde_json::Value;

mod common;

use common::{faultline, json, keys};

fn has_keys(v: &Value, want: &[&str]) {
    let k = keys(v);
    for w in want {
        assert!(k.contains(w), "missing key {w} in {k:?}");
    }
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// One line on stderr, non-zero exit, nothing on stdout.
fn fails_one_line(args: &[&str]) -> String {
    let out = faultline(args);
    assert!(!out.status.success(), "{args:?} succeeded");
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("error: "), "{err}");
    assert!(out.stdout.is_empty());
    err
}

const PANDA: &str = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf";
const PANDA_Q: &str = "0,-0.785,0,-2.356,0,1.571,0.785";

fn panda(cmd: &str) -> Vec<&str> {
    vec![
        cmd,
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        PANDA_Q,
        "--failure",
        "free-swinging",
        "--phi",
        "path-length",
    ]
}

fn k1207i(cmd: &str) -> Vec<&str> {
    vec![
        cmd,
        "--robot",
        "fixtures/robots/k1207i.toml",
        "--q",
        "home",
        "--failure",
        "calibration:0.1",
        "--phi",
        "euclidean",
        "--link",
        "7",
        "--joint",
        "5",
    ]
}

fn planar(cmd: &str) -> Vec<&str> {
    vec![
        cmd,
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--task",
        "plane",
        "--xyz=0.61,-1.92,0",
        "--failure",
        "free-swinging",
        "--phi",
        "euclidean",
    ]
}

/// Joint limits of the fixtures (rad), as their files give them (planar3: none).
fn limits(robot: &str) -> Vec<(f64, f64)> {
    match robot {
        "panda" => vec![
            (-2.8973, 2.8973),
            (-1.7628, 1.7628),
            (-2.8973, 2.8973),
            (-3.0718, -0.0698),
            (-2.8973, 2.8973),
            (-0.0175, 3.7525),
            (-2.8973, 2.8973),
        ],
        "k1207i" => vec![
            (-3.141, 3.141),
            (-3.051, -0.0543),
            (-6.28, 0.0),
            (-3.051, 0.0),
            (-6.28, 6.28),
            (-2.967, 0.61),
            (-6.28, 6.28),
        ],
        _ => vec![],
    }
}

fn inside(robot: &str, q: &[f64]) {
    for (i, (&v, (lo, hi))) in q.iter().zip(limits(robot)).enumerate() {
        assert!(v >= lo - 1e-12 && v <= hi + 1e-12, "{robot} joint {}: {v} outside [{lo}, {hi}]", i + 1);
    }
}

const OPTIMIZE_KEYS: [&str; 12] = [
    "direction",
    "iterations",
    "method",
    "projected_gradient_norm",
    "q",
    "robot",
    "start_cost",
    "start_q",
    "stop",
    "task",
    "task_error",
    "cost",
];

fn optimize(base: Vec<&str>, extra: &[&str]) -> Value {
    let mut a = base;
    a.extend_from_slice(extra);
    a.push("--json");
    let v = json(&a);
    has_keys(&v, &OPTIMIZE_KEYS);
    v
}

#[test]
fn optimize_orders_worst_start_best_and_holds_the_task() {
    for (name, base) in [("panda", panda as fn(&str) -> Vec<&str>), ("k1207i", k1207i), ("planar3", planar)] {
        for method in ["gradient-projection", "extended-jacobian"] {
            let best = optimize(base("optimize"), &["--best", "--method", method]);
            let worst = optimize(base("optimize"), &["--worst", "--method", method]);
            assert_eq!(best["robot"], name);
            assert_eq!(best["direction"], "best");
            assert_eq!(worst["direction"], "worst");
            assert_eq!(best["method"], method);
            let start = best["start_cost"].as_f64().unwrap();
            assert_eq!(start, worst["start_cost"].as_f64().unwrap());
            let (b, w) = (best["cost"].as_f64().unwrap(), worst["cost"].as_f64().unwrap());
            assert!(w >= start && start >= b && w > b, "{name} {method}: worst {w} start {start} best {b}");
            for v in [&best, &worst] {
                assert!(v["task_error"].as_f64().unwrap() < 1e-9, "{name}: {v}");
                let stop = v["stop"].as_str().unwrap();
                assert!(
                    ["converged", "joint-limit", "singular", "max-iterations", "stalled"].contains(&stop),
                    "{stop}"
                );
                let q = floats(&v["q"]);
                assert_eq!(q.len(), if name == "planar3" { 3 } else { 7 });
                inside(name, &q);
                assert_eq!(v["task"], if name == "planar3" { "plane" } else { "pose" });
            }
            // The best case converges on every robot (an interior minimum).
            assert_eq!(best["stop"], "converged", "{name} {method}: {best}");
            assert!(best["projected_gradient_norm"].as_f64().unwrap() < 1e-6);
        }
    }
}

#[test]
fn optimize_k1207i_worst_reaches_the_joint_2_limit() {
    let v = optimize(k1207i("optimize"), &["--worst"]);
    assert_eq!(v["stop"], "joint-limit");
    assert_eq!(v["active_limits"], serde_json::json!([2]));
    // The K-1207i's joint 2 lower limit in its robot file is −3.051 rad.
    let q = floats(&v["q"]);
    assert!((q[1] + 3.051).abs() < 1e-9, "{q:?}");
}

#[test]
fn optimize_bad_input_is_one_line() {
    let e = fails_one_line(&[
        "optimize",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--failure",
        "calibration:0.1",
        "--best",
    ]);
    assert!(e.contains("no redundancy"), "{e}");
    let mut a = planar("optimize");
    a[7] = "--xyz=5,0,0";
    a.push("--best");
    let e = fails_one_line(&a);
    assert!(e.contains("unreachable"), "{e}");
    let e = fails_one_line(&[
        "optimize",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--task",
        "plane",
        "--failure",
        "calibration:0.1",
        "--link",
        "1",
        "--joint",
        "3",
        "--best",
    ]);
    assert!(e.contains("constant criterion"), "{e}");
    let mut a = k1207i("optimize");
    a[12] = "9";
    a.push("--best");
    assert!(fails_one_line(&a).contains("--joint 9"));
    // Neither --best nor --worst: a usage error (status 2), one line.
    let out = faultline(&k1207i("optimize"));
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&out.stderr).trim_end().lines().count(), 1);
    let mut a = k1207i("optimize");
    a.extend(["--best", "--xyz=0,0,1", "--position-only"]);
    assert!(fails_one_line(&a).contains("--task pose"));
}

#[test]
fn optimize_table_reads() {
    let mut a = planar("optimize");
    a.push("--best");
    let out = faultline(&a);
    assert!(out.status.success());
    let t = String::from_utf8_lossy(&out.stdout);
    assert!(t.contains("robot planar3") && t.contains("stop converged"), "{t}");
    assert!(!t.contains("NaN") && !t.contains("-0.000"), "{t}");
}

const LOOP_KEYS: [&str; 4] = ["closed", "feasible_fraction", "length", "points"];
const POINT_KEYS: [&str; 4] = ["at_limit", "cost", "loop", "q"];

fn self_motion(base: Vec<&str>, extra: &[&str]) -> Value {
    let mut a = base;
    a.extend_from_slice(extra);
    a.push("--json");
    let v = json(&a);
    has_keys(&v, &["best", "local_maxima", "local_minima", "loops", "robot", "task", "worst"]);
    v
}

#[test]
fn self_motion_extrema_bracket_every_local_extremum() {
    for (name, base) in [("panda", panda as fn(&str) -> Vec<&str>), ("k1207i", k1207i), ("planar3", planar)] {
        for extra in [&[][..], &["--all-loops"][..]] {
            let v = self_motion(base("self-motion"), extra);
            assert_eq!(v["robot"], name);
            let loops = v["loops"].as_array().unwrap();
            assert!(!loops.is_empty());
            if extra.is_empty() {
                assert_eq!(loops.len(), 1);
            }
            for l in loops {
                has_keys(l, &LOOP_KEYS);
                assert_eq!(l["closed"], true, "{name}: {l}");
                let f = l["feasible_fraction"].as_f64().unwrap();
                assert!((0.0..=1.0).contains(&f));
                assert!(l["points"].as_u64().unwrap() > 10);
                assert!(l["length"].as_f64().unwrap() > 0.0);
            }
            let (w, b) = (&v["worst"], &v["best"]);
            has_keys(w, &POINT_KEYS);
            has_keys(b, &POINT_KEYS);
            let (wc, bc) = (w["cost"].as_f64().unwrap(), b["cost"].as_f64().unwrap());
            assert!(wc > bc, "{name}: worst {wc} best {bc}");
            let start = v["start_cost"].as_f64().unwrap();
            // START's loop is feasible at START, so the global extrema bracket its cost.
            assert!(wc >= start * (1.0 - 1e-12) && start >= bc * (1.0 - 1e-12), "{name}: {wc} {start} {bc}");
            let extrema: Vec<&Value> = v["local_minima"]
                .as_array()
                .unwrap()
                .iter()
                .chain(v["local_maxima"].as_array().unwrap())
                .collect();
            assert!(!extrema.is_empty());
            for p in extrema.iter().chain([&w, &b]) {
                has_keys(p, &POINT_KEYS);
                let c = p["cost"].as_f64().unwrap();
                assert!(c <= wc && c >= bc, "{name}: {c} outside [{bc}, {wc}]");
                assert!((p["loop"].as_u64().unwrap() as usize) < loops.len());
                inside(name, &floats(&p["q"]));
            }
        }
    }
}

/// Along the self-motion the global best is no worse than what gradient projection
/// reaches from START, and the worst no better (up to the refinement's precision).
#[test]
fn self_motion_agrees_with_optimize_on_the_planar_arm() {
    let v = self_motion(planar("self-motion"), &[]);
    let best = optimize(planar("optimize"), &["--best"]);
    let worst = optimize(planar("optimize"), &["--worst"]);
    let tol = 1e-9;
    assert!(v["best"]["cost"].as_f64().unwrap() <= best["cost"].as_f64().unwrap() + tol);
    assert!(v["worst"]["cost"].as_f64().unwrap() >= worst["cost"].as_f64().unwrap() - tol);
    // The planar arm has no joint limits: the whole loop is feasible.
    assert_eq!(v["loops"][0]["feasible_fraction"].as_f64().unwrap(), 1.0);
}

#[test]
fn self_motion_bad_input_is_one_line() {
    // planar3 with a position task: 3 joints, 3 rows.
    let e = fails_one_line(&[
        "self-motion",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--task",
        "position",
        "--failure",
        "calibration:0.1",
    ]);
    assert!(e.contains("no redundancy"), "{e}");
    // The Panda with a position task has 4 degrees of redundancy, not one.
    let mut a = panda("self-motion");
    a.extend(["--task", "position"]);
    assert!(fails_one_line(&a).contains("exactly one degree of redundancy"));
    let mut a = planar("self-motion");
    a[7] = "--xyz=5,0,0";
    assert!(fails_one_line(&a).contains("unreachable"));
    let mut a = k1207i("self-motion");
    a[10] = "8";
    assert!(fails_one_line(&a).contains("--link 8"));
}

/// A path CSV in the temp folder (unique per test name).
fn path_file(name: &str, text: &str) -> String {
    let p = std::env::temp_dir().join(format!("faultline-track-{}-{name}.csv", std::process::id()));
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// The planar arm's end point moving 0.1 m in x and 0.05 m in y over 11 poses.
fn planar_path() -> String {
    let mut s = String::from("t,x,y,z\n");
    for k in 0..11 {
        let t = k as f64 / 10.0;
        s += &format!("{t},{},{},0\n", 0.61 + 0.1 * t, -1.92 + 0.05 * t);
    }
    s
}

/// The K-1207i's hand pose (37) moving 5 cm along x and 2 cm along z, orientation fixed
/// (R = R_y(−π/2), the paper's rotation 0,0,−1,0,1,0,1,0,0).
fn k1207i_path() -> String {
    let mut s = String::from("t,x,y,z,roll,pitch,yaw\n");
    for k in 0..11 {
        let t = k as f64 / 10.0;
        s += &format!("{t},{},-0.6,{},0,{},0\n", -0.25 + 0.05 * t, 0.02 * t, -std::f64::consts::FRAC_PI_2);
    }
    s
}

fn track_args<'a>(base: &[&'a str], path: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    // base without the task target flags: track takes its targets from the path.
    let mut a: Vec<&str> = base.iter().copied().filter(|s| !s.starts_with("--xyz")).collect();
    a.extend(["--path", path]);
    a.extend_from_slice(extra);
    a
}

#[test]
fn track_follows_the_path_one_row_per_pose() {
    let planar_csv = path_file("planar", &planar_path());
    let k_csv = path_file("k1207i", &k1207i_path());
    for (name, base, csv, n) in
        [("planar3", planar("track"), &planar_csv, 3usize), ("k1207i", k1207i("track"), &k_csv, 7)]
    {
        for method in ["gradient-projection", "extended-jacobian", "augmented-jacobian"] {
            let a = track_args(&base, csv, &["--method", method]);
            let out = faultline(&a);
            assert!(out.status.success(), "{name} {method}: {}", String::from_utf8_lossy(&out.stderr));
            let text = String::from_utf8_lossy(&out.stdout).to_string();
            let lines: Vec<&str> = text.lines().collect();
            let mut header = vec!["t".to_string()];
            header.extend((1..=n).map(|i| format!("q{i}")));
            header.extend(["cost".to_string(), "task_error".to_string()]);
            assert_eq!(lines[0], header.join(","));
            assert_eq!(lines.len(), 1 + 11, "{name} {method}: one row per pose\n{text}");
            for l in &lines[1..] {
                let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
                assert_eq!(v.len(), n + 3);
                assert!(v[n + 2] < 1e-9, "{name} {method}: task error {}", v[n + 2]);
                inside(name, &v[1..=n]);
            }
            let mut a = a.clone();
            a.push("--json");
            let v = json(&a);
            has_keys(&v, &["method", "robot", "samples", "stop", "task"]);
            assert_eq!(v["stop"], "completed");
            assert_eq!(v["method"], method);
            let samples = v["samples"].as_array().unwrap();
            assert_eq!(samples.len(), 11);
            for s in samples {
                has_keys(s, &["cost", "q", "t", "task_error"]);
                assert!(s["task_error"].as_f64().unwrap() < 1e-9);
            }
            if method == "augmented-jacobian" {
                // The cost is held at its value at the (projected) start.
                let c0 = samples[0]["cost"].as_f64().unwrap();
                for s in samples {
                    assert!((s["cost"].as_f64().unwrap() - c0).abs() <= 1e-8 * c0.abs());
                }
            }
        }
    }
}

#[test]
fn track_bad_path_is_one_line_naming_the_line() {
    let base = planar("track");
    for (name, text, want) in [
        ("header", "t,x,y\n0,0.61,-1.92\n", "line 1"),
        ("columns", "t,x,y,z\n0,0.61,-1.92,0\n0.1,0.62,-1.92\n", "line 3"),
        ("number", "t,x,y,z\n0,0.61,-1.92,0\n0.1,0.62,abc,0\n", "line 3"),
        ("empty", "t,x,y,z\n", "no pose"),
    ] {
        let p = path_file(name, text);
        let e = fails_one_line(&track_args(&base, &p, &[]));
        assert!(e.contains(want) && e.contains("--path"), "{name}: {e}");
    }
    // A pose task needs the orientation columns.
    let p = path_file("pose-header", &planar_path());
    let e = fails_one_line(&track_args(&k1207i("track"), &p, &[]));
    assert!(e.contains("roll,pitch,yaw"), "{e}");
    let e = fails_one_line(&track_args(&base, "no/such/file.csv", &[]));
    assert!(e.contains("cannot read"), "{e}");
}
