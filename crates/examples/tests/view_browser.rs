//! `faultline view` end to end: the page embeds the numbers of `frames --json` and
//! `measure --json` (to 1e-12, no browser needed), stays small enough, and draws in a real
//! browser — headless Chromium with the network cut off and WebGL through SwiftShader: the
//! picture is not blank, it changes with `#joint=2&t=1` and with `#loop=0.5`, and the page
//! lists no uncaught error.
//!
//! Without Chromium the browser test prints that it skipped, unless `FAULTLINE_CI=1`, where a
//! missing browser fails it (`.ci/run` installs Debian's `chromium`). `FAULTLINE_CHROMIUM`
//! names another binary; `FAULTLINE_VIEW_SHOTS=DIR` keeps the screenshots there.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

mod common;

use common::{faultline, json, root};

const PANDA: &str = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf";
const PANDA_Q: &str = "0,-0.3,0,-2.2,0,2,0.8";

/// A scratch directory of this test run.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("faultline-view-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes a view with `args` (robot and measure flags) to `out` and returns the page.
fn write_view(args: &[&str], out: &Path) -> String {
    let mut all = vec!["view"];
    all.extend_from_slice(args);
    let out_s = out.to_str().unwrap();
    all.extend_from_slice(&["--out", out_s]);
    let run = faultline(&all);
    assert!(run.status.success(), "{all:?}: {}", String::from_utf8_lossy(&run.stderr));
    let said = String::from_utf8_lossy(&run.stdout);
    assert!(said.starts_with(&format!("wrote {out_s} (")) && said.contains(" MB)"), "{said}");
    std::fs::read_to_string(out).unwrap()
}

/// The scene JSON embedded in a page.
fn embedded(html: &str) -> Value {
    let open = r#"<script type="application/json" id="faultline-scene">"#;
    let start = html.find(open).expect("the page embeds the scene") + open.len();
    let len = html[start..].find("</script>").unwrap();
    serde_json::from_str(&html[start..start + len]).unwrap()
}

fn close(a: &Value, b: &Value, what: &str) {
    let (x, y) = (a.as_f64().unwrap(), b.as_f64().unwrap());
    assert!((x - y).abs() <= 1e-12, "{what}: {x} vs {y}");
}

/// The scene's robot, q and joints equal `frames --json` and `measure --json` at q.
fn matches_cli(scene: &Value, robot: &[&str], q: &str, measure: &[&str]) {
    let mut frames_args = vec!["frames"];
    frames_args.extend_from_slice(robot);
    frames_args.extend_from_slice(&["--q", q, "--json"]);
    let frames = json(&frames_args);
    let mut measure_args = vec!["measure"];
    measure_args.extend_from_slice(robot);
    measure_args.extend_from_slice(&["--q", q, "--json"]);
    measure_args.extend_from_slice(measure);
    let m = json(&measure_args);
    assert_eq!(scene["robot"], frames["robot"]);
    assert_eq!(scene["robot"], m["robot"]);
    let joints = scene["joints"].as_array().unwrap();
    assert_eq!(joints.len(), frames["joints"].as_array().unwrap().len());
    assert_eq!(scene["q"].as_array().unwrap().len(), joints.len());
    for (i, j) in joints.iter().enumerate() {
        let (f, mj) = (&frames["joints"][i], &m["joints"][i]);
        assert_eq!(j["joint"], f["joint"]);
        assert_eq!(j["name"], f["name"]);
        for a in 0..3 {
            close(&j["axis_point"][a], &f["axis_point"][a], "axis_point");
            close(&j["axis_direction"][a], &f["axis_direction"][a], "axis_direction");
        }
        close(&j["measure"], &mj["measure"], "measure");
        close(&j["q_error"], &mj["joint_error"], "q_error");
    }
    for (k, l) in frames["links"].as_array().unwrap().iter().enumerate() {
        for a in 0..3 {
            close(&scene["links"][k + 1]["pose"]["p"][a], &l["position"][a], "link position");
        }
    }
}

#[test]
fn the_page_embeds_the_numbers_of_frames_and_measure() {
    let dir = scratch("numbers");
    let panda = ["--robot", PANDA, "--tip", "panda_hand"];
    let measure = ["--failure", "calibration:0.1"];
    let mut args: Vec<&str> = panda.to_vec();
    args.extend_from_slice(&["--q", PANDA_Q]);
    args.extend_from_slice(&measure);
    args.push("--self-motion");
    let html = write_view(&args, &dir.join("panda.html"));
    assert!(html.len() < 20_000_000, "the Panda's page is {} bytes", html.len());
    let scene = embedded(&html);
    matches_cli(&scene, &panda, PANDA_Q, &measure);
    let sm = &scene["self_motion"];
    assert!(!sm["loops"].as_array().unwrap().is_empty());
    assert!(sm["marks"].as_array().unwrap().iter().any(|m| m["kind"] == "worst"));

    // a D-H arm with o_i of one link's object and the path-length φ
    let dh = ["--robot", "fixtures/robots/k1207i-solids.toml"];
    let measure = ["--failure", "calibration:0.05", "--phi", "path-length", "--link", "7"];
    let mut args: Vec<&str> = dh.to_vec();
    args.extend_from_slice(&["--q", "home"]);
    args.extend_from_slice(&measure);
    let scene = embedded(&write_view(&args, &dir.join("k1207i.html")));
    matches_cli(&scene, &dh, "home", &measure);
    assert_eq!(scene["link"], 7);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_view_input_is_one_line() {
    let out = faultline(&[
        "view",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--failure",
        "calibration:0.1",
        "--link",
        "9",
        "--out",
        "/nonexistent/x.html",
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("error: --link 9"), "{err}");
    let out = faultline(&[
        "view",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--failure",
        "calibration:0.1",
        "--out",
        "/nonexistent/dir/x.html",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--out /nonexistent/dir/x.html: cannot write"), "{err}");
}

// ---------------------------------------------------------------- the browser

/// The Chromium binary, if there is one.
fn chromium() -> Option<PathBuf> {
    if let Ok(p) = std::env::var("FAULTLINE_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    ["chromium", "chromium-browser", "google-chrome"].iter().find_map(|name| {
        std::env::var_os("PATH")?.to_str()?.split(':').map(|d| Path::new(d).join(name)).find(|p| p.is_file())
    })
}

/// Headless Chromium with no network, SwiftShader WebGL and a fresh profile, on `url`.
fn browser(chrome: &Path, profile: &Path, url: &str, what: &[String]) -> Vec<u8> {
    let out = Command::new(chrome)
        .args([
            "--headless=new",
            "--no-sandbox",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--host-resolver-rules=MAP * ~NOTFOUND",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
            "--window-size=1280,800",
            "--virtual-time-budget=15000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(what)
        .arg(url)
        .output()
        .unwrap();
    assert!(out.status.success(), "chromium on {url}: {}", String::from_utf8_lossy(&out.stderr));
    out.stdout
}

/// A screenshot's pixels as RGB rows.
struct Picture {
    width: usize,
    height: usize,
    rgb: Vec<[u8; 3]>,
}

fn decode(path: &Path) -> Picture {
    let bytes = std::fs::read(path).unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes)).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let (width, height) = (info.width as usize, info.height as usize);
    let channels = info.line_size / width;
    let rgb = (0..width * height)
        .map(|p| {
            let (y, x) = (p / width, p % width);
            let o = y * info.line_size + x * channels;
            if channels >= 3 {
                [buf[o], buf[o + 1], buf[o + 2]]
            } else {
                [buf[o]; 3]
            }
        })
        .collect();
    Picture { width, height, rgb }
}

/// The 3-D view's part of the picture: left of the 380 px panel, without the legend's
/// corner (its colour bar is drawn whatever the scene).
fn in_view(p: &Picture, i: usize) -> bool {
    let (x, y) = (i % p.width, i / p.width);
    x < p.width - 380 && !(x < 320 && y + 110 > p.height)
}

/// Pixels of the 3-D view that are not the background (#f4f5f7) nor the grid's greys.
fn drawn(p: &Picture) -> usize {
    (0..p.rgb.len())
        .filter(|&i| in_view(p, i))
        .filter(|&i| {
            let [r, g, b] = p.rgb[i];
            let grey = r.abs_diff(g) < 8 && g.abs_diff(b) < 10;
            !grey
        })
        .count()
}

/// Pixels of the 3-D view that differ between two pictures.
fn changed(a: &Picture, b: &Picture) -> usize {
    assert_eq!((a.width, a.height), (b.width, b.height));
    (0..a.rgb.len())
        .filter(|&i| in_view(a, i))
        .filter(|&i| (0..3).any(|c| a.rgb[i][c].abs_diff(b.rgb[i][c]) > 24))
        .count()
}

/// Opens `page#hash`, checks the page says ready with no error, and returns the picture.
fn look(chrome: &Path, dir: &Path, page: &Path, hash: &str, name: &str) -> Picture {
    let url = format!("file://{}{hash}", page.display());
    let shot = dir.join(format!("{name}.png"));
    // one launch: the DOM after the page settled on stdout, and the screenshot
    let what = ["--dump-dom".to_string(), format!("--screenshot={}", shot.display())];
    let dom = String::from_utf8(browser(chrome, &dir.join(format!("profile-{name}")), &url, &what)).unwrap();
    let body =
        dom.find("<body").map(|s| &dom[s..dom[s..].find('>').map_or(dom.len(), |e| s + e)]).unwrap_or("");
    let errors = dom
        .find(r#"<ul id="faultline-errors""#)
        .map(|s| &dom[s..dom[s..].find("</ul>").map_or(dom.len(), |e| s + e)]);
    assert!(body.contains(r#"data-status="ready""#), "{name}: {body} {errors:?}");
    assert!(errors.is_some_and(|e| !e.contains("<li>")), "{name}: uncaught errors {errors:?}");
    if let Ok(keep) = std::env::var("FAULTLINE_VIEW_SHOTS") {
        std::fs::create_dir_all(&keep).unwrap();
        std::fs::copy(&shot, Path::new(&keep).join(format!("{name}.png"))).unwrap();
    }
    let p = decode(&shot);
    let area = (p.width - 380) * p.height;
    let d = drawn(&p);
    // without the arm only the base axes and the gravity arrow are coloured (thin lines)
    assert!(d > area / 200, "{name}: only {d} of {area} pixels drawn — blank?");
    println!("{name}: {d} of {area} view pixels drawn ({})", body);
    p
}

/// A D-H chain of `n` links, each a 4 mm segment with a twist from a fixed cycle (a
/// coiled chain a few metres long, like `faultline bench`'s random chains).
fn thousand_link_chain(n: usize) -> String {
    let mut s = String::from("name = \"chain\"\ngravity = [0.0, 0.0, -9.81]\n");
    for k in 1..=n {
        let alpha = [0.3, -0.3, 1.2, -1.2][k % 4];
        s += &format!(
            "\n[[link]]\nname = \"link{k}\"\njoint = \"joint{k}\"\nkind = \"revolute\"\na = 0.004\nd = 0.002\n\
             alpha = {alpha}\ntheta = 0.0\n\n[[link.objects]]\ntype = \"segment\"\nfrom = [-0.004, 0.0, 0.0]\n\
             to = [0.0, 0.0, 0.0]\ndensity = 1.0\n"
        );
    }
    s
}

#[test]
fn the_page_draws_in_headless_chromium() {
    let Some(chrome) = chromium() else {
        if std::env::var("FAULTLINE_CI").as_deref() == Ok("1") {
            panic!("FAULTLINE_CI=1 but no chromium on PATH (.ci/run installs Debian's chromium)");
        }
        println!("skipped: no chromium on PATH (apt-get install chromium, or FAULTLINE_CHROMIUM=...)");
        return;
    };
    let dir = scratch("browser");
    let root = root().canonicalize().unwrap();
    let panda = dir.join("panda.html");
    write_view(
        &[
            "--robot",
            PANDA,
            "--tip",
            "panda_hand",
            "--q",
            PANDA_Q,
            "--failure",
            "calibration:0.1",
            "--self-motion",
        ],
        &panda,
    );
    let dh = dir.join("k1207i.html");
    let solids = root.join("fixtures/robots/k1207i-solids.toml");
    write_view(
        &[
            "--robot",
            solids.to_str().unwrap(),
            "--q",
            "home",
            "--failure",
            "calibration:0.1",
            "--phi",
            "path-length",
        ],
        &dh,
    );
    // the Panda: joint 2 is its worst (the default at t = 1), so #joint=2&t=1 is compared
    // with #joint=1&t=0 (no failure shown); #loop=0.5 with the start
    let start = look(&chrome, &dir, &panda, "", "panda");
    assert_eq!(embedded(&std::fs::read_to_string(&panda).unwrap())["worst_joint"], 2);
    let still = look(&chrome, &dir, &panda, "#joint=1&t=0", "panda-joint1-t0");
    let failed = look(&chrome, &dir, &panda, "#joint=2&t=1", "panda-joint2-t1");
    let moved = changed(&still, &failed);
    assert!(moved > 500, "#joint=2&t=1 changes only {moved} pixels from #joint=1&t=0");
    let on_loop = look(&chrome, &dir, &panda, "#loop=0.5", "panda-loop");
    let moved = changed(&start, &on_loop);
    assert!(moved > 500, "#loop=0.5 changes only {moved} pixels from the start");
    let both = look(&chrome, &dir, &panda, "#joint=2&t=1&loop=0.5", "panda-joint2-loop");
    let moved = changed(&failed, &both);
    assert!(moved > 500, "#joint=2&t=1&loop=0.5 changes only {moved} pixels from #joint=2&t=1");
    // a 1000-link chain: written and drawn (a few instanced draw calls), the page's size
    // and its own load time printed
    let chain = dir.join("chain1000.toml");
    std::fs::write(&chain, thousand_link_chain(1000)).unwrap();
    let long = dir.join("chain1000.html");
    let page = write_view(
        &["--robot", chain.to_str().unwrap(), "--q", "zeros", "--failure", "calibration:0.01"],
        &long,
    );
    println!("1000-link chain: page {:.1} MB", page.len() as f64 / 1e6);
    assert!(page.len() < 20_000_000);
    look(&chrome, &dir, &long, "", "chain1000");
    // the D-H arm: its worst joint is 1, so #joint=2&t=1 differs from the default
    let start = look(&chrome, &dir, &dh, "", "k1207i");
    assert_eq!(embedded(&std::fs::read_to_string(&dh).unwrap())["worst_joint"], 1);
    let failed = look(&chrome, &dir, &dh, "#joint=2&t=1", "k1207i-joint2-t1");
    let moved = changed(&start, &failed);
    assert!(moved > 500, "k1207i: #joint=2&t=1 changes only {moved} pixels from the default");
    std::fs::remove_dir_all(&dir).ok();
}

/// An obstacle as the scene file writes it: type, the shape's field, xyz, the rotation as
/// `[x, y, z, w]`, the field's values.
type Expected<'a> = (&'a str, &'a str, [f64; 3], [f64; 4], &'a [f64]);

const CELL: &str = "fixtures/scenes/panda-cell.toml";

/// The Panda at home in the vendored cell with `calibration:0.5` (joint 2 touches the wall):
/// `view --scene` with `extra` flags, written to `out`.
fn cell_view(out: &Path, scene: bool) -> String {
    let mut args =
        vec!["--robot", PANDA, "--tip", "panda_hand", "--q", "home", "--failure", "calibration:0.5"];
    if scene {
        args.extend_from_slice(&["--scene", CELL]);
    }
    write_view(&args, out)
}

#[test]
fn the_page_embeds_the_obstacles_and_the_clearances_of_faultline_clearance() {
    let dir = scratch("cell");
    let scene = embedded(&cell_view(&dir.join("cell.html"), true));
    // the obstacles: the scene file's values (rpy as the quaternion [x, y, z, w])
    let obstacles = scene["obstacles"].as_array().unwrap();
    let names: Vec<&str> = obstacles.iter().map(|o| o["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["table", "wall", "bin", "lamp"]);
    let bin_r = nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, 0.3).coords;
    let want: [Expected; 4] = [
        ("box", "size", [0.35, 0.0, -0.025], [0.0, 0.0, 0.0, 1.0], &[1.4, 1.6, 0.04]),
        ("half-space", "normal", [-0.35, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0], &[1.0, 0.0, 0.0]),
        ("box", "size", [0.5, 0.35, 0.125], [bin_r.x, bin_r.y, bin_r.z, bin_r.w], &[0.3, 0.3, 0.25]),
        ("sphere", "radius", [0.25, -0.2, 1.05], [0.0, 0.0, 0.0, 1.0], &[0.08]),
    ];
    for (o, (kind, field, p, r, values)) in obstacles.iter().zip(want) {
        assert_eq!(o["type"], kind, "{o}");
        for a in 0..3 {
            close(&o["pose"]["p"][a], &p[a].into(), "obstacle position");
        }
        for a in 0..4 {
            close(&o["pose"]["r"][a], &r[a].into(), "obstacle rotation");
        }
        let got: Vec<Value> = match &o[field] {
            Value::Array(v) => v.clone(),
            v => vec![v.clone()],
        };
        assert_eq!(got.len(), values.len(), "{o}");
        for (g, w) in got.iter().zip(values) {
            close(g, &(*w).into(), field);
        }
    }
    assert_eq!(scene["hull"], false);
    // the clearances: `faultline clearance --json`'s for the same robot, q, failure and scene
    let cli = json(&[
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
    let joints = scene["joints"].as_array().unwrap();
    assert_eq!(joints.len(), cli["joints"].as_array().unwrap().len());
    for (j, c) in joints.iter().zip(cli["joints"].as_array().unwrap()) {
        let v = &j["clearance"];
        for key in ["start_clearance", "min_clearance", "at_fraction", "first_contact_fraction", "q_error"] {
            match (&v[key], &c[key]) {
                (Value::Null, Value::Null) => {}
                (a, b) => close(a, b, key),
            }
        }
        for key in ["contact", "link", "obstacle"] {
            assert_eq!(v[key], c[key], "joint {}: {key}", j["joint"]);
        }
    }
    // issue 31's joint: the first contact of joint 2 with the wall by link 5
    let j2 = &joints[1]["clearance"];
    assert_eq!((j2["contact"].as_bool(), j2["obstacle"].as_str()), (Some(true), Some("wall")));
    assert_eq!(j2["link_index"], 5);
    // without --scene: no obstacles, no clearance (the fields are there, empty)
    let bare = embedded(&cell_view(&dir.join("bare.html"), false));
    assert_eq!(bare["obstacles"], Value::Array(Vec::new()));
    assert!(bare["joints"].as_array().unwrap().iter().all(|j| j["clearance"].is_null()));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_cell_draws_in_headless_chromium() {
    let Some(chrome) = chromium() else {
        if std::env::var("FAULTLINE_CI").as_deref() == Ok("1") {
            panic!("FAULTLINE_CI=1 but no chromium on PATH (.ci/run installs Debian's chromium)");
        }
        println!("skipped: no chromium on PATH (apt-get install chromium, or FAULTLINE_CHROMIUM=...)");
        return;
    };
    let dir = scratch("cell-browser");
    let (cell, bare) = (dir.join("cell.html"), dir.join("bare.html"));
    cell_view(&cell, true);
    cell_view(&bare, false);
    let with = look(&chrome, &dir, &cell, "#joint=2&t=1", "panda-cell");
    let without = look(&chrome, &dir, &bare, "#joint=2&t=1", "panda-bare");
    let moved = changed(&with, &without);
    assert!(moved > 2000, "the cell changes only {moved} pixels from the page without it");
    // before the first contact (t = 0.9516) the ghost's link 5 is not tinted
    let before = look(&chrome, &dir, &cell, "#joint=2&t=0.9", "panda-cell-t09");
    assert!(changed(&with, &before) > 100);
    // cylinders, capsules and a mesh file draw too
    let (shapes, _) = shapes_view(&dir);
    look(&chrome, &dir, &shapes, "#joint=4&t=1", "panda-shapes");
    std::fs::remove_dir_all(&dir).ok();
}

/// A scene of the shapes the cell has not (cylinder, capsule, a mesh file) in `dir`, and the
/// Panda's page with it and `--hull`.
fn shapes_view(dir: &Path) -> (PathBuf, String) {
    let hand = root()
        .canonicalize()
        .unwrap()
        .join("fixtures/robots/panda/example-robot-data/robots/panda_description/meshes/collision/hand.stl");
    let scene = dir.join("shapes.toml");
    std::fs::write(
        &scene,
        format!(
            "[[obstacle]]\nname = \"post\"\nshape = \"cylinder\"\nradius = 0.05\nlength = 0.8\nxyz = [0.5, -0.4, 0.4]\n\n\
             [[obstacle]]\nname = \"rail\"\nshape = \"capsule\"\nradius = 0.03\nlength = 0.6\nxyz = [0.6, 0.0, 0.9]\nrpy = [1.5708, 0.0, 0.0]\n\n\
             [[obstacle]]\nname = \"spare hand\"\nshape = \"mesh\"\nfile = \"{}\"\nscale = 2.0\nxyz = [0.5, 0.3, 0.3]\n",
            hand.display()
        ),
    )
    .unwrap();
    let page = dir.join("shapes.html");
    let html = write_view(
        &[
            "--robot",
            PANDA,
            "--tip",
            "panda_hand",
            "--q",
            PANDA_Q,
            "--failure",
            "calibration:0.3",
            "--scene",
            scene.to_str().unwrap(),
            "--hull",
        ],
        &page,
    );
    (page, html)
}

#[test]
fn cylinders_capsules_and_mesh_obstacles_are_embedded() {
    let dir = scratch("shapes");
    let (_, html) = shapes_view(&dir);
    let scene = embedded(&html);
    assert_eq!(scene["hull"], true);
    let o = scene["obstacles"].as_array().unwrap();
    let types: Vec<&str> = o.iter().map(|o| o["type"].as_str().unwrap()).collect();
    assert_eq!(types, ["cylinder", "capsule", "mesh"]);
    close(&o[0]["radius"], &0.05.into(), "radius");
    close(&o[1]["length"], &0.6.into(), "length");
    let mesh = o[2]["mesh"].as_u64().unwrap() as usize;
    let data = &scene["meshes"][mesh];
    assert!(data["source"].as_str().unwrap().ends_with("hand.stl"), "{}", data["source"]);
    assert!(data["triangles"].as_u64().unwrap() > 0);
    assert_eq!(o[2]["scale"], serde_json::json!([2.0, 2.0, 2.0]));
    assert!(scene["joints"].as_array().unwrap().iter().all(|j| j["clearance"].is_object()));
    std::fs::remove_dir_all(&dir).ok();
}
