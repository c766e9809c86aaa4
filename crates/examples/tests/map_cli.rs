//! `faultline map`, `map-merge` and `map-plot` end to end on the Panda: the shards 1/3,
//! 2/3, 3/3 merged equal the single-process map byte for byte (so bit for bit: every f64 is
//! written in its shortest round-trip form), the JSON summary, and one-line typed errors
//! for bad grids, shards and overlapping or missing shards.

mod common;

use common::{faultline, json};

const PANDA: &str = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf";

fn map_args<'a>(out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "map",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--grid",
        "0.35:0.55:3,-0.1:0.1:2,0.4:0.4:1",
        "--rpy",
        "3.14159,0,0",
        "--failure",
        "free-swinging",
        "--phi",
        "path-length",
        "--starts",
        "3",
        "--out",
        out,
    ];
    v.extend_from_slice(extra);
    v
}

fn fails_one_line(args: &[&str]) -> String {
    let out = faultline(args);
    assert!(!out.status.success(), "{args:?} succeeded");
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("error: "), "{err}");
    err
}

#[test]
fn sharded_panda_map_merges_to_the_single_process_map_byte_for_byte() {
    let dir = std::env::temp_dir().join(format!("faultline-map-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = |name: &str| dir.join(name).display().to_string();
    let whole = p("whole.csv");
    let summary = json(&map_args(&whole, &["--json"]));
    assert_eq!(summary["points"], 6);
    assert_eq!(summary["grid_points"], 6);
    assert_eq!(summary["shard"], "1/1");
    assert!(summary["reachable"].as_u64().unwrap() >= 4, "{summary}");
    assert!(summary["ms_per_point"].as_f64().unwrap() > 0.0);
    let shards: Vec<String> = (1..=3).map(|k| p(&format!("shard{k}.csv"))).collect();
    for (k, s) in shards.iter().enumerate() {
        let shard = format!("{}/3", k + 1);
        let r = json(&map_args(s, &["--shard", &shard, "--json"]));
        assert_eq!(r["points"], 2, "{r}");
        assert_eq!(r["indices"][0], 2 * k as u64);
    }
    let merged = p("merged.csv");
    let r = json(&["map-merge", "--out", &merged, &shards[2], &shards[0], &shards[1], "--json"]);
    assert_eq!(r["points"], 6);
    let (a, b) = (std::fs::read(&whole).unwrap(), std::fs::read(&merged).unwrap());
    assert_eq!(String::from_utf8_lossy(&a), String::from_utf8_lossy(&b));
    let text = String::from_utf8(a).unwrap();
    let header = text.lines().find(|l| !l.starts_with('#')).unwrap();
    assert!(
        header.starts_with("index,ix,iy,iz,x,y,z,reachable,method,loops,best,worst,best_q1,"),
        "{header}"
    );
    assert!(header.contains(",worst_q7,") && header.ends_with(",error"), "{header}");
    assert!(text.lines().filter(|l| l.contains(",true,self-motion,")).count() >= 4);
    // overlapping and missing shards are refused
    let e = fails_one_line(&[
        "map-merge",
        "--out",
        &p("bad.csv"),
        &shards[0],
        &shards[1],
        &shards[1],
        &shards[2],
    ]);
    assert!(e.contains("overlap"), "{e}");
    let e = fails_one_line(&["map-merge", "--out", &p("bad.csv"), &shards[0], &shards[2]]);
    assert!(e.contains("missing"), "{e}");
    // a heat map of the slice
    let svg = p("best.svg");
    let out = faultline(&["map-plot", "--map", &merged, "--z", "0.4", "--out", &svg]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.starts_with("<svg") && s.contains("<rect"), "{}", &s[..200.min(s.len())]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_map_input_is_one_line_naming_the_flag() {
    let out = std::env::temp_dir().join("faultline-map-never.csv").display().to_string();
    for (extra_grid, shard, needle) in [
        ("0:1:3,0:1", "1/1", "--grid"),
        ("0:1:3,0:1:2,0:NaN:2", "1/1", "--grid"),
        ("0:1:3,0:1:2,0:1:2", "4/3", "--shard"),
        ("0:1:3,0:1:2,0:1:2", "x", "--shard"),
    ] {
        let mut args = map_args(&out, &["--shard", shard]);
        let g = args.iter().position(|a| *a == "--grid").unwrap();
        args[g + 1] = extra_grid;
        let e = fails_one_line(&args);
        assert!(e.contains(needle), "{e}");
    }
    let e = fails_one_line(&map_args("map.txt", &[]));
    assert!(e.contains("unknown map format"), "{e}");
    let mut args = map_args(&out, &[]);
    let r = args.iter().position(|a| *a == "--rpy").unwrap();
    args.drain(r..r + 2);
    let e = fails_one_line(&args);
    assert!(e.contains("--rpy"), "{e}");
}
