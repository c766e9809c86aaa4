//! docs/guide.md runs as written: every line of its ```sh blocks that starts with
//! `faultline ` is run with this build's binary from the repository root, and must exit 0
//! and print something. (The guide's Rust blocks are doctests of the `faultline` crate.)

use std::path::{Path, PathBuf};
use std::process::Command;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().unwrap()
}

/// The `faultline …` command lines of the guide's ```sh blocks, in order (a line ending
/// in `\` continues on the next).
fn guide_commands(text: &str) -> Vec<String> {
    let mut commands = Vec::new();
    let mut in_sh = false;
    let mut pending = String::new();
    for line in text.lines() {
        let trimmed = line.trim();
        if let Some(info) = trimmed.strip_prefix("```") {
            in_sh = !in_sh && (info == "sh" || info == "bash" || info == "shell");
            continue;
        }
        if !in_sh {
            continue;
        }
        if !pending.is_empty() {
            pending.push(' ');
            pending.push_str(trimmed.trim_end_matches('\\').trim());
            if !trimmed.ends_with('\\') {
                commands.push(std::mem::take(&mut pending));
            }
        } else if trimmed.starts_with("faultline ") {
            if trimmed.ends_with('\\') {
                pending = trimmed.trim_end_matches('\\').trim().to_string();
            } else {
                commands.push(trimmed.to_string());
            }
        }
    }
    assert!(pending.is_empty(), "the guide's last command continues past its block");
    commands
}

#[test]
fn every_guide_command_runs() {
    let root = repo_root();
    let text = std::fs::read_to_string(root.join("docs/guide.md")).unwrap();
    let commands = guide_commands(&text);
    assert!(commands.len() >= 10, "only {} commands found in docs/guide.md", commands.len());
    for command in &commands {
        // the commands are plain words: no quoting, variables or pipes to interpret
        assert!(
            !command.contains(['\'', '"', '$', '|', '>', '<', '`', ';', '&']),
            "not a plain command: {command}"
        );
        let words: Vec<&str> = command.split_whitespace().collect();
        let start = std::time::Instant::now();
        let output = Command::new(env!("CARGO_BIN_EXE_faultline"))
            .args(&words[1..])
            .current_dir(&root)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&output.stdout);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.success(), "{command}\nexited with {}\nstderr: {stderr}", output.status);
        assert!(!stdout.trim().is_empty(), "{command}\nprinted nothing on stdout\nstderr: {stderr}");
        eprintln!("{:6.2} s  {command}", start.elapsed().as_secs_f64());
    }
}

#[test]
fn the_extractor_reads_blocks_and_continuations() {
    let text = "x\n```sh\nfaultline a \\\n  --b c\nls\nfaultline d\n```\nfaultline not-in-a-block\n```rust\nfaultline e\n```\n";
    assert_eq!(guide_commands(text), ["faultline a --b c", "faultline d"]);
}
