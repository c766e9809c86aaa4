//! The paper's four examples (crates/examples/examples/sec*.rs) run in `--quick` mode, their
//! `name = value` lines checked against facts an independent oracle gives rather than
//! against recorded outputs: a global extremum over every self-motion loop is at least as
//! extreme as gradient projection's local one from a start on one of those loops; the
//! printed ratios are worst/best; o_1 and o_7 stay constant along the self-motion (Sec.
//! VI-A); the 12-link o_6 minimum sits on the closed form (38) and leaves a two-dimensional
//! null space of [J; H_6] (Sec. VII); the planar worst/best ratio exceeds 5 (Sec. V).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

const EXAMPLES: [&str; 4] = ["sec5_planar", "sec6a_calibration", "sec6b_free_swinging", "sec7_link12"];

/// The examples' sources.
fn example_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples")
}

/// Runs example `name` with `--quick` and returns its `name = value` lines.
///
/// `cargo test` (unfiltered, as CI runs it) builds every example next to the test binaries
/// (`target/<profile>/examples/`) with the workspace's features, so that binary is run
/// when it exists and is newer than its source. Otherwise (`cargo test --test
/// paper_examples` does not build examples) the test asks cargo itself (`$CARGO`) to build
/// and run it; that build resolves features for this package alone and may rebuild part of
/// the dependency tree. (A library change since the last unfiltered `cargo test` is not
/// seen by a filtered run: run `cargo test` once.)
fn run(name: &str) -> BTreeMap<String, String> {
    // target/<dir>/faultline: <dir> is "debug" for the dev and test profiles, "release"
    // for release (and `cargo test --release`), else the custom profile's name.
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_faultline"));
    let built = exe.parent().map(|d| d.join("examples").join(name));
    let source = example_dir().join(format!("{name}.rs"));
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let fresh = built.as_deref().and_then(modified).zip(modified(&source)).is_some_and(|(b, s)| b >= s);
    let out = match built.filter(|_| fresh) {
        Some(binary) => Command::new(binary).arg("--quick").current_dir(env!("CARGO_MANIFEST_DIR")).output(),
        None => {
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            let dir = exe.parent().and_then(Path::file_name).and_then(|s| s.to_str()).unwrap_or("debug");
            let profile = if dir == "debug" { "test" } else { dir };
            Command::new(cargo)
                .args(["run", "--quiet", "-p", "faultline-examples", "--profile", profile, "--example", name])
                .args(["--", "--quick"])
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .output()
        }
    }
    .expect("the example runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{name} failed: {}\n{stdout}", String::from_utf8_lossy(&out.stderr));
    stdout
        .lines()
        .filter_map(|l| l.split_once(" = "))
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .collect()
}

/// The value of `key` as a number.
fn num(v: &BTreeMap<String, String>, key: &str) -> f64 {
    let s = v.get(key).unwrap_or_else(|| panic!("no `{key} = ...` line in {v:?}"));
    s.parse().unwrap_or_else(|_| panic!("{key} = {s} is not a number"))
}

/// a ≤ b up to `rel` relative to the larger magnitude.
fn at_most(a: f64, b: f64, rel: f64) -> bool {
    a <= b + rel * a.abs().max(b.abs())
}

/// The global-vs-local and ratio facts for one cost (keys `{p}worst`, `{p}gp_worst`, …).
fn extrema_facts(v: &BTreeMap<String, String>, p: &str) {
    let (worst, best) = (num(v, &format!("{p}worst")), num(v, &format!("{p}best")));
    let (gw, gb) = (num(v, &format!("{p}gp_worst")), num(v, &format!("{p}gp_best")));
    assert!(best > 0.0 && best <= worst, "{p}: best {best}, worst {worst}");
    assert!(at_most(best, gb, 1e-9), "{p}: global best {best} above gradient projection's {gb}");
    assert!(at_most(gw, worst, 1e-9), "{p}: global worst {worst} below gradient projection's {gw}");
    let ratio = num(v, &format!("{p}ratio"));
    assert!((ratio - worst / best).abs() <= 1e-12 * ratio, "{p}: ratio {ratio} ≠ {worst}/{best}");
}

#[test]
fn sec5_planar_worst_best_ratio_above_five() {
    let v = run("sec5_planar");
    extrema_facts(&v, "");
    let start = num(&v, "start");
    assert!(at_most(num(&v, "gp_best"), start, 1e-12) && at_most(start, num(&v, "gp_worst"), 1e-12));
    // "From the worst-case to the best-case configuration, the value of f_δ is improved by
    // more than a factor of five"; "the existence of multiple local minima".
    assert!(num(&v, "ratio") > 5.0, "{v:?}");
    assert!(num(&v, "local_minima") >= 2.0, "{v:?}");
}

#[test]
fn sec6a_calibration_extrema_and_constant_o1_o7() {
    let v = run("sec6a_calibration");
    assert!(num(&v, "loops") >= 1.0);
    for j in 2..=5 {
        extrema_facts(&v, &format!("o{j}_"));
    }
    // o_1 and o_n of an object in the last frame do not change once the hand is fixed.
    for j in [1, 7] {
        assert!(num(&v, &format!("o{j}")) > 0.0);
        let var = num(&v, &format!("o{j}_variation"));
        assert!((0.0..1e-9).contains(&var), "o_{j} varies by {var} relative along the loops");
    }
}

#[test]
fn sec6b_free_swinging_extrema() {
    let v = run("sec6b_free_swinging");
    extrema_facts(&v, "");
    let start = num(&v, "start");
    assert!(at_most(num(&v, "gp_best"), start, 1e-12) && at_most(start, num(&v, "gp_worst"), 1e-12));
    for (cube, delta) in [("worst_cube_translation", "worst"), ("best_cube_translation", "best")] {
        assert!((num(&v, cube).powi(2) - num(&v, delta)).abs() <= 1e-12 * num(&v, delta));
    }
}

#[test]
fn sec7_link12_reaches_closed_form_with_two_free_directions() {
    let v = run("sec7_link12");
    let (o6, bound) = (num(&v, "o6_min"), num(&v, "closed_form"));
    assert!(bound > 0.0);
    // (38) bounds o_6 below over every axis placement: no configuration goes under it.
    assert!(o6 >= bound * (1.0 - 1e-9), "o_6 {o6} below the closed form {bound}");
    // Gradient projection with the reduced-Newton polish lands on it (2e-13 relative in
    // --quick mode, one IK start).
    assert!((o6 - bound) / bound < 1e-9, "o_6 {o6} not at the closed form {bound}");
    assert!((num(&v, "relative_gap") - (o6 - bound) / bound).abs() < 1e-12);
    assert!(num(&v, "task_error") < 1e-9);
    assert_eq!(num(&v, "nullity"), 2.0, "{v:?}");
}

/// The examples are worked examples of the library API: no CLI module, no crate-internal path.
#[test]
fn examples_use_only_the_library_crates() {
    for name in EXAMPLES {
        let path = example_dir().join(format!("{name}.rs"));
        let src = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for banned in ["mod cli", "faultline_examples", "src/cli", "#[path", "include!"] {
            assert!(!src.contains(banned), "{name}.rs contains `{banned}`");
        }
        assert!(src.contains("fn main() -> Result<(), Box<dyn Error>>"), "{name}.rs: main returns a Result");
        assert!(!src.contains(".unwrap()"), "{name}.rs unwraps");
        assert!(src.lines().count() <= 160, "{name}.rs has {} lines", src.lines().count());
    }
    let mut found: Vec<String> = std::fs::read_dir(example_dir())
        .expect("examples/ is readable")
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|f| f.strip_suffix(".rs").map(String::from))
        .collect();
    found.sort();
    assert_eq!(found, EXAMPLES, "every example is run by a test here");
}
