//! Replays the fuzz corpora and regressions (`fuzz/corpus/<target>/`, `fuzz/regressions/<target>/`,
//! `fuzz/seeds/<target>/`) through the fuzz targets' own bodies (the crate
//! `faultline-fuzz-targets`, which the cargo-fuzz crate calls too), so that `cargo test --workspace` checks every saved input without
//! libFuzzer or nightly: no input may panic (errors are fine). See fuzz/README.md.

use std::path::{Path, PathBuf};

use faultline_fuzz_targets as targets;

/// The fuzz crate's folder.
fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz")
}

/// Every file under `dir/<target>/` (none if the folder does not exist), sorted.
fn inputs(dir: &str, target: &str) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(fuzz_dir().join(dir).join(target)) else { return Vec::new() };
    let mut files: Vec<PathBuf> =
        entries.map(|e| e.expect("readable corpus folder").path()).filter(|p| p.is_file()).collect();
    files.sort();
    files
}

/// Regression inputs (`fuzz/regressions/<target>/<file>`) that still panic, waiting for
/// their fix: skipped here (with a note on stderr) so that the other inputs keep being
/// checked. Remove an entry together with its fix; the file stays as the regression test.
const KNOWN_OPEN: &[(&str, &str)] = &[
    // (empty: the xmlns:xmlns panic in urdf-rs/RustyXML is caught since issue 11)
];

/// Runs `target`'s body on every saved input of it; a panic fails the test naming the file.
fn replay(name: &str) {
    let (_, body) = targets::TARGETS.iter().find(|(n, _)| *n == name).expect("a fuzz target of this name");
    let mut count = 0;
    for dir in ["regressions", "seeds", "corpus"] {
        for file in inputs(dir, name) {
            let file_name = file.file_name().and_then(|f| f.to_str()).unwrap_or("");
            if dir == "regressions" && KNOWN_OPEN.contains(&(name, file_name)) {
                eprintln!("skipped, known to panic until fixed: {}", file.display());
                continue;
            }
            let data = std::fs::read(&file).expect("readable corpus file");
            if std::panic::catch_unwind(|| body(&data)).is_err() {
                panic!("fuzz target {name} panics on {}", file.display());
            }
            count += 1;
        }
    }
    assert!(count > 0, "no saved inputs for fuzz target {name} under {}", fuzz_dir().display());
}

#[test]
fn every_target_has_a_test_here() {
    let names: Vec<&str> = targets::TARGETS.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        [
            "dh_toml",
            "urdf",
            "mjcf",
            "stl",
            "obj",
            "dae",
            "failure_spec",
            "configuration",
            "measure",
            "scene_toml"
        ]
    );
}

#[test]
fn dh_toml_corpus_does_not_panic() {
    replay("dh_toml");
}

#[test]
fn urdf_corpus_does_not_panic() {
    replay("urdf");
}

#[test]
fn mjcf_corpus_does_not_panic() {
    replay("mjcf");
}

#[test]
fn stl_corpus_does_not_panic() {
    replay("stl");
}

#[test]
fn obj_corpus_does_not_panic() {
    replay("obj");
}

#[test]
fn dae_corpus_does_not_panic() {
    replay("dae");
}

#[test]
fn failure_spec_corpus_does_not_panic() {
    replay("failure_spec");
}

#[test]
fn configuration_corpus_does_not_panic() {
    replay("configuration");
}

#[test]
fn measure_corpus_does_not_panic() {
    replay("measure");
}

#[test]
fn scene_toml_corpus_does_not_panic() {
    replay("scene_toml");
}
