//! `faultline paper`: the JSON contract of issue 10, the paper's facts checked against
//! independent oracles (a brute-force scan of the planar arm's self-motion by closed-form
//! IK, forward kinematics of the reported configurations, the closed form (38), gravity's
//! projection argument for joint 1), and every figure parsed and rendered by resvg.

mod common;

use std::path::PathBuf;
use std::sync::OnceLock;

use common::{faultline, keys, root};
use faultline_failures::FreeSwinging;
use faultline_kinematics::{Frames, LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_redundancy::{CostMeasure, FailureCost};
use nalgebra::{Matrix3, Vector3};
use serde_json::Value;

/// The figures directory of the shared run (under the target dir, out of git).
fn out_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("paper")
}

/// One `faultline paper --json` run shared by every test.
fn report() -> &'static Value {
    static REPORT: OnceLock<Value> = OnceLock::new();
    REPORT.get_or_init(|| {
        let out = out_dir();
        let o = faultline(&["paper", "--json", "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice(&o.stdout).unwrap()
    })
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn vecf(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(f).collect()
}

fn has(v: &Value, wanted: &[&str]) {
    let k = keys(v);
    for w in wanted {
        assert!(k.contains(w), "missing {w} in {k:?}");
    }
}

fn robot(name: &str) -> Robot {
    Robot::load(&root().join("fixtures/robots").join(name), &LoadOptions::default()).unwrap()
}

#[test]
fn json_has_every_field_of_the_contract() {
    let r = report();
    has(r, &["planar", "k1207i_calibration", "k1207i_free_swinging", "link12", "figures"]);
    let p = &r["planar"];
    has(p, &["end_point", "worst", "best", "ratio", "local_minima", "local_maxima", "gradient_projection"]);
    for e in ["worst", "best"] {
        has(&p[e], &["q", "cost"]);
        has(&p["gradient_projection"][e], &["start_q", "q", "cost"]);
    }
    for m in p["local_minima"].as_array().unwrap().iter().chain(p["local_maxima"].as_array().unwrap()) {
        has(m, &["q", "cost"]);
    }
    let c = &r["k1207i_calibration"];
    has(c, &["joint_error", "layout", "joints", "constant"]);
    has(&c["constant"], &["o1_relative_variation", "o7_relative_variation"]);
    let joints: Vec<u64> =
        c["joints"].as_array().unwrap().iter().map(|j| j["joint"].as_u64().unwrap()).collect();
    assert_eq!(joints, vec![2, 3, 4, 5]);
    for j in c["joints"].as_array().unwrap() {
        has(j, &["joint", "worst", "best", "ratio", "gradient_projection"]);
        has(&j["gradient_projection"], &["worst", "best", "ratio"]);
    }
    let s = &r["k1207i_free_swinging"];
    has(s, &["gravity", "solids", "worst", "best", "ratio"]);
    let l = &r["link12"];
    has(l, &["joint_error", "o6_min", "closed_form", "nullity", "line", "configurations"]);
    has(&l["line"], &["point", "direction"]);
    assert_eq!(l["configurations"].as_array().unwrap().len(), 3);
}

/// Sec. V against a brute-force scan: for q_1 on a fine grid, both elbow solutions of the
/// remaining two links in closed form, f evaluated at each. The reported global worst and
/// best bracket the scan; ratio > 5 as the paper says.
#[test]
fn planar_global_extrema_match_a_brute_force_scan() {
    let p = &report()["planar"];
    let (worst, best) = (f(&p["worst"]["cost"]), f(&p["best"]["cost"]));
    assert!((f(&p["ratio"]) - worst / best).abs() < 1e-12 * worst / best);
    assert!(worst / best > 5.0, "the paper: improved by more than a factor of five");
    let r = robot("planar3.toml");
    let chain = &r.chain;
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let cost = FailureCost::sum(
        Box::new(FreeSwinging::from_robot(&r).unwrap()),
        PhiKind::Euclidean,
        moments,
        CostMeasure::AllLinks,
    )
    .unwrap();
    let (x, y) = (0.61, -1.92);
    let (mut hi, mut lo, mut samples) = (f64::NEG_INFINITY, f64::INFINITY, 0);
    let grid = 20_000;
    for k in 0..grid {
        let q1 = -std::f64::consts::PI + std::f64::consts::TAU * k as f64 / grid as f64;
        // Links 2 and 3 (unit length) must reach the end point from o_1.
        let (dx, dy) = (x - q1.cos(), y - q1.sin());
        let d2 = dx * dx + dy * dy;
        let c3 = (d2 - 2.0) / 2.0;
        if c3.abs() > 1.0 {
            continue;
        }
        for s3 in [(1.0 - c3 * c3).sqrt(), -(1.0 - c3 * c3).sqrt()] {
            let q3 = s3.atan2(c3);
            let q12 = dy.atan2(dx) - s3.atan2(1.0 + c3);
            let q = [q1, q12 - q1, q3];
            let fr = Frames::at(chain, &q).unwrap();
            let t = fr.tool_pose().translation.vector;
            assert!((t.x - x).abs() < 1e-9 && (t.y - y).abs() < 1e-9, "closed-form IK missed: {t}");
            let v = cost.checked_value(&fr).unwrap();
            hi = hi.max(v);
            lo = lo.min(v);
            samples += 1;
        }
    }
    assert!(samples > grid / 2, "the end point is reachable over a wide q_1 range ({samples} samples)");
    assert!(worst >= hi * (1.0 - 1e-12), "scan found {hi} above the reported worst {worst}");
    assert!(best <= lo * (1.0 + 1e-12), "scan found {lo} below the reported best {best}");
    assert!((worst - hi) / worst < 1e-5 && (lo - best) / best < 1e-5, "scan {lo}..{hi} vs {best}..{worst}");
    // Gradient projection finds local extrema: never beyond the global ones.
    let gp = &p["gradient_projection"];
    assert!(f(&gp["worst"]["cost"]) <= worst * (1.0 + 1e-12));
    assert!(f(&gp["best"]["cost"]) >= best * (1.0 - 1e-12));
    assert_eq!(
        vecf(&gp["worst"]["start_q"]),
        vecf(&gp["best"]["start_q"]),
        "both start from one configuration"
    );
}

#[test]
fn k1207i_calibration_global_bounds_gradient_projection_and_o1_o7_are_constant() {
    let c = &report()["k1207i_calibration"];
    assert_eq!(f(&c["joint_error"]), 0.1);
    for j in c["joints"].as_array().unwrap() {
        let (w, b) = (f(&j["worst"]["cost"]), f(&j["best"]["cost"]));
        assert!((f(&j["ratio"]) - w / b).abs() < 1e-9 * w / b);
        let gp = &j["gradient_projection"];
        assert!(
            f(&gp["worst"]["cost"]) <= w * (1.0 + 1e-9),
            "joint {}: GP worst above the global",
            j["joint"]
        );
        assert!(f(&gp["best"]["cost"]) >= b * (1.0 - 1e-9), "joint {}: GP best below the global", j["joint"]);
        assert!(w / b > 1.0);
    }
    assert!(f(&c["constant"]["o1_relative_variation"]) < 1e-9);
    assert!(f(&c["constant"]["o7_relative_variation"]) < 1e-9);
    // Every reported configuration holds the hand at pose (37), inside the limits (FK).
    let r = robot("k1207i.toml");
    let rows = [[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]];
    for j in c["joints"].as_array().unwrap() {
        for e in ["worst", "best"] {
            let q = vecf(&j[e]["q"]);
            assert!(r.chain.within_limits(&q));
            let t = *Frames::at(&r.chain, &q).unwrap().tool_pose();
            let p = t.translation.vector;
            assert!((p - Vector3::new(-0.25, -0.60, 0.0)).norm() < 1e-8, "{p}");
            let m = t.rotation.to_rotation_matrix().into_inner();
            assert!((m - Matrix3::from_fn(|a, b| rows[a][b])).norm() < 1e-8);
        }
    }
    let layouts = c["layouts"].as_array().unwrap();
    assert!(layouts.len() >= 4, "other L layouts are tried");
    assert_eq!(
        vecf(&layouts[0]["ratios"]),
        c["joints"].as_array().unwrap().iter().map(|j| f(&j["ratio"])).collect::<Vec<_>>()
    );
}

/// Joint 1 feels only gravity's component across z_0: gravity along −z_0 leaves it neutral
/// (δ̂_1 = 0 everywhere), and a tilted mounting with the same horizontal direction gives the
/// same δ̂_1 as the headline one at the reported worst configuration.
#[test]
fn k1207i_free_swinging_depends_on_gravity_across_joint_one_only() {
    let s = &report()["k1207i_free_swinging"];
    let (w, b) = (f(&s["worst"]["cost"]), f(&s["best"]["cost"]));
    assert!(w > b && b >= 0.0);
    assert!(f(&s["gradient_projection"]["worst"]["cost"]) <= w * (1.0 + 1e-9));
    assert!(f(&s["gradient_projection"]["best"]["cost"]) >= b * (1.0 - 1e-9));
    let mountings = s["mountings"].as_array().unwrap();
    let down = mountings.iter().find(|m| m["azimuth_deg"].is_null()).unwrap();
    assert_eq!(f(&down["worst"]), 0.0, "gravity along -z_0: joint 1 is neutral");
    let zero = mountings.iter().find(|m| m["azimuth_deg"].as_f64() == Some(0.0)).unwrap();
    assert!((f(&zero["worst"]) - w).abs() <= 1e-12 * w, "azimuth 0 is the headline mounting");
    let r = robot("k1207i-solids.toml");
    let chain = &r.chain;
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let g = Vector3::from_iterator(vecf(&s["gravity"]));
    let tilted = Vector3::new(g.x, g.y, -9.81) * 0.7;
    let value = |gravity: Vector3<f64>| {
        let model = FreeSwinging::from_chain(chain, gravity).unwrap().only(0).unwrap();
        let c = FailureCost::single(
            Box::new(model),
            PhiKind::PathLength,
            moments.clone(),
            CostMeasure::AllLinks,
            0,
        )
        .unwrap();
        c.checked_value(&Frames::at(chain, &vecf(&s["worst"]["q"])).unwrap()).unwrap()
    };
    let (straight, tilt) = (value(g), value(tilted));
    assert!((straight - w).abs() <= 1e-9 * w, "{straight} vs reported {w}");
    assert!((tilt - straight).abs() <= 1e-9 * straight, "tilted {tilt} vs {straight}");
}

/// Sec. VII: o_6 at the closed form (38), nullity 2, and each of the three configurations
/// holds pose (39) (FK) with joint 6's axis on the reported line.
#[test]
fn link12_minimum_is_the_closed_form_and_the_three_configurations_share_it() {
    let l = &report()["link12"];
    let (o6, closed) = (f(&l["o6_min"]), f(&l["closed_form"]));
    assert!(o6 >= closed * (1.0 - 1e-9) && (o6 - closed) / closed < 1e-9, "{o6} vs {closed}");
    assert_eq!(l["nullity"].as_u64(), Some(2));
    let r = robot("link12.toml");
    let point = Vector3::from_iterator(vecf(&l["line"]["point"]));
    let dir = Vector3::from_iterator(vecf(&l["line"]["direction"]));
    assert!((dir.norm() - 1.0).abs() < 1e-12);
    let mut along = Vec::new();
    for q in l["configurations"].as_array().unwrap() {
        let fr = Frames::at(&r.chain, &vecf(q)).unwrap();
        let p = fr.tool_pose().translation.vector;
        assert!((p - Vector3::new(-1.10, -0.60, 0.40)).norm() < 1e-8, "{p}");
        let ax = &fr.axes()[5];
        let z = ax.direction.into_inner();
        assert!(1.0 - z.dot(&dir).abs() < 1e-8, "joint 6 axis not along the line");
        assert!((ax.point.coords - point).cross(&dir).norm() < 1e-6, "joint 6 axis off the line");
        along.push((ax.point.coords - point).dot(&dir));
    }
    assert!(along[0] < along[1] && along[1] < along[2], "joint 6 slides along the line: {along:?}");
    // Regression: with the polish capped at 20 steps, one rounding path (the outboard shift
    // rewritten, 58530c6) ended at `max-iterations` with the axis 4.9e-8 m off the line.
    assert_eq!(l["stop"], "converged");
    for e in l["axis_errors"].as_array().unwrap() {
        let (distance, angle) = (f(&e[0]), f(&e[1]));
        assert!(distance < 1e-10 && angle.abs() < 1e-12, "axis error {e}");
    }
    for v in vecf(&l["configuration_o6"]) {
        assert!((v - closed).abs() / closed < 1e-8, "{v} vs {closed}");
    }
}

/// Every figure is well-formed SVG that resvg renders to a picture with the project's
/// colours in it (not blank); the PNGs are left beside the SVGs for a human to look at.
#[test]
fn every_figure_parses_and_renders_to_a_non_blank_png() {
    let r = report();
    let figures: Vec<PathBuf> =
        r["figures"].as_array().unwrap().iter().map(|p| PathBuf::from(p.as_str().unwrap())).collect();
    assert!(figures.len() >= 6, "{figures:?}");
    let mut options = resvg::usvg::Options::default();
    options.fontdb_mut().load_system_fonts();
    options.fontdb_mut().set_sans_serif_family("DejaVu Sans");
    for path in &figures {
        let data = std::fs::read(path).unwrap();
        let tree = resvg::usvg::Tree::from_data(&data, &options)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let size = tree.size().to_int_size();
        assert!(size.width() >= 600 && size.height() >= 400, "{}: {size:?}", path.display());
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
        assert!(coloured > 500, "{}: no coloured drawing ({coloured} pixels)", path.display());
        pixmap.save_png(path.with_extension("png")).unwrap();
        let text = String::from_utf8(data).unwrap();
        assert!(
            text.contains("(m") || text.contains("(rad)") || text.contains("(deg)"),
            "{}: no axis unit",
            path.display()
        );
    }
}

/// One 3-D view per example, each embedding its example's robot; the planar arm's view at
/// its global worst holds the δ̂_i whose sum is that worst cost (f = Σ δ̂_i, Sec. V).
#[test]
fn every_example_has_a_view_embedding_its_numbers() {
    let r = report();
    let views: Vec<PathBuf> =
        r["views"].as_array().unwrap().iter().map(|p| PathBuf::from(p.as_str().unwrap())).collect();
    assert_eq!(views.len(), 4, "{views:?}");
    let open = r#"<script type="application/json" id="faultline-scene">"#;
    for (path, robot) in views.iter().zip(["planar3", "k1207i", "k1207i-solids", "link12"]) {
        let html = std::fs::read_to_string(path).unwrap();
        let start = html.find(open).unwrap() + open.len();
        let scene: Value =
            serde_json::from_str(&html[start..start + html[start..].find("</script>").unwrap()]).unwrap();
        assert_eq!(scene["robot"], robot, "{}", path.display());
        if robot == "planar3" {
            let sum: f64 = scene["joints"].as_array().unwrap().iter().map(|j| f(&j["measure"])).sum();
            let worst = f(&r["planar"]["worst"]["cost"]);
            assert!((sum - worst).abs() <= 1e-12 * worst, "Σ δ̂_i {sum} vs the worst cost {worst}");
            assert!(!scene["self_motion"]["loops"].as_array().unwrap().is_empty());
        }
    }
}

#[test]
fn only_runs_one_example_and_a_bad_out_dir_is_one_line_error() {
    let out = out_dir().join("only");
    let o = faultline(&["paper", "--json", "--only", "planar", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(keys(&v), vec!["figures", "planar", "seconds", "views"]);
    let file = out_dir().join("not-a-dir");
    std::fs::create_dir_all(out_dir()).unwrap();
    std::fs::write(&file, "x").unwrap();
    let o = faultline(&["paper", "--only", "link12", "--out", file.to_str().unwrap()]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("not-a-dir"), "{err}");
}
