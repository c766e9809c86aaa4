//! The command line end to end: JSON shapes (contracts other tools read), exit codes and
//! one-line errors on bad input.

mod common;

use common::{faultline, json, keys, root};
use serde_json::Value;
use std::path::PathBuf;

/// `measure` on the K-1207i at its home configuration; the tests append the rest.
const MEASURE: [&str; 5] = ["measure", "--robot", "fixtures/robots/k1207i.toml", "--q", "home"];

const PANDA: &str = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf";

#[test]
fn frames_json_shape() {
    let v = json(&["frames", "--robot", "fixtures/robots/k1207i.toml", "--q", "home", "--json"]);
    assert_eq!(keys(&v), ["dof", "jacobian", "joints", "links", "robot"]);
    assert_eq!(v["robot"], "k1207i");
    assert_eq!(v["dof"], 7);
    let j = &v["joints"][0];
    assert_eq!(keys(j), ["axis_direction", "axis_point", "joint", "kind", "name"]);
    assert_eq!(j["joint"], 1);
    assert_eq!(j["kind"], "revolute");
    assert_eq!(j["axis_direction"], serde_json::json!([0.0, 0.0, 1.0]));
    let l = &v["links"][6];
    assert_eq!(keys(l), ["link", "name", "position", "rotation"]);
    assert_eq!(l["link"], 7);
    // home is the paper's pose (37): the tool (= link 7) origin is at (-0.25, -0.60, 0).
    let p: Vec<f64> = l["position"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((p[0] + 0.25).abs() < 1e-8 && (p[1] + 0.60).abs() < 1e-8 && p[2].abs() < 1e-8, "{p:?}");
    assert_eq!(v["jacobian"].as_array().unwrap().len(), 6);
    assert_eq!(v["jacobian"][0].as_array().unwrap().len(), 7);
}

#[test]
fn frames_reads_urdf_with_tip() {
    let v = json(&["frames", "--robot", PANDA, "--tip", "panda_hand", "--q", "zeros", "--json"]);
    assert_eq!(v["dof"], 7);
    assert_eq!(v["links"][0]["name"], "panda_link1");
}

#[test]
fn measure_json_shape_and_total() {
    let v = json(
        &[&MEASURE[..], &["--phi", "euclidean", "--failure", "calibration:0.1", "--link", "7", "--json"]]
            .concat(),
    );
    assert_eq!(keys(&v), ["failure", "joints", "link", "phi", "robot", "total", "weighting"]);
    assert_eq!(v["phi"], "euclidean");
    assert_eq!(v["failure"], "calibration:0.1");
    assert_eq!(v["weighting"], "geometry");
    assert_eq!(v["link"], 7);
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 7);
    assert_eq!(keys(&joints[0]), ["gradient", "joint", "joint_error", "measure", "status"]);
    assert_eq!(joints[0]["status"], "bounded");
    assert_eq!(joints[0]["joint_error"], 0.1);
    assert_eq!(joints[0]["gradient"].as_array().unwrap().len(), 7);
    let sum: f64 = joints.iter().map(|j| j["measure"].as_f64().unwrap()).sum();
    assert!((sum - v["total"].as_f64().unwrap()).abs() <= 1e-15 * sum.abs());
    assert!(joints.iter().all(|j| j["measure"].as_f64().unwrap() > 0.0));
    let tail = ["--phi", "path-length", "--failure", "calibration:1", "--weighting", "inertial", "--json"];
    let all = json(&[&MEASURE[..], &tail].concat());
    assert_eq!(all["link"], Value::Null);
    assert_eq!(all["weighting"], "inertial");
}

#[test]
fn moments_json_shape() {
    let v = json(&["moments", "--robot", "fixtures/robots/planar3.toml", "--json"]);
    assert_eq!(keys(&v), ["links", "robot"]);
    let l = &v["links"][0];
    assert_eq!(keys(l), ["I", "h", "link", "m", "name"]);
    // each link's unit segment from (-1,0,0) to the origin, ρ = 1 m⁻¹: m = 1, h = (-1/2, 0, 0)
    assert!((l["m"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!((l["h"][0].as_f64().unwrap() + 0.5).abs() < 1e-12);
    assert!((l["I"][1][1].as_f64().unwrap() - 1.0 / 3.0).abs() < 1e-12);
}

#[test]
fn settle_json_shape_and_consistency() {
    let v =
        json(&["settle", "--robot", "fixtures/robots/k1207i.toml", "--q", "home", "--joint", "3", "--json"]);
    assert_eq!(keys(&v), ["gradient", "hit_stop", "joint", "joint_error", "neutral", "robot", "settled_q"]);
    assert_eq!(v["joint"], 3);
    let settled: Vec<f64> = v["settled_q"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let home = [2.5004179367100297, -1.9364026672397647, -1.5167802160027795];
    let e = v["joint_error"].as_f64().unwrap();
    assert!((settled[2] - (home[2] + e)).abs() < 1e-12);
    assert!((settled[0] - home[0]).abs() < 1e-15);
    // joint 1 of the K-1207i turns about the vertical: no gravity torque, neutral.
    let n =
        json(&["settle", "--robot", "fixtures/robots/k1207i.toml", "--q", "home", "--joint", "1", "--json"]);
    assert_eq!(n["neutral"], true);
    assert_eq!(n["joint_error"], 0.0);
}

#[test]
fn measure_with_free_swinging_reports_status() {
    let v = json(&[
        "measure",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--failure",
        "free-swinging",
        "--json",
    ]);
    let joints = v["joints"].as_array().unwrap();
    assert!(joints.iter().all(|j| j["status"] == "settled"), "{joints:?}");
    // The planar arm's last link hangs straight down at rest: q̃_3 = −π/2 at home.
    let s =
        json(&["settle", "--robot", "fixtures/robots/planar3.toml", "--q", "home", "--joint", "3", "--json"]);
    assert!((s["joint_error"].as_f64().unwrap() - joints[2]["joint_error"].as_f64().unwrap()).abs() < 1e-15);
}

#[test]
fn ik_json_reaches_pose_37() {
    let v = json(&[
        "ik",
        "--robot",
        "fixtures/robots/k1207i.toml",
        "--xyz=-0.25,-0.60,0",
        "--rotation",
        "0,0,-1,0,1,0,1,0,0",
        "--start",
        "zeros",
        "--json",
    ]);
    assert_eq!(keys(&v), ["iterations", "orientation_residual", "position_residual", "q", "robot"]);
    let q: Vec<String> = v["q"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap().to_string()).collect();
    let f = json(&["frames", "--robot", "fixtures/robots/k1207i.toml", "--q", &q.join(","), "--json"]);
    let p: Vec<f64> =
        f["links"][6]["position"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((p[0] + 0.25).abs() < 1e-8 && (p[1] + 0.60).abs() < 1e-8 && p[2].abs() < 1e-8, "{p:?}");
}

#[test]
fn bad_input_is_one_line_and_nonzero() {
    let cases: &[&[&str]] = &[
        &["frames", "--robot", "no/such.toml", "--q", "zeros"],
        &["frames", "--robot", "fixtures/robots/k1207i.toml", "--q", "1,2"],
        &["frames", "--robot", "fixtures/robots/k1207i.toml", "--q", "nan,0,0,0,0,0,0"],
        &["frames", "--robot", "fixtures/robots/k1207i.toml", "--q", "sleeping"],
        &["frames", "--robot", PANDA, "--tip", "no_such_link", "--q", "zeros"],
    ];
    // `measure` on the K-1207i at home, each with one bad failure, φ or link argument.
    let measure_tails: &[&[&str]] = &[
        &["--failure", "calibration:-1"],
        &["--failure", "calibration:0.1,0.2"],
        &["--failure", "calibration:0.1", "--phi", "cubic"],
        &["--failure", "calibration:0.1", "--link", "9"],
    ];
    let measure_cases: Vec<Vec<&str>> =
        measure_tails.iter().map(|tail| [&MEASURE[..], tail].concat()).collect();
    for args in cases.iter().copied().chain(measure_cases.iter().map(Vec::as_slice)) {
        let out = faultline(args);
        assert!(!out.status.success(), "{args:?} should fail");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Tables print what an engineer reads: no `0.000e0`, no `-0.000`, and no round-off such
/// as `-2.1e-20` beside values of order 1e-3 (docs/cli.md: below 1e-12 of the largest
/// value shown beside it prints as 0). The JSON keeps the exact values.
#[test]
fn tables_print_noise_as_zero() {
    let args = [
        "measure",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "0,-0.785,0,-2.356,0,1.571,0.785",
        "--phi",
        "path-length",
        "--failure",
        "free-swinging",
    ];
    let out = faultline(&args);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for bad in ["0.000e0", "-0.000", "e-17", "e-18", "e-19", "e-20"] {
        assert!(!text.contains(bad), "table contains '{bad}':\n{text}");
    }
    // The JSON is exact: the same run has entries that the table rounds to 0 but that
    // are not exactly 0 (the free-swinging gradient of joint 6 has round-off entries).
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let v = json(&with_json);
    let tiny = v["joints"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|j| j["gradient"].as_array().unwrap().iter().map(|g| g.as_f64().unwrap()))
        .filter(|g| *g != 0.0 && g.abs() < 1e-15)
        .count();
    assert!(tiny > 0, "expected round-off entries in the exact JSON");
}

/// `measure` takes `--mesh-policy` like `moments`; choices are validated by clap.
#[test]
fn measure_takes_mesh_policy() {
    for policy in ["hull", "surface", "error"] {
        let v = json(&[
            "measure",
            "--robot",
            PANDA,
            "--tip",
            "panda_hand",
            "--q",
            "home",
            "--failure",
            "calibration:0.1",
            "--mesh-policy",
            policy,
            "--json",
        ]);
        assert_eq!(v["joints"].as_array().unwrap().len(), 7, "{policy}");
    }
    let out = faultline(&[
        "measure",
        "--robot",
        PANDA,
        "--q",
        "home",
        "--failure",
        "calibration:0.1",
        "--mesh-policy",
        "melt",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("possible values: hull, surface, error") && err.trim_end().lines().count() == 1,
        "{err}"
    );
}

/// Weighting is an analysis choice: a robot file that still sets it is refused with a
/// one-line error pointing at `--weighting`; without `--weighting` the CLI uses `geometry`.
#[test]
fn a_weighting_key_in_the_robot_file_points_to_the_flag() {
    let dir = std::env::temp_dir().join(format!("faultline-cli-weighting-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(root().join("fixtures/robots/planar3.toml")).unwrap();
    let file = dir.join("planar3-weighting.toml");
    std::fs::write(&file, format!("weighting = \"inertial\"\n{text}")).unwrap();
    let out = faultline(&["moments", "--robot", file.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("planar3-weighting.toml") && err.contains("--weighting"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
    let v = json(&["moments", "--robot", "fixtures/robots/planar3.toml", "--json"]);
    let m =
        json(&["moments", "--robot", "fixtures/robots/planar3.toml", "--weighting", "geometry", "--json"]);
    assert_eq!(v, m);
}

/// Regression: a COLLADA mesh whose `<p>` indices run past its vertices (or whose `<input>`
/// names a missing source) panicked inside the mesh parser; the panic text, with the build
/// machine's paths, reached the user. Now one line, no panic text, no source paths.
#[test]
fn malformed_collada_prints_one_line_without_panic_text_naming_the_index_or_source() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bad-collada");
    std::fs::create_dir_all(&dir).unwrap();
    let dae = r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="m" meter="1"/></asset>
  <library_geometries><geometry id="m" name="m"><mesh>
    <source id="m-pos"><float_array id="m-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
      <technique_common><accessor source="#m-pos-array" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="m-vtx"><input semantic="POSITION" source="#SOURCE"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#m-vtx" offset="0"/><p>INDICES</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#m"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"##;
    for (name, source, indices, says) in [
        (
            "index",
            "m-pos",
            "0 1 99",
            "<triangles> index 99 of its VERTEX input is past that source's 3 entries",
        ),
        ("source", "no-such-source", "0 1 2", "<input source=\"#no-such-source\"> names no element"),
    ] {
        std::fs::write(
            dir.join(format!("{name}.dae")),
            dae.replace("SOURCE", source).replace("INDICES", indices),
        )
        .unwrap();
        let robot = dir.join(format!("{name}.toml"));
        std::fs::write(
            &robot,
            format!(
                "name = \"m\"\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\n[[link.objects]]\ntype = \"mesh\"\nfile = \"{name}.dae\"\n"
            ),
        )
        .unwrap();
        let out = faultline(&["moments", "--robot", robot.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{name}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{name}: {err}");
        assert!(
            !err.contains("panicked") && !err.contains(".cargo") && !err.contains(".rs:"),
            "{name}: {err}"
        );
        assert!(err.contains(&format!("{name}.dae")), "{name}: {err}");
        assert!(err.contains(says), "{name}: {err}");
        assert!(out.stdout.is_empty());
    }
}
