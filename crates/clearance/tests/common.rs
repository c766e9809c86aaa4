//! Shared by the clearance tests: the vendored Panda, its collision surfaces as triangles in
//! each link frame (boxes as their 12 triangles, meshes as loaded), and an independent
//! failure motion (Rodrigues' rotation about the axis), for brute-force oracles.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use faultline_kinematics::{Chain, Frames, Geometry, JointKind, LoadOptions, Robot};
use nalgebra::{Point3, Vector3};

/// The repository root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The vendored Panda to its hand.
pub fn panda() -> Robot {
    let urdf =
        root().join("fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf");
    Robot::load(&urdf, &LoadOptions { tip: Some("panda_hand".into()), ..LoadOptions::default() }).unwrap()
}

/// Triangles of link k's collision surface in its link frame, per link 0..=n.
pub fn link_triangles(chain: &Chain) -> Vec<Vec<[Point3<f64>; 3]>> {
    chain
        .bodies
        .iter()
        .map(|b| {
            let mut out = Vec::new();
            for s in &b.collision {
                let (v, t): (Vec<Point3<f64>>, Vec<[usize; 3]>) = match &s.geometry {
                    Geometry::Mesh { path, scale, .. } => {
                        let m = faultline_moments::load_mesh(path, scale).unwrap();
                        (m.vertices().to_vec(), m.triangles().to_vec())
                    }
                    Geometry::Box { size } => box_triangles(size),
                    other => panic!("the Panda has no {other:?}"),
                };
                for tri in t {
                    out.push([s.pose * v[tri[0]], s.pose * v[tri[1]], s.pose * v[tri[2]]]);
                }
            }
            out
        })
        .collect()
}

/// A box of full extents `size` centred on the origin as 8 vertices and 12 triangles.
pub fn box_triangles(size: &Vector3<f64>) -> (Vec<Point3<f64>>, Vec<[usize; 3]>) {
    let h = size / 2.0;
    let v: Vec<Point3<f64>> = (0..8)
        .map(|i| {
            Point3::new(
                if i & 1 == 0 { -h.x } else { h.x },
                if i & 2 == 0 { -h.y } else { h.y },
                if i & 4 == 0 { -h.z } else { h.z },
            )
        })
        .collect();
    let faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
    let t = faces.iter().flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]]).collect();
    (v, t)
}

/// Point p rotated by `angle` about the line through `a` along unit `u` (Rodrigues).
pub fn rotate(p: &Point3<f64>, a: &Point3<f64>, u: &Vector3<f64>, angle: f64) -> Point3<f64> {
    let v = p - a;
    let (s, c) = angle.sin_cos();
    a + v * c + u.cross(&v) * s + u * (u.dot(&v) * (1.0 - c))
}

/// The moving triangles (base frame) of joint `index`'s motion at fraction t, from the
/// link-frame triangles.
pub fn moving_triangles(
    tris: &[Vec<[Point3<f64>; 3]>],
    frames: &Frames,
    index: usize,
    q_error: f64,
    t: f64,
) -> Vec<[Point3<f64>; 3]> {
    let axis = frames.axes()[index];
    let (a, u) = (axis.point, axis.direction.into_inner());
    let mv = |p: Point3<f64>| match frames.kinds()[index] {
        JointKind::Revolute => rotate(&p, &a, &u, t * q_error),
        JointKind::Prismatic => p + u * (t * q_error),
    };
    let mut out = Vec::new();
    for k in index + 1..tris.len() {
        let pose = frames.link_poses()[k];
        for tri in &tris[k] {
            out.push([mv(pose * tri[0]), mv(pose * tri[1]), mv(pose * tri[2])]);
        }
    }
    out
}

/// Distance from p to the triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
pub fn point_triangle(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>, c: &Point3<f64>) -> f64 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return ap.norm();
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return bp.norm();
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (p - (a + ab * v)).norm();
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return cp.norm();
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (p - (a + ac * w)).norm();
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + (c - b) * w)).norm();
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    (p - (a + ab * v + ac * w)).norm()
}

/// The smallest of f over [0, 1]: `n` samples, then golden section (to 1e-12) around every
/// sample that is a local minimum; (value, t).
pub fn brute_min(f: &dyn Fn(f64) -> f64, n: usize) -> (f64, f64) {
    let v: Vec<f64> = (0..=n).map(|k| f(k as f64 / n as f64)).collect();
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..=n {
        let left = if k == 0 { f64::INFINITY } else { v[k - 1] };
        let right = if k == n { f64::INFINITY } else { v[k + 1] };
        if v[k] <= left && v[k] <= right {
            let (mut a, mut b) = (k.saturating_sub(1) as f64 / n as f64, ((k + 1).min(n)) as f64 / n as f64);
            let g = 0.5 * (5f64.sqrt() - 1.0);
            while b - a > 1e-12 {
                let (c, d) = (b - g * (b - a), a + g * (b - a));
                if f(c) < f(d) {
                    b = d;
                } else {
                    a = c;
                }
            }
            for (t, x) in [(k as f64 / n as f64, v[k]), (0.5 * (a + b), f(0.5 * (a + b)))] {
                if x < best.0 {
                    best = (x, t);
                }
            }
        }
    }
    best
}

/// The first t in [0, 1] where `signed` ≤ 0: `n` samples, then bisection to 1e-13.
pub fn brute_first_zero(signed: &dyn Fn(f64) -> f64, n: usize) -> Option<f64> {
    let mut prev = 0.0;
    for k in 1..=n {
        let t = k as f64 / n as f64;
        if signed(t) <= 0.0 {
            let (mut lo, mut hi) = (prev, t);
            while hi - lo > 1e-13 {
                let mid = 0.5 * (lo + hi);
                if signed(mid) <= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Some(hi);
        }
        prev = t;
    }
    None
}

/// Panda configurations: home and `n` seeded ones inside the limits.
pub fn configurations(robot: &Robot, n: usize) -> Vec<Vec<f64>> {
    let mut out = vec![robot.parse_q("home").unwrap()];
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..n {
        out.push(
            robot
                .chain
                .joints
                .iter()
                .map(|j| {
                    let l = j.limits.unwrap();
                    l.lower + (l.upper - l.lower) * (0.15 + 0.7 * next())
                })
                .collect(),
        );
    }
    out
}
