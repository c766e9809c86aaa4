//! The view's scene: each link's share of a joint's measure against a closed form (the
//! path-length measure of a segment), the shares summing to the measure, and the page
//! holding the scene as JSON.

use faultline::cost::MeasureSpec;
use faultline::kinematics::LoadOptions;
use faultline::measures::PhiKind;
use faultline::view::{self, ViewSpec};
use faultline::Model;

fn fixture(path: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(path)
}

fn spec(failure: &str, phi: PhiKind, link: Option<usize>) -> ViewSpec {
    ViewSpec { measure: MeasureSpec { phi, link, ..MeasureSpec::new(failure) }, self_motion: None }
}

/// planar3's link k is the unit segment from frame k − 1's origin to frame k's (ρ = 1 per
/// m). With φ = q̃² (path length, healthy joints held) a point at distance r from joint i's
/// axis contributes q̃² r², so link k's share of δ̂_i is q̃² ∫₀¹ |a + s d|² ds · L with a the
/// segment's start relative to the axis and d = B − A: q̃² L (|a|² + a·d + |d|²/3).
#[test]
fn planar3_shares_are_the_segments_closed_form_and_sum_to_the_measure() {
    let model = Model::load(&fixture("fixtures/robots/planar3.toml"), &LoadOptions::default()).unwrap();
    let q = [-1.0, 0.5, 0.5];
    let scene = view::scene(&model, &q, &spec("calibration:0.1", PhiKind::PathLength, None)).unwrap();
    let origin = |k: usize| nalgebra::Vector3::from(scene.links[k].pose.p);
    for (i, j) in scene.joints.iter().enumerate() {
        let axis = nalgebra::Vector3::from(j.axis_point);
        let mut sum = 0.0;
        for k in 0..=3 {
            let want = if k <= i {
                0.0
            } else {
                let (a, d) = (origin(k - 1) - axis, origin(k) - origin(k - 1));
                let (a, d) = (a.xy(), d.xy()); // the axes are the base's z: distances in x-y
                0.01 * d.norm() * (a.norm_squared() + a.dot(&d) + d.norm_squared() / 3.0)
            };
            assert!(
                (j.shares[k] - want).abs() <= 1e-12 * want.max(1e-3),
                "joint {} link {k}: {} vs {want}",
                i + 1,
                j.shares[k]
            );
            sum += j.shares[k];
        }
        assert!((sum - j.measure).abs() <= 1e-12 * j.measure, "joint {}: Σ {sum} vs {}", i + 1, j.measure);
        let fractions: f64 = j.link_share.iter().sum();
        assert!((fractions - 1.0).abs() < 1e-3, "{fractions}");
    }
    assert_eq!(scene.worst_joint, 1);
}

#[test]
fn panda_shares_sum_to_the_measure_for_all_links_and_one_link() {
    let urdf = fixture("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf");
    let options = LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() };
    let model = Model::load(&urdf, &options).unwrap();
    let q = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.8];
    for link in [None, Some(5)] {
        let scene = view::scene(&model, &q, &spec("calibration:0.1", PhiKind::Euclidean, link)).unwrap();
        for j in &scene.joints {
            let sum: f64 = j.shares.iter().sum();
            assert!(
                (sum - j.measure).abs() <= 1e-12 * j.measure.abs().max(1e-300),
                "{link:?} joint {}: {sum} vs {}",
                j.joint,
                j.measure
            );
            assert!(
                j.shares[..j.joint].iter().all(|&s| s == 0.0),
                "links before joint {} do not move",
                j.joint
            );
            if let Some(k) = link {
                assert!(j.shares.iter().enumerate().all(|(m, &s)| m == k || s == 0.0));
            }
        }
        // every visual mesh is read, once per file
        let visual: usize = scene.links.iter().map(|l| l.visual.len()).sum();
        assert!(visual >= 8 && !scene.meshes.is_empty());
        let html = view::page(&scene).unwrap();
        let embedded: serde_json::Value = serde_json::from_str(view::embedded_scene(&html).unwrap()).unwrap();
        assert_eq!(embedded["robot"], "panda");
        assert_eq!(embedded["joints"].as_array().unwrap().len(), 7);
        // serde_json reads a float to within an ulp or so (no float_roundtrip feature)
        let read = embedded["joints"][1]["measure"].as_f64().unwrap();
        assert!((read - scene.joints[1].measure).abs() <= 1e-15 * scene.joints[1].measure);
    }
}

/// Along the self-motion each sample's per-joint measures are those `analysis::measure`
/// gives at that sample's configuration, and its shares sum to one.
#[test]
fn loop_samples_carry_the_measures_at_their_configuration() {
    use faultline::cost::CostSpec;
    use faultline::redundancy::{Task, TaskKind};
    let model = Model::load(&fixture("fixtures/robots/planar3.toml"), &LoadOptions::default()).unwrap();
    let q = [-0.9, -1.0, 1.7];
    let measure = MeasureSpec { phi: PhiKind::PathLength, ..MeasureSpec::new("locked:2=0.3") };
    let task = Task::at(TaskKind::Plane, model.chain(), &q).unwrap();
    let spec = ViewSpec {
        measure: measure.clone(),
        self_motion: Some((task, CostSpec { measure: measure.clone(), joint: None }, false)),
    };
    let scene = view::scene(&model, &q, &spec).unwrap();
    let l = &scene.self_motion.as_ref().unwrap().loops[0];
    assert!(l.q.len() > 10);
    for s in (0..l.q.len()).step_by(17) {
        let want = faultline::analysis::measure(&model, &l.q[s], &measure).unwrap().measures.value;
        for i in 0..3 {
            assert!(
                (l.measure[s][i] - want[i]).abs() <= 1e-12 * want[i].abs().max(1e-12),
                "sample {s} joint {}",
                i + 1
            );
        }
        // locked:2 moves joint 2 only; its shares of δ̂_2 are over links 2 and 3
        let sum: f64 = l.link_share[s][1].iter().sum();
        assert!((sum - 1.0).abs() < 1e-3, "{sum}");
        let cost: f64 = want.iter().sum();
        assert!((l.cost[s] - cost).abs() <= 1e-12 * cost, "the cost Σ δ̂_i");
    }
}
