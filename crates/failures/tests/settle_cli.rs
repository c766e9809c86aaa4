//! `faultline settle` (crates/examples/src/cli/settle.rs), compiled here against the
//! examples crate's shared argument module so that it is tested where the model lives:
//! the JSON contract, the text, and errors for bad joints and configurations.

// `settle.rs` reaches the shared module as `super::common`: both sit at this crate's root.
#[allow(dead_code)]
#[path = "../../examples/src/cli/common.rs"]
mod common;
#[path = "../../examples/src/cli/settle.rs"]
mod settle;

use clap::Parser;

#[derive(Parser)]
struct Cli {
    #[command(flatten)]
    settle: settle::SettleArgs,
}

fn run(args: &[&str]) -> Result<String, String> {
    let robots = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/");
    let mut argv = vec!["settle".to_string()];
    for a in args {
        argv.push(a.replace("ROBOTS/", robots));
    }
    let cli = Cli::try_parse_from(argv).map_err(|e| e.to_string())?;
    settle::run(&cli.settle).map_err(|e| e.to_string())
}

#[test]
fn json_has_exactly_the_contract_keys() {
    let text = run(&["--robot", "ROBOTS/planar3.toml", "--q", "0,0,0", "--joint", "1", "--json"]).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut expected = ["robot", "joint", "joint_error", "gradient", "hit_stop", "neutral", "settled_q"];
    let mut got = keys.clone();
    got.sort_unstable();
    expected.sort_unstable();
    assert_eq!(got, expected);
    assert_eq!(v["robot"], "planar3");
    assert_eq!(v["joint"], 1);
    let qe = v["joint_error"].as_f64().unwrap();
    assert!((qe + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let grad: Vec<f64> = v["gradient"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(grad.len(), 3);
    assert!((grad[1] + 4.0 / 9.0).abs() < 1e-12);
    assert_eq!(v["hit_stop"], false);
    assert_eq!(v["neutral"], false);
    let settled: Vec<f64> = v["settled_q"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert_eq!(settled.len(), 3);
    assert!((settled[0] - qe).abs() < 1e-15 && settled[1] == 0.0 && settled[2] == 0.0);
}

#[test]
fn neutral_and_stop_are_reported() {
    // The K-1207i's joint 1 is vertical under the file's gravity: neutral.
    let text = run(&["--robot", "ROBOTS/k1207i.toml", "--q", "home", "--joint", "1", "--json"]).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["neutral"], true);
    assert_eq!(v["joint_error"], 0.0);
    // Every K-1207i joint gives finite output at home; the text names the outcome.
    for j in 1..=7 {
        let text = run(&["--robot", "ROBOTS/k1207i.toml", "--q", "home", "--joint", &j.to_string()]).unwrap();
        assert!(text.contains("outcome:"), "{text}");
        assert!(text.contains("hit stop:"), "{text}");
    }
    let text = run(&["--robot", "ROBOTS/k1207i.toml", "--q", "home", "--joint", "1"]).unwrap();
    assert!(text.contains("neutral"), "{text}");
    // At home (an IK solution of pose (37)) joint 2 swings down into its lower stop −3.051.
    let text = run(&["--robot", "ROBOTS/k1207i.toml", "--q", "home", "--joint", "2", "--json"]).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["hit_stop"], true);
    assert!((v["settled_q"][1].as_f64().unwrap() + 3.051).abs() < 1e-15);
    assert_eq!(v["gradient"][1], -1.0);
}

#[test]
fn bad_joint_and_configuration_are_errors() {
    for j in ["0", "4"] {
        let err = run(&["--robot", "ROBOTS/planar3.toml", "--q", "zeros", "--joint", j]).unwrap_err();
        assert!(err.contains("joint") && err.contains("does not exist"), "{err}");
    }
    let err = run(&["--robot", "ROBOTS/planar3.toml", "--q", "0,nan,0", "--joint", "1"]).unwrap_err();
    assert!(err.contains("not finite"), "{err}");
    let err = run(&["--robot", "ROBOTS/planar3.toml", "--q", "0,0", "--joint", "1"]).unwrap_err();
    assert!(err.contains("2 values"), "{err}");
    let err = run(&["--robot", "ROBOTS/planar3.toml", "--q", "0,0,0", "--joint", "-1"]).unwrap_err();
    assert!(!err.is_empty());
}
