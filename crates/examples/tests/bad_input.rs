//! The bad-input corpus `tests/bad-input/` (issue 11): every case of `cases.json` run through
//! the CLI must exit 1, print nothing on stdout and exactly one line `error: …` on stderr
//! that names the file or value (each listed substring) and carries no panic text; every
//! file of the corpus is used by some case.

mod common;

use std::collections::BTreeSet;

use common::{faultline, root};
use serde_json::Value;

#[test]
fn every_bad_input_is_one_line_exit_1_and_names_what_is_wrong() {
    let dir = root().join("tests/bad-input");
    let manifest: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("cases.json")).unwrap()).unwrap();
    let cases = manifest["cases"].as_array().unwrap();
    assert!(cases.len() >= 30, "{} cases", cases.len());
    let shown = dir.display().to_string();
    let mut used = BTreeSet::new();
    let mut failures = Vec::new();
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let args: Vec<String> = case["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap().replace("{dir}", &shown).replace("{long}", &"x".repeat(6000)))
            .collect();
        for a in &args {
            if let Some(file) = a.strip_prefix(&format!("{shown}/")) {
                used.insert(file.to_string());
            }
        }
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = faultline(&argv);
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        let mut problems = Vec::new();
        if out.status.code() != Some(1) {
            problems.push(format!("exit {:?}", out.status.code()));
        }
        if !out.stdout.is_empty() {
            problems.push(format!("stdout: {}", String::from_utf8_lossy(&out.stdout)));
        }
        if err.trim_end().lines().count() != 1 || !err.starts_with("error: ") {
            problems.push("not one `error:` line".into());
        }
        if err.trim_end().chars().count() > "error: ".len() + 1000 {
            problems.push(format!("{} characters (the cap is 1000)", err.trim_end().chars().count()));
        }
        if err.contains("panicked") || err.contains(".cargo/registry") {
            problems.push("panic text".into());
        }
        for want in case["stderr"].as_array().unwrap() {
            let want = want.as_str().unwrap();
            if !err.contains(want) {
                problems.push(format!("missing '{want}'"));
            }
        }
        if !problems.is_empty() {
            failures.push(format!("{name}: {} — stderr: {}", problems.join(", "), err.trim_end()));
        }
    }
    assert!(failures.is_empty(), "{} of {} cases:\n{}", failures.len(), cases.len(), failures.join("\n"));
    // Mesh files are used through the robot files that name them.
    for entry in std::fs::read_dir(&dir).unwrap() {
        let file = entry.unwrap().file_name().to_string_lossy().to_string();
        let named_by_a_robot = [
            "open.stl",
            "truncated.stl",
            "huge-count.stl",
            "box.ply",
            "collada-bad-index.dae",
            "collada-bad-source.dae",
        ]
        .contains(&file.as_str());
        assert!(
            file == "cases.json" || used.contains(&file) || named_by_a_robot,
            "{file} is used by no case"
        );
    }
}
