//! Workspace maps against independent oracles: parsing (good and bad input), sharded and
//! thread-count runs against the single run bit for bit, every reported configuration
//! against forward kinematics, the limits and a fresh cost evaluation, the planar arm's
//! extrema against dense brute-force sampling of its self-motion, an unreachable point,
//! and CSV (and Parquet) round trips.

use std::path::PathBuf;

use faultline_failures::parse_failure;
use faultline_kinematics::{pose_error, Chain, Frames, LoadOptions, Robot};
use faultline_maps::{
    map_points, merge, read_csv_from, write_csv, Grid, GridAxis, MapError, MapMeta, MapOptions, MapRow,
    MapTable, Method, Shard,
};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use faultline_redundancy::{CostMeasure, Criterion, FailureCost, TaskKind};
use nalgebra::UnitQuaternion;

fn fixture(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots").join(rel)
}

struct Setup {
    robot: Robot,
    moments: Vec<Moments>,
    failure: &'static str,
}

impl Setup {
    fn new(path: PathBuf, tip: Option<&str>, failure: &'static str) -> Setup {
        let options = LoadOptions { tip: tip.map(str::to_string), ..LoadOptions::default() };
        let robot = Robot::load(&path, &options).unwrap();
        let (moments, _) = link_moments(&robot.chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
        Setup { robot, moments, failure }
    }

    fn planar() -> Setup {
        Setup::new(fixture("planar3.toml"), None, "free-swinging")
    }

    fn panda() -> Setup {
        Setup::new(
            fixture("panda/example-robot-data/robots/panda_description/urdf/panda.urdf"),
            Some("panda_hand"),
            "free-swinging",
        )
    }

    fn chain(&self) -> &Chain {
        &self.robot.chain
    }

    fn cost(&self) -> faultline_maps::Result<FailureCost> {
        let model = parse_failure(self.failure, &self.robot)
            .map_err(|e| MapError::Cost { message: e.to_string() })?;
        Ok(FailureCost::sum(model, PhiKind::PathLength, self.moments.clone(), CostMeasure::AllLinks)?)
    }

    fn map(
        &self,
        grid: &Grid,
        rot: &UnitQuaternion<f64>,
        kind: TaskKind,
        shard: Shard,
        o: &MapOptions,
    ) -> MapTable {
        let rows =
            map_points(self.chain(), grid, rot, kind, || self.cost(), shard.indices(grid.len()), o, &|| {})
                .unwrap();
        MapTable {
            meta: MapMeta::new(self.chain(), grid, rot, kind, "Σ δ̂ free-swinging", o, shard), rows
        }
    }
}

fn csv(t: &MapTable) -> String {
    let mut out = Vec::new();
    write_csv(t, &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

#[test]
fn axes_grids_and_shards_parse_and_refuse_bad_input() {
    let a = GridAxis::parse("-1:1:5").unwrap();
    assert_eq!((a.value(0), a.value(1), a.value(2), a.value(4)), (-1.0, -0.5, 0.0, 1.0));
    assert_eq!(GridAxis::parse("0.3:9:1").unwrap().value(0), 0.3);
    let g = Grid::parse("0:1:3, -1:1:2 ,5:5:1").unwrap();
    assert_eq!(g.len(), 6);
    for i in 0..g.len() {
        let c = g.cell(i);
        assert_eq!(c[0] + 3 * (c[1] + 2 * c[2]), i);
        assert_eq!(g.index(c), i);
    }
    assert_eq!(g.position(5), [1.0, 1.0, 5.0]);
    assert_eq!(Grid::parse(&g.to_string()).unwrap(), g);
    let odd = Grid::parse("0.1:0.7:7,0.30000000000000004:1e-3:2,0:0:1").unwrap();
    assert_eq!(Grid::parse(&odd.to_string()).unwrap(), odd);
    for (text, needle) in [
        ("0:1:3,0:1:3", "need 3"),
        ("0:1,0:1:3,0:1:3", "axis x"),
        ("0:1:3,a:1:3,0:1:3", "axis y"),
        ("0:1:3,0:1:3,0:NaN:3", "not finite"),
        ("0:1:3,0:1:3,0:inf:3", "not finite"),
        ("0:1:0,0:1:3,0:1:3", "at least 1"),
        ("0:1:-2,0:1:3,0:1:3", "whole number"),
        ("0:1:2.5,0:1:3,0:1:3", "whole number"),
        ("0:1:100000000,0:1:100000000,0:1:100000000", "more than"),
    ] {
        let e = Grid::parse(text).unwrap_err();
        assert!(matches!(e, MapError::BadAxis { .. } | MapError::BadGrid { .. }), "{text}: {e:?}");
        assert!(e.to_string().contains(needle), "{text}: {e}");
        assert!(e.to_string().starts_with("grid") && !e.to_string().contains("--"), "{e}");
    }
    assert_eq!(Shard::parse("3/3").unwrap(), Shard { index: 3, count: 3 });
    for text in ["0/3", "4/3", "1/0", "3", "a/3", "1/b", "-1/3", ""] {
        let e = Shard::parse(text).unwrap_err();
        assert!(matches!(e, MapError::BadShard { .. }), "{text}: {e:?}");
        assert!(e.to_string().starts_with("shard") && !e.to_string().contains("--"), "{e}");
    }
    // The shards tile every length exactly once, in order, balanced within one point.
    for total in [0usize, 1, 2, 5, 10, 97, 1000] {
        for n in 1..=7 {
            let mut next = 0;
            let mut sizes = Vec::new();
            for k in 1..=n {
                let r = Shard::new(k, n).unwrap().indices(total);
                assert_eq!(r.start, next, "{total} {k}/{n}");
                next = r.end;
                sizes.push(r.len());
            }
            assert_eq!(next, total);
            assert!(sizes.iter().max().unwrap() - sizes.iter().min().unwrap() <= 1);
        }
    }
}

#[test]
fn bad_map_input_is_a_typed_error_before_any_point() {
    let s = Setup::planar();
    let grid = Grid::parse("0:1:2,0:1:2,0:0:1").unwrap();
    let run = |rot: UnitQuaternion<f64>, range: std::ops::Range<usize>, o: MapOptions| {
        map_points(s.chain(), &grid, &rot, TaskKind::Plane, || s.cost(), range, &o, &|| {})
    };
    let nan = UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(f64::NAN, 0.0, 0.0, 0.0));
    assert!(matches!(run(nan, 0..4, MapOptions::default()), Err(MapError::NotFinite { .. })));
    assert!(matches!(
        run(UnitQuaternion::identity(), 2..5, MapOptions::default()),
        Err(MapError::IndicesOutOfRange { start: 2, end: 5, len: 4 })
    ));
    let zero = MapOptions { starts: 0, ..MapOptions::default() };
    assert!(matches!(run(UnitQuaternion::identity(), 0..4, zero), Err(MapError::InvalidOption { .. })));
    let e = map_points(
        s.chain(),
        &grid,
        &UnitQuaternion::identity(),
        TaskKind::Plane,
        || -> faultline_maps::Result<FailureCost> { Err(MapError::Cost { message: "no such link".into() }) },
        0..4,
        &MapOptions::default(),
        &|| {},
    );
    assert!(matches!(e, Err(MapError::Cost { .. })));
}

/// Checks every reachable row: its configurations reach the target (FK), lie inside the
/// limits, and carry the cost a fresh evaluation gives; best ≤ worst.
fn check_rows(s: &Setup, rows: &[MapRow], rot: &UnitQuaternion<f64>, kind: TaskKind) {
    let chain = s.chain();
    let cost = s.cost().unwrap();
    for r in rows {
        if !r.reachable {
            assert!(r.best.is_none() && r.best_q.is_none(), "{r:?}");
            continue;
        }
        assert_eq!(r.error, None, "{r:?}");
        let (b, w) = (r.best.unwrap(), r.worst.unwrap());
        assert!(b <= w, "{r:?}");
        for (q, f) in [(r.best_q.as_ref().unwrap(), b), (r.worst_q.as_ref().unwrap(), w)] {
            let frames = Frames::at(chain, q).unwrap();
            let target = faultline_maps::target_pose(&Grid::parse("0:0:1,0:0:1,0:0:1").unwrap(), rot, 0);
            let target = nalgebra::Isometry3::from_parts(
                nalgebra::Translation3::new(r.position[0], r.position[1], r.position[2]),
                target.rotation,
            );
            let e = pose_error(frames.tool_pose(), &target).component_mul(&kind.mask());
            assert!(e.norm() < 1e-9, "row {}: FK residual {:e}", r.index, e.norm());
            for (j, v) in chain.joints.iter().zip(q) {
                if let Some(l) = j.limits {
                    assert!(l.contains(*v), "row {}: q {v} outside [{}, {}]", r.index, l.lower, l.upper);
                }
            }
            let fresh = cost.value(&frames, q);
            assert!((fresh - f).abs() <= 1e-12 * f.abs().max(1e-300), "row {}: {fresh} vs {f}", r.index);
        }
    }
}

#[test]
fn planar_shards_threads_and_round_trips_equal_the_single_run_bit_for_bit() {
    let s = Setup::planar();
    // a 7 × 5 grid over and beyond the 3 m reach (corners at 3.9 m are unreachable)
    let grid = Grid::parse("-2.7:2.7:7,-2.5:2.5:5,0:0:1").unwrap();
    let rot = UnitQuaternion::identity();
    let o = MapOptions::default();
    let whole = s.map(&grid, &rot, TaskKind::Plane, Shard::whole(), &o);
    assert_eq!(whole.rows.len(), grid.len());
    assert!(whole.rows.iter().all(|r| r.method == Method::SelfMotion));
    let reach = whole.rows.iter().filter(|r| r.reachable).count();
    assert!(reach > 10 && reach < grid.len(), "{reach}");
    for r in &whole.rows {
        let [x, y, _] = r.position;
        let d = (x * x + y * y).sqrt();
        assert_eq!(r.reachable, d <= 3.0, "row {} at {d} m", r.index);
    }
    check_rows(&s, &whole.rows, &rot, TaskKind::Plane);
    // shards 1/3, 2/3, 3/3, merged in any order
    let shards: Vec<(String, MapTable)> = [3, 1, 2]
        .iter()
        .map(|&k| (format!("shard{k}"), s.map(&grid, &rot, TaskKind::Plane, Shard::new(k, 3).unwrap(), &o)))
        .collect();
    let merged = merge(&shards).unwrap();
    assert_eq!(csv(&merged), csv(&whole));
    assert!(merged.bits_eq(&whole));
    // thread counts 1 and 2
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        let t = pool.install(|| s.map(&grid, &rot, TaskKind::Plane, Shard::whole(), &o));
        assert_eq!(csv(&t), csv(&whole), "{threads} threads");
    }
    // CSV → read → CSV is identical, and the rows read back equal the computed ones
    let text = csv(&whole);
    let back = read_csv_from(text.as_bytes(), "whole.csv").unwrap();
    assert_eq!(back, whole);
    assert_eq!(csv(&back), text);
    #[cfg(feature = "parquet")]
    {
        let dir = std::env::temp_dir().join(format!("faultline-maps-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("whole.parquet");
        faultline_maps::write_map(&whole, &p).unwrap();
        let back = faultline_maps::read_map(&p).unwrap();
        assert_eq!(csv(&back), text);
        assert_eq!(back, whole);
        std::fs::remove_dir_all(&dir).unwrap();
    }
    // merge refuses overlaps, gaps and other maps
    let dup = merge(&[shards[0].clone(), shards[1].clone(), shards[0].clone()]).unwrap_err();
    assert!(
        matches!(dup, MapError::Duplicate { first, second, .. } if first == "shard3" && second == "shard3")
    );
    let gap = merge(&shards[..2]).unwrap_err();
    assert!(
        matches!(gap, MapError::Missing { first_missing, .. } if first_missing == Shard::new(2, 3).unwrap().indices(35).start)
    );
    let mut other = shards[1].clone();
    other.1.meta.seed = 7;
    let e = merge(&[shards[0].clone(), other, shards[2].clone()]).unwrap_err();
    assert!(matches!(e, MapError::Mismatch { what: "seed", .. }), "{e:?}");
    let mut other = shards[1].clone();
    other.1.meta.grid.x.count = 8;
    assert!(matches!(merge(&[shards[0].clone(), other]), Err(MapError::Mismatch { what: "grid", .. })));
    assert!(matches!(merge(&[]), Err(MapError::NoShards)));
    // bad CSV text is a typed error naming the line
    let broken = text.replacen(",self-motion,", ",elbow,", 1);
    assert!(matches!(read_csv_from(broken.as_bytes(), "b.csv"), Err(MapError::BadCsv { .. })));
    assert!(matches!(read_csv_from("index,ix\n".as_bytes(), "c.csv"), Err(MapError::BadCsv { line: 1, .. })));
}

/// The planar arm's self-motion at a fixed end point, sampled densely: the end-effector
/// angle φ = q1 + q2 + q3 over [0, 2π), the wrist at p − (cos φ, sin φ), both elbow
/// branches; then again 4000 times denser around the extreme samples (near a fold of the
/// loop, where the two branches meet, f varies like √φ and needs it).
fn brute_force(s: &Setup, p: [f64; 2], samples: usize) -> (f64, f64) {
    let cost = s.cost().unwrap();
    let eval = |phi: f64| -> Vec<f64> {
        let (wx, wy) = (p[0] - phi.cos(), p[1] - phi.sin());
        let c2 = (wx * wx + wy * wy - 2.0) / 2.0;
        if c2.abs() > 1.0 {
            return vec![];
        }
        [1.0, -1.0]
            .iter()
            .map(|sign| {
                let q2 = sign * c2.acos();
                let q1 = wy.atan2(wx) - q2.sin().atan2(1.0 + q2.cos());
                let q = [q1, q2, phi - q1 - q2];
                cost.value(&Frames::at(s.chain(), &q).unwrap(), &q)
            })
            .collect()
    };
    let h = std::f64::consts::TAU / samples as f64;
    let (mut lo, mut hi) = ((f64::INFINITY, 0.0), (f64::NEG_INFINITY, 0.0));
    for k in 0..samples {
        let phi = h * k as f64;
        for f in eval(phi) {
            if f < lo.0 {
                lo = (f, phi);
            }
            if f > hi.0 {
                hi = (f, phi);
            }
        }
    }
    let fine = 4000;
    let (mut l, mut u) = (lo.0, hi.0);
    for centre in [lo.1, hi.1] {
        for k in 0..=2 * fine {
            for f in eval(centre - h + h * k as f64 / fine as f64) {
                l = l.min(f);
                u = u.max(f);
            }
        }
    }
    (l, u)
}

#[test]
fn planar_extrema_agree_with_dense_sampling_of_the_self_motion() {
    let s = Setup::planar();
    // the paper's Sec. V end point, and two more
    let grid = Grid::parse("0.61:1.5:2,-1.92:0.4:2,0:0:1").unwrap();
    let rot = UnitQuaternion::identity();
    let t = s.map(&grid, &rot, TaskKind::Plane, Shard::whole(), &MapOptions::default());
    // the extrema are attained: on the task, with their cost
    check_rows(&s, &t.rows, &rot, TaskKind::Plane);
    for r in &t.rows {
        assert!(r.reachable, "{r:?}");
        let (lo, hi) = brute_force(&s, [r.position[0], r.position[1]], 10_000);
        let (b, w) = (r.best.unwrap(), r.worst.unwrap());
        let tol = 1e-6 * hi;
        // the refined extrema are at least as extreme as any sample, and samples come close
        assert!(b <= lo + 1e-12 * hi && b >= lo - tol, "row {}: best {b} vs sampled {lo}", r.index);
        assert!(w >= hi - 1e-12 * hi && w <= hi + tol, "row {}: worst {w} vs sampled {hi}", r.index);
    }
}

#[test]
fn panda_rows_reach_their_pose_inside_the_limits_with_their_cost() {
    let s = Setup::panda();
    let rot = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
    // two reachable points in front of the arm and one 3 m away
    let grid = Grid::parse("0.4:0.5:2,0:0:1,0.4:3:2").unwrap();
    let o = MapOptions { starts: 4, ..MapOptions::default() };
    let t = s.map(&grid, &rot, TaskKind::Pose, Shard::whole(), &o);
    assert!(t.rows.iter().all(|r| r.method == Method::SelfMotion));
    assert!(t.rows[0].reachable && t.rows[1].reachable, "{:?}", t.rows);
    assert!(!t.rows[2].reachable && !t.rows[3].reachable);
    assert!(t.rows[0].loops >= 1);
    check_rows(&s, &t.rows, &rot, TaskKind::Pose);
    // position task: four degrees of redundancy, extrema over the IK solutions
    let grid = Grid::parse("0.5:0.5:1,0.1:0.1:1,0.5:0.5:1").unwrap();
    let t = s.map(&grid, &rot, TaskKind::Position, Shard::whole(), &o);
    assert_eq!(t.rows[0].method, Method::Ik);
    assert!(t.rows[0].reachable && t.rows[0].loops >= 2, "{:?}", t.rows[0]);
    check_rows(&s, &t.rows, &rot, TaskKind::Position);
}
