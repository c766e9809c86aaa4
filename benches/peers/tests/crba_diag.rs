//! faultline's all-joint δ̂ against Pinocchio's `crba` diagonal
//! (`reference/panda_crba_diag.json`, written by `pinocchio/crba_diag.py`; no Python here):
//! with the URDF inertials as the objects (ρ = mass density) and q̃_i = 1, the path-length
//! δ̂_i is M_ii(q) and the Euclidean one 2(1 − cos 1) M_ii(q).

use faultline_measures::{EuclideanDistance, PathLength};
use faultline_peers::{panda_urdf, repo, Faultline};
use serde_json::Value;

const REL: f64 = 1e-12;

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

#[test]
fn delta_hat_is_the_crba_diagonal() {
    let text = std::fs::read_to_string(repo().join("benches/peers/reference/panda_crba_diag.json"))
        .expect("reference/panda_crba_diag.json is readable");
    let r: Value = serde_json::from_str(&text).expect("the reference parses");
    let fl = Faultline::load(&panda_urdf()).expect("the Panda loads");
    let configs = r["configurations"].as_array().expect("configurations");
    assert!(configs.len() >= 10);
    let scale = 2.0 * (1.0 - 1f64.cos());
    for (c, config) in configs.iter().enumerate() {
        let q = numbers(&config["q"]);
        let diag = numbers(&config["crba_diagonal"]);
        let path = fl.delta_hat(&q, &PathLength, 1.0).expect("δ̂");
        let euclid = fl.delta_hat(&q, &EuclideanDistance, 1.0).expect("δ̂");
        for i in 0..7 {
            let rel = (path[i] - diag[i]).abs() / diag[i];
            assert!(
                rel < REL,
                "configuration {c}, joint {}: δ̂ {} vs M_ii {} (rel {rel:e})",
                i + 1,
                path[i],
                diag[i]
            );
            let rel = (euclid[i] - scale * diag[i]).abs() / (scale * diag[i]);
            assert!(
                rel < REL,
                "configuration {c}, joint {}: Euclidean δ̂ {} vs {scale} M_ii (rel {rel:e})",
                i + 1,
                euclid[i]
            );
        }
    }
}
