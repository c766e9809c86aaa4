//! `faultline clearance`, `self-motion --criterion clearance` and `clearance-study` on the
//! vendored Panda in fixtures/scenes/panda-cell.toml: issue 31's JSON contract, the outcomes
//! against the library and the brute-force-tested query, and the study's figure rendered.

mod common;

use common::{faultline, json, keys, root};

const PANDA: &str = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf";
const CELL: &str = "fixtures/scenes/panda-cell.toml";

#[test]
fn the_json_contract_and_a_contact_with_the_wall() {
    let v = json(&[
        "clearance",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "home",
        "--failure",
        "calibration:0.5",
        "--scene",
        CELL,
        "--json",
    ]);
    for key in ["failure", "joints", "robot", "scene"] {
        assert!(keys(&v).contains(&key), "no {key} in {:?}", keys(&v));
    }
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 7);
    for j in joints {
        for key in [
            "joint",
            "q_error",
            "start_clearance",
            "min_clearance",
            "at_fraction",
            "contact",
            "first_contact_fraction",
            "link",
            "obstacle",
        ] {
            assert!(keys(j).contains(&key), "no {key} in {:?}", keys(j));
        }
        // min_clearance 0 and first_contact_fraction a number on contact, null otherwise
        if j["contact"].as_bool().unwrap() {
            assert_eq!(j["min_clearance"].as_f64(), Some(0.0));
            assert!(j["first_contact_fraction"].is_f64());
        } else {
            assert!(j["first_contact_fraction"].is_null());
            assert!(j["min_clearance"].as_f64().unwrap() > 0.0);
        }
    }
    // joint 2 backwards by 0.5 rad: link 5 meets the wall (a half-space at x = −0.35)
    let j2 = &joints[1];
    assert_eq!((j2["link"].as_str(), j2["obstacle"].as_str()), (Some("panda_link5"), Some("wall")));
    assert_eq!(j2["q_error"].as_f64(), Some(-0.5));
    // the one-joint run and --hull agree on a plane contact (the hull's vertices are the mesh's)
    let hull = json(&[
        "clearance",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "home",
        "--failure",
        "calibration:0.5",
        "--scene",
        CELL,
        "--joint",
        "2",
        "--hull",
        "--json",
    ]);
    let t = |x: &serde_json::Value| x["first_contact_fraction"].as_f64().unwrap();
    assert!((t(&hull["joints"][0]) - t(j2)).abs() < 1e-9);
}

#[test]
fn a_start_in_contact_is_an_outcome_and_bad_scenes_are_one_line_errors() {
    let dir = std::env::temp_dir().join(format!("faultline-clearance-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("through.toml");
    // a slab through the upper arm at home
    std::fs::write(
        &scene,
        "[[obstacle]]\nname = \"slab\"\nshape = \"box\"\nsize = [1, 1, 0.05]\nxyz = [0, 0, 0.8]\n",
    )
    .unwrap();
    let v = json(&[
        "clearance",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "home",
        "--failure",
        "free-swinging",
        "--scene",
        scene.to_str().unwrap(),
        "--json",
    ]);
    let j1 = &v["joints"][0];
    assert_eq!(j1["outcome"], "start_in_contact");
    assert_eq!((j1["contact"].as_bool(), j1["start_clearance"].as_f64()), (Some(true), Some(0.0)));
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[[obstacle]]\nname = \"t\"\nshape = \"box\"\nsize = [1, -1, 1]\n").unwrap();
    let out = faultline(&[
        "clearance",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "home",
        "--failure",
        "free-swinging",
        "--scene",
        bad.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && err.contains("bad.toml")
            && err.contains("obstacle 't'")
            && err.contains("size"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

#[test]
fn self_motion_finds_the_roomiest_configuration_on_the_loop() {
    let v = json(&[
        "self-motion",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "home",
        "--failure",
        "calibration:0.3",
        "--criterion",
        "clearance",
        "--scene",
        CELL,
        "--json",
    ]);
    let best = v["best"]["cost"].as_f64().unwrap();
    let worst = v["worst"]["cost"].as_f64().unwrap();
    let start = v["start_cost"].as_f64().unwrap();
    // the cost is minus the worst joint's clearance: best ≤ start ≤ worst
    assert!(best <= start && start <= worst, "{best} {start} {worst}");
    // and at the best q the clearance command reports that clearance as the worst joint's
    let q: Vec<String> =
        v["best"]["q"].as_array().unwrap().iter().map(|x| format!("{}", x.as_f64().unwrap())).collect();
    let c = json(&[
        "clearance",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        &q.join(","),
        "--failure",
        "calibration:0.3",
        "--scene",
        CELL,
        "--json",
    ]);
    let least = c["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["min_clearance"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!((least + best).abs() < 1e-9, "{least} vs {best}");
}

#[test]
fn the_study_runs_at_small_size_and_its_figure_renders() {
    let dir = std::env::temp_dir().join(format!("faultline-clearance-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("study.svg");
    let v = json(&[
        "clearance-study",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--scene",
        CELL,
        "--poses",
        "2",
        "--seed",
        "3",
        "--svg",
        svg.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["poses"].as_u64().unwrap() + v["skipped"].as_u64().unwrap(), 2);
    for p in v["pairs"].as_array().unwrap() {
        // the loop's most clearance is at least what its Σδ̂ minimiser has
        assert!(p[1].as_f64().unwrap() >= p[0].as_f64().unwrap() - 1e-12, "{p}");
    }
    for path in [svg, root().join("docs/figures/clearance-study-panda.svg")] {
        let data = std::fs::read(&path).unwrap();
        let mut options = resvg::usvg::Options::default();
        options.fontdb_mut().load_system_fonts();
        options.fontdb_mut().set_sans_serif_family("DejaVu Sans");
        let tree = resvg::usvg::Tree::from_data(&data, &options).unwrap();
        let size = tree.size().to_int_size();
        let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
        resvg::render(&tree, resvg::tiny_skia::Transform::default(), &mut pixmap.as_mut());
        let coloured =
            pixmap.pixels().iter().filter(|p| (p.red() as i32 - p.blue() as i32).abs() > 60).count();
        assert!(coloured > 20, "{}: no dots drawn", path.display());
        if let Ok(out) = std::env::var("FAULTLINE_FIGURE_PNG") {
            pixmap
                .save_png(std::path::Path::new(&out).join(path.file_name().unwrap()).with_extension("png"))
                .unwrap();
        }
    }
}

/// An MJCF robot's own surroundings are its scene when no --scene is given: gymnasium's
/// Pusher, whose worldbody holds one collision geom off the arm (the object's cylinder;
/// the plane is skipped, the goal and the sphere are visual), gives the same numbers as the
/// same cylinder written by hand in a TOML scene from the XML's numbers.
#[test]
fn an_mjcf_worldbody_is_a_scene_equal_to_the_same_obstacle_written_by_hand() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let toml = dir.join("pusher-object.toml");
    // body "object" at (0.45, −0.05, −0.275), its cylinder of size "0.05 0.05": radius 0.05,
    // half-length 0.05 (MuJoCo's half-sizes), so length 0.1, centred on the body
    std::fs::write(
        &toml,
        "[[obstacle]]\nname = \"object:geom0\"\nshape = \"cylinder\"\nradius = 0.05\nlength = 0.1\nxyz = [0.45, -0.05, -0.275]\n",
    )
    .unwrap();
    let base = [
        "clearance",
        "--robot",
        "fixtures/robots/gymnasium-pusher/pusher.xml",
        "--tip",
        "tips_arm",
        "--q",
        "0,0.4,0,-0.6,0,-0.4,0",
        "--failure",
        "calibration:0.8",
        "--json",
    ];
    let own = json(&base);
    let toml_arg = toml.display().to_string();
    let mut by_hand_args = base.to_vec();
    by_hand_args.extend(["--scene", toml_arg.as_str()]);
    let by_hand = json(&by_hand_args);
    assert!(own["scene"].as_str().unwrap().ends_with("pusher.xml"));
    let (a, b) = (own["joints"].as_array().unwrap(), by_hand["joints"].as_array().unwrap());
    assert_eq!(a.len(), 7);
    let mut named = 0;
    for (x, y) in a.iter().zip(b) {
        for key in ["start_clearance", "min_clearance", "at_fraction", "first_contact_fraction"] {
            match (x[key].as_f64(), y[key].as_f64()) {
                (Some(u), Some(v)) => assert!((u - v).abs() <= 1e-12 * (1.0 + v.abs()), "{key}: {u} vs {v}"),
                (u, v) => assert_eq!(u, v, "{key}"),
            }
        }
        assert_eq!(x["contact"], y["contact"]);
        assert_eq!(x["obstacle"], y["obstacle"]);
        named += usize::from(x["obstacle"] == "object:geom0");
    }
    assert!(named > 0, "the object is the nearest obstacle of some joint: {own}");
    // a robot file with nothing around it and no --scene: one line naming the file
    let o = faultline(&[
        "clearance",
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        "home",
        "--failure",
        "free-swinging",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no scene") && err.contains("panda.urdf") && err.lines().count() == 1, "{err}");
}
