//! `--plot FILE.svg` of `self-motion`, `optimize` and `track`: each SVG renders (resvg) to
//! a non-blank picture whose caption carries the command's own numbers; the cost along a
//! loop (`faultline::resolve::loop_profile`, each traced point evaluated on its own) agrees
//! with the extrema the search reports; the cost history of `optimize` starts at START's
//! cost, ends at the optimum's and never goes the wrong way.

mod common;

use std::path::{Path, PathBuf};

use common::{faultline, root};
use faultline::cost::{CostSpec, MeasureSpec};
use faultline::kinematics::LoadOptions;
use faultline::measures::PhiKind;
use faultline::redundancy::TaskKind;
use faultline::{resolve, task::TaskSpec, Model};
use serde_json::Value;

const PANDA: &str = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf";
/// The README's Panda configuration: elbow bent, hand pointing down.
const Q: &str = "0,-0.785,0,-2.356,0,1.571,0.785";

fn out(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("plots");
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn run_json(args: &[&str]) -> Value {
    let o = faultline(args);
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

/// Renders an SVG with resvg: it parses, is drawn on (ink) and in colour; the PNG is left
/// beside it for a person to look at. Returns the SVG's text.
fn rendered(path: &Path) -> String {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut options = resvg::usvg::Options::default();
    options.fontdb_mut().load_system_fonts();
    let tree = resvg::usvg::Tree::from_data(&data, &options).unwrap();
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
    resvg::render(&tree, resvg::tiny_skia::Transform::default(), &mut pixmap.as_mut());
    let px = pixmap.pixels();
    let ink = px.iter().filter(|p| p.red() < 200 || p.green() < 200 || p.blue() < 200).count();
    let coloured = px
        .iter()
        .filter(|p| {
            let (r, g, b) = (p.red() as i32, p.green() as i32, p.blue() as i32);
            r.max(g).max(b) - r.min(g).min(b) > 60
        })
        .count();
    assert!(ink * 100 > px.len(), "{}: only {ink} of {} pixels drawn", path.display(), px.len());
    assert!(coloured > 300, "{}: no coloured curve ({coloured} pixels)", path.display());
    pixmap.save_png(path.with_extension("png")).unwrap();
    String::from_utf8(data).unwrap()
}

fn panda_args<'a>(cmd: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec![
        cmd,
        "--robot",
        PANDA,
        "--tip",
        "panda_hand",
        "--q",
        Q,
        "--failure",
        "free-swinging",
        "--phi",
        "path-length",
    ];
    a.extend_from_slice(extra);
    a
}

/// The bug the plot showed: the search took f at the traced (unwrapped) configurations
/// while it reported f at their 2π-equivalents inside the limits, and a free-swinging
/// joint's stops depend on which one — on the Panda's second loop the interior minimum
/// (6.52e-3) was missed and a point beside a jump (7.07e-3) reported instead. Now every
/// loop's sampled profile lies between the worst and best the search reports on it.
#[test]
fn self_motion_extrema_bound_the_cost_sampled_along_each_unwrapped_loop() {
    let path = root().join(PANDA);
    let model =
        Model::load(&path, &LoadOptions { tip: Some("panda_hand".into()), ..Default::default() }).unwrap();
    let spec = MeasureSpec { phi: PhiKind::PathLength, ..MeasureSpec::new("free-swinging") };
    let q: Vec<f64> = Q.split(',').map(|v| v.parse().unwrap()).collect();
    let cost = CostSpec { measure: spec, joint: None }.build(&model).unwrap();
    let task = TaskSpec::at_start(TaskKind::Pose).task(model.chain(), &q).unwrap();
    let found = resolve::self_motion(model.chain(), &task, &cost, &q, true).unwrap();
    assert!(found.extrema.loops.len() >= 2, "the Panda's pose has two loops here");
    for (i, a) in found.extrema.loops.iter().enumerate() {
        let profile = resolve::loop_profile(model.chain(), &cost, a).unwrap();
        assert_eq!(profile.len(), a.trace.points.len() + usize::from(a.trace.closed));
        let feasible: Vec<f64> = profile.iter().filter(|p| p.feasible).map(|p| p.cost).collect();
        if feasible.is_empty() {
            continue;
        }
        let candidates: Vec<f64> =
            a.local_minima.iter().chain(&a.local_maxima).chain(&a.arc_ends).map(|p| p.value).collect();
        let lo = candidates.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = candidates.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (smin, smax) =
            feasible.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &c| (l.min(c), h.max(c)));
        let tol = 1e-9 * smax.abs();
        assert!(lo <= smin + tol, "loop {i}: the search's lowest {lo:e} is above a sampled {smin:e}");
        assert!(hi >= smax - tol, "loop {i}: the search's highest {hi:e} is below a sampled {smax:e}");
        // and every reported extremum is a value the cost takes near the loop (not a stray number)
        assert!(lo >= smin * 0.9 && hi <= smax * 1.1, "loop {i}: [{lo:e}, {hi:e}] vs [{smin:e}, {smax:e}]");
    }
}

#[test]
fn self_motion_plot_shows_every_loop_with_the_reported_extrema() {
    let svg = out("self-motion-panda.svg");
    let svg_arg = svg.display().to_string();
    let r = run_json(&panda_args("self-motion", &["--all-loops", "--json", "--plot", &svg_arg]));
    let text = rendered(&svg);
    let worst = r["worst"]["cost"].as_f64().unwrap();
    let best = r["best"]["cost"].as_f64().unwrap();
    for (what, v) in [("worst", worst), ("best", best)] {
        assert!(text.contains(&format!("{what} {v:.6e}")), "the caption names the {what} {v:e}");
    }
    let loops = r["loops"].as_array().unwrap().len();
    assert!(loops >= 2);
    for i in 0..loops {
        assert!(text.contains(&format!("loop {i}")), "the legend names loop {i}");
    }
    assert!(text.contains("(rad"), "the x axis has its unit");
}

#[test]
fn optimize_history_runs_from_the_start_cost_to_the_optimum_and_is_plotted() {
    for direction in ["--best", "--worst"] {
        let svg = out(&format!("optimize-panda{direction}.svg"));
        let svg_arg = svg.display().to_string();
        let r = run_json(&panda_args("optimize", &[direction, "--json", "--plot", &svg_arg]));
        let h: Vec<f64> = r["history"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        let iterations = r["iterations"].as_u64().unwrap() as usize;
        // one value per accepted iteration after START's (a stalled last iteration took no step)
        let stalled = usize::from(r["stop"] == "stalled");
        assert_eq!(h.len(), iterations + 1 - stalled, "{direction}: {}", r["stop"]);
        assert_eq!(h[0], r["start_cost"].as_f64().unwrap());
        assert_eq!(*h.last().unwrap(), r["cost"].as_f64().unwrap());
        let sign = if direction == "--best" { 1.0 } else { -1.0 };
        for w in h.windows(2) {
            assert!(sign * (w[1] - w[0]) <= 0.0, "{direction}: an accepted step went the wrong way: {w:?}");
        }
        assert!(sign * (h[h.len() - 1] - h[0]) < 0.0, "{direction}: the optimum improves on START");
        let text = rendered(&svg);
        assert!(text.contains(&format!("{:.6e} at START", h[0])), "the caption carries the start cost");
    }
}

#[test]
fn track_plot_has_the_cost_and_the_task_error_panels() {
    let csv = out("planar-path.csv");
    let mut s = String::from("t,x,y,z\n");
    for k in 0..11 {
        let t = k as f64 / 10.0;
        s += &format!("{t},{},{},0\n", 0.61 + 0.1 * t, -1.92 + 0.05 * t);
    }
    std::fs::write(&csv, s).unwrap();
    let svg = out("track-planar.svg");
    let (csv_arg, svg_arg) = (csv.display().to_string(), svg.display().to_string());
    let r = run_json(&[
        "track",
        "--robot",
        "fixtures/robots/planar3.toml",
        "--q",
        "home",
        "--task",
        "plane",
        "--failure",
        "free-swinging",
        "--path",
        &csv_arg,
        "--json",
        "--plot",
        &svg_arg,
    ]);
    assert_eq!(r["samples"].as_array().unwrap().len(), 11);
    let text = rendered(&svg);
    assert!(text.contains("11 poses reached") && text.contains("task error") && text.contains("t (s)"));
}

#[test]
fn a_plot_into_a_missing_folder_is_a_typed_error_naming_it() {
    let o = faultline(&panda_args("optimize", &["--best", "--plot", "/no/such/folder/plot.svg"]));
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("/no/such/folder/plot.svg") && !err.contains("panicked"), "{err}");
}
