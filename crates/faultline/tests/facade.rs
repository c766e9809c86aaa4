//! The application layer: specs built into costs (and refused with errors that name the
//! value), tasks from values, names, and the cost key a map file records — its text, its
//! round trip, the older capitalised form read and merged with the current one.

use faultline::cost::{CostKey, CostSpec, MeasureSpec};
use faultline::kinematics::{Frames, LoadOptions};
use faultline::mapping::{self, MapSpec};
use faultline::maps::{write_csv, Grid, MapOptions, Shard};
use faultline::measures::PhiKind;
use faultline::moments::{MeshPolicy, Weighting};
use faultline::redundancy::{Direction, TaskKind};
use faultline::resolve::{self, OptimizeMethod};
use faultline::task::{self, Orientation, TaskSpec};
use faultline::{analysis, Error, Model};
use nalgebra::UnitQuaternion;

fn planar() -> Model {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
    Model::load(path.as_ref(), &LoadOptions::default()).unwrap()
}

const Q: [f64; 3] = [0.3, -0.5, 0.9];

#[test]
fn the_cost_key_is_stable_names_and_round_trips() {
    let mut spec = CostSpec::new("free-swinging");
    spec.measure.phi = PhiKind::PathLength;
    let key = spec.key();
    assert_eq!(
        key.to_string(),
        "Σ_i δ̂_i failure=free-swinging phi=path-length weighting=geometry mesh-policy=hull"
    );
    spec.measure.weighting = Weighting::Inertial;
    spec.measure.mesh_policy = MeshPolicy::Surface;
    spec.measure.link = Some(3);
    spec.joint = Some(2);
    spec.measure.failure = "locked:1=0.5,  2=-0.25".into();
    let key = spec.key();
    let text = key.to_string();
    assert_eq!(
        text,
        "o_2(Ω_3) failure=locked:1=0.5, 2=-0.25 phi=path-length weighting=inertial mesh-policy=surface"
    );
    assert_eq!(CostKey::parse(&text).unwrap(), key);
    assert_eq!(CostKey::normalize(&text), text);
}

#[test]
fn the_older_capitalised_key_reads_as_the_current_one() {
    // what `faultline map` wrote from its clap enums' Debug output (and Python imitated)
    let old = "Σ_i o_i(Ω_2) failure=calibration:0.1 phi=euclidean weighting=Inertial mesh-policy=Error";
    let key = CostKey::parse(old).unwrap();
    assert_eq!((key.weighting, key.mesh_policy), (Weighting::Inertial, MeshPolicy::Error));
    assert_eq!(
        CostKey::normalize(old),
        "Σ_i o_i(Ω_2) failure=calibration:0.1 phi=euclidean weighting=inertial mesh-policy=error"
    );
    // free text from another program stays as it is; a malformed key names what is missing
    assert_eq!(CostKey::normalize("manipulability"), "manipulability");
    let e = CostKey::parse("Σ_i δ̂_i failure=x phi=euclidean weighting=geometry").unwrap_err();
    assert!(matches!(e, Error::BadCostKey { problem, .. } if problem.contains("mesh-policy")), "{e}");
    let e = CostKey::parse("Σ failure=x phi=wobbly weighting=geometry mesh-policy=hull").unwrap_err();
    assert!(e.to_string().contains("phi"), "{e}");
}

#[test]
fn costs_build_and_refuse_links_and_joints_by_value() {
    let model = planar();
    let frames = Frames::at(model.chain(), &Q).unwrap();
    let sum = CostSpec::new("calibration:0.1").build(&model).unwrap();
    let report = analysis::measure(&model, &Q, &MeasureSpec::new("calibration:0.1")).unwrap();
    let total: f64 = report.measures.value.iter().sum();
    assert!((sum.checked_value(&frames).unwrap() - total).abs() <= 1e-12 * total);
    let single = CostSpec { joint: Some(2), ..CostSpec::new("calibration:0.1") };
    assert_eq!(single.describe(), "δ̂_2");
    let v = single.build(&model).unwrap().checked_value(&frames).unwrap();
    assert!((v - report.measures.value[1]).abs() <= 1e-12 * v);

    let mut bad = CostSpec::new("calibration:0.1");
    bad.measure.link = Some(4);
    let e = bad.build(&model).unwrap_err();
    assert!(matches!(e, Error::NoSuchLink { link: 4, n: 3 }));
    assert_eq!(e.to_string(), "link 4: links are 1..=3");
    let e = CostSpec { joint: Some(0), ..CostSpec::new("calibration:0.1") }.build(&model).unwrap_err();
    assert_eq!(e.to_string(), "joint 0: joints are 1..=3");
    let e = CostSpec::new("stuck:1").build(&model).unwrap_err();
    assert!(matches!(e, Error::Failures(_)) && e.to_string().contains("stuck"), "{e}");
    // the measures of one link's object, and the link objects computed once
    let one = MeasureSpec { link: Some(3), ..MeasureSpec::new("calibration:0.1") };
    let r = analysis::measure(&model, &Q, &one).unwrap();
    assert!(r.measures.value.iter().all(|v| *v > 0.0));
    let a = model.link_objects(Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let b = model.link_objects(Weighting::Geometry, MeshPolicy::Hull).unwrap();
    assert!(std::sync::Arc::ptr_eq(&a, &b));
}

#[test]
fn tasks_from_values() {
    let model = planar();
    let chain = model.chain();
    for (name, kind) in
        [("pose", TaskKind::Pose), ("position", TaskKind::Position), ("plane", TaskKind::Plane)]
    {
        assert_eq!(task::task_kind(name).unwrap(), kind);
    }
    assert_eq!(
        task::task_kind("hover").unwrap_err().to_string(),
        "task 'hover': expected pose, position or plane"
    );
    let at = TaskSpec::at_start(TaskKind::Plane).task(chain, &Q).unwrap();
    assert_eq!(at.target, *Frames::at(chain, &Q).unwrap().tool_pose());
    let plane =
        TaskSpec { kind: TaskKind::Plane, position: Some([1.0, 0.5, 0.0]), orientation: Orientation::Free };
    assert_eq!(plane.task(chain, &Q).unwrap().target.translation.vector.x, 1.0);
    let pose = TaskSpec { kind: TaskKind::Pose, ..plane };
    assert!(matches!(pose.task(chain, &Q), Err(Error::PoseTaskNeedsOrientation)));
    let rpy = TaskSpec { orientation: Orientation::Rpy([0.0, 0.0, 0.5]), ..pose };
    let r = rpy.target().unwrap().unwrap().rotation;
    assert!(r.angle_to(&UnitQuaternion::from_euler_angles(0.0, 0.0, 0.5)) < 1e-15);
    let loose = TaskSpec { position: None, ..rpy };
    assert!(matches!(loose.target(), Err(Error::OrientationWithoutPosition)));
    let skew = Orientation::Matrix([1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    assert!(matches!(skew.rotation(), Err(Error::NotARotation)));
    let mirror = Orientation::Matrix([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]);
    assert!(matches!(mirror.rotation(), Err(Error::NotARotation)));
    let e = task::pose([f64::NAN, 0.0, 0.0], &Orientation::Free).unwrap_err();
    assert_eq!(e.to_string(), "position: NaN is not finite");
}

#[test]
fn names_of_directions_and_methods() {
    assert_eq!(resolve::direction("worst").unwrap(), Direction::Worst);
    assert_eq!(
        resolve::direction("sideways").unwrap_err().to_string(),
        "direction 'sideways': expected best or worst"
    );
    for m in [OptimizeMethod::GradientProjection, OptimizeMethod::ExtendedJacobian] {
        assert_eq!(m.as_str().parse::<OptimizeMethod>().unwrap(), m);
    }
    assert!("newton".parse::<OptimizeMethod>().unwrap_err().to_string().starts_with("method 'newton'"));
}

/// A map of the planar arm computed, written with the older key, read back and merged with a
/// shard of the current key: the same map.
#[test]
fn a_map_with_the_older_key_reads_and_merges_with_the_current_one() {
    let model = planar();
    let spec = |shard: &str| MapSpec {
        grid: Grid::parse("1.0:1.6:2,0.4:0.4:1,0:0:1").unwrap(),
        rotation: UnitQuaternion::identity(),
        task: TaskKind::Plane,
        cost: CostSpec::new("calibration:0.1"),
        shard: Shard::parse(shard).unwrap(),
        options: MapOptions { starts: 2, ..MapOptions::default() },
    };
    let whole = spec("1/1").compute(&model, &|| {}).unwrap();
    assert_eq!(
        whole.meta.cost,
        "Σ_i δ̂_i failure=calibration:0.1 phi=euclidean weighting=geometry mesh-policy=hull"
    );
    assert_eq!(whole.rows.len(), 2);
    let csv = |t: &faultline::maps::MapTable| {
        let mut out = Vec::new();
        write_csv(t, &mut out).unwrap();
        String::from_utf8(out).unwrap()
    };
    let first = spec("1/2").compute(&model, &|| {}).unwrap();
    let second = spec("2/2").compute(&model, &|| {}).unwrap();
    let old =
        csv(&first).replace("weighting=geometry mesh-policy=hull", "weighting=Geometry mesh-policy=Hull");
    assert!(old.contains("weighting=Geometry"));
    // read as it is, the old shard would not merge with the new one
    let raw = faultline::maps::read_csv_from(old.as_bytes(), "old.csv").unwrap();
    assert!(faultline::maps::merge(&[("old".into(), raw.clone()), ("new".into(), second.clone())]).is_err());
    // through the application layer it does, and reads back as the current key
    let read = mapping::read_csv(&old, "old.csv").unwrap();
    assert_eq!(read.meta.cost, whole.meta.cost);
    let merged = mapping::merge(vec![("old".into(), raw), ("new".into(), second)]).unwrap();
    assert!(merged.bits_eq(&whole));
    // a cost that cannot be built is the call's error, not a row's
    let mut bad = spec("1/1");
    bad.cost.measure.link = Some(9);
    assert!(matches!(bad.compute(&model, &|| {}), Err(Error::NoSuchLink { link: 9, n: 3 })));
}
