//! The K-1207i at the paper's hand pose (37): every self-motion loop found by multi-start
//! IK, the same set for different seeds; o_1 and o_7 of the L (in the last frame) constant
//! along every loop (paper fact, Sec. VI-A); the global worst/best of o_2 … o_5 over the
//! feasible arcs at least as extreme as gradient projection's local results.
//!
//! o_i is computed here independently of the measures crate, in closed form from the L's
//! exact moments: o_i = φ [uᵀIu + 2c·Rh − 2(c·z)(Rh·z) + m(‖c‖² − (c·z)²)] with z the
//! joint-i axis, c the frame-7 origin minus a point on it, R frame 7's rotation, u = Rᵀz.

mod common;

use common::robot;
use faultline_kinematics::{Chain, Frames, Geometry};
use faultline_redundancy::{
    distance_to_loop, find_loops, optimize, self_motion_extrema, Criterion, Direction, ExtremaOptions,
    GpOptions, LoopSearchOptions, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

fn pose37() -> Isometry3<f64> {
    let r = Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    Isometry3::from_parts(
        Translation3::new(-0.25, -0.60, 0.0),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r)),
    )
}

/// o_i of the L on link 7 under a fixed error q̃ (Euclidean distance φ = 2(1 − cos q̃)).
struct ObjectError {
    chain: Chain,
    joint: usize,
    name: String,
    phi: f64,
    m: f64,
    h: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl ObjectError {
    fn new(chain: &Chain, joint: usize, error: f64) -> Self {
        let (mut m, mut h, mut inertia) = (0.0, Vector3::zeros(), Matrix3::zeros());
        for s in &chain.bodies[7].objects {
            let Geometry::Box { size } = &s.geometry else { panic!("the L is made of boxes") };
            let v = size.x * size.y * size.z;
            let c = s.pose.translation.vector;
            let d = Vector3::new(
                size.y * size.y + size.z * size.z,
                size.x * size.x + size.z * size.z,
                size.x * size.x + size.y * size.y,
            );
            m += v;
            h += c * v;
            inertia += (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * v
                + Matrix3::from_diagonal(&d) * (v / 12.0);
        }
        ObjectError {
            chain: chain.clone(),
            joint,
            name: format!("o_{joint}"),
            phi: 2.0 * (1.0 - error.cos()),
            m,
            h,
            inertia,
        }
    }

    fn eval(&self, frames: &Frames) -> f64 {
        let ax = &frames.axes[self.joint - 1];
        let z = ax.direction.into_inner();
        let t = &frames.link_poses[7];
        let c = t.translation.vector - ax.point.coords;
        let rh = t.rotation * self.h;
        let u = t.rotation.inverse() * z;
        let cz = c.dot(&z);
        self.phi
            * ((u.transpose() * self.inertia * u)[0] + 2.0 * c.dot(&rh) - 2.0 * cz * rh.dot(&z)
                + self.m * (c.norm_squared() - cz * cz))
    }
}

impl Criterion for ObjectError {
    fn name(&self) -> &str {
        &self.name
    }
    fn value(&self, frames: &Frames, _q: &[f64]) -> f64 {
        self.eval(frames)
    }
    fn gradient(&self, frames: &Frames, q: &[f64], grad: &mut [f64]) -> f64 {
        let mut x = q.to_vec();
        for i in 0..q.len() {
            let h = 1e-6;
            x[i] = q[i] + h;
            let fp = self.eval(&Frames::at(&self.chain, &x).unwrap());
            x[i] = q[i] - h;
            let fm = self.eval(&Frames::at(&self.chain, &x).unwrap());
            x[i] = q[i];
            grad[i] = (fp - fm) / (2.0 * h);
        }
        self.eval(frames)
    }
}

#[test]
fn k1207i_loops_at_pose_37() {
    let r = robot("fixtures/robots/k1207i.toml", None);
    let chain = &r.chain;
    let home = &r.configurations["home"];
    let task = Task::new(TaskKind::Pose, pose37());
    let trace = TraceOptions::default();
    let a = find_loops(
        chain,
        &task,
        Some(home),
        &trace,
        &LoopSearchOptions { seed: 1, starts: 24, ..Default::default() },
    )
    .unwrap();
    let b = find_loops(
        chain,
        &task,
        None,
        &trace,
        &LoopSearchOptions { seed: 5, starts: 24, ..Default::default() },
    )
    .unwrap();
    assert!(!a.is_empty());
    assert_eq!(a.len(), b.len(), "seed 1 found {} loops, seed 5 {}", a.len(), b.len());
    for la in &a {
        assert!(la.closed);
        let near = b.iter().any(|lb| distance_to_loop(chain, lb, &la.points[0], &trace).unwrap() < 1e-6);
        assert!(near, "a loop of seed 1 is not among seed 5's");
    }
    // o_1 and o_7 are constant along every loop.
    for j in [1, 7] {
        let c = ObjectError::new(chain, j, 0.1);
        for lp in &a {
            let vals: Vec<f64> =
                lp.points.iter().map(|q| c.value(&Frames::at(chain, q).unwrap(), q)).collect();
            let (lo, hi) =
                vals.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
            assert!(hi - lo <= 1e-12 * hi.max(1e-12), "o_{j} varies by {} along a loop", hi - lo);
        }
    }
    let mut report = String::new();
    for (k, lp) in a.iter().enumerate() {
        report += &format!("loop {k}: length {:.4}, {} points; ", lp.length, lp.points.len());
    }
    for j in 2..=5 {
        let c = ObjectError::new(chain, j, 0.1);
        let ex = self_motion_extrema(chain, a.clone(), &c, &ExtremaOptions::default()).unwrap();
        let fr: Vec<String> = ex.loops.iter().map(|l| format!("{:.4}", l.feasible_fraction)).collect();
        let (w, be) = (ex.worst.clone().unwrap(), ex.best.clone().unwrap());
        // Gradient projection from home finds feasible local extrema: the global ones are at least as extreme.
        let gw = optimize(
            chain,
            &task,
            &c,
            home,
            &GpOptions { direction: Direction::Worst, ..GpOptions::default() },
        )
        .unwrap();
        let gb = optimize(chain, &task, &c, home, &GpOptions::default()).unwrap();
        assert!(
            w.value >= gw.value * (1.0 - 1e-9),
            "o_{j}: global worst {} < GP worst {}",
            w.value,
            gw.value
        );
        assert!(
            be.value <= gb.value * (1.0 + 1e-9),
            "o_{j}: global best {} > GP best {}",
            be.value,
            gb.value
        );
        assert!(chain.within_limits(&w.q) && chain.within_limits(&be.q));
        report += &format!(
            "\n o_{j}: feasible fractions {fr:?}, global worst {:.6e} (at limit {}), best {:.6e} (at limit {}), ratio {:.1}; GP from home: worst {:.6e} ({}), best {:.6e} ({})",
            w.value, w.at_limit, be.value, be.at_limit, w.value / be.value, gw.value, gw.stop.as_str(), gb.value, gb.stop.as_str()
        );
    }
    println!("K-1207i at (37): {} loops; {report}", a.len());
}
