//! Shared test oracles: quasi-Monte-Carlo integration, tolerances, temp files.
#![allow(dead_code)]

use std::path::PathBuf;

use faultline_moments::Moments;
use nalgebra::{Matrix3, Point3, Vector3};

/// The i-th point of the Halton sequence in bases 2, 3, 5 (in [0, 1)³).
pub fn halton(i: u64) -> Vector3<f64> {
    let rad = |mut n: u64, b: u64| {
        let (mut f, mut r) = (1.0, 0.0);
        while n > 0 {
            f /= b as f64;
            r += f * (n % b) as f64;
            n /= b;
        }
        r
    };
    Vector3::new(rad(i + 1, 2), rad(i + 1, 3), rad(i + 1, 5))
}

/// Quasi-Monte-Carlo moments of the solid {r : inside(r)} ⊂ [lo, hi] under ρ(r), n samples.
pub fn qmc_solid(
    inside: impl Fn(&Vector3<f64>) -> bool,
    rho: impl Fn(&Vector3<f64>) -> f64,
    lo: Vector3<f64>,
    hi: Vector3<f64>,
    n: u64,
) -> Moments {
    let d = hi - lo;
    let cell = d.x * d.y * d.z / n as f64;
    let mut m = 0.0;
    let mut h = Vector3::zeros();
    let mut c = Matrix3::zeros();
    for i in 0..n {
        let r = lo + halton(i).component_mul(&d);
        if inside(&r) {
            let w = rho(&r) * cell;
            m += w;
            h += r * w;
            c += r * r.transpose() * w;
        }
    }
    Moments::from_second_moment(m, h, c)
}

/// Quasi-Monte-Carlo moments of a triangle set (area measure) under ρ(r).
pub fn qmc_triangles(tris: &[[Vector3<f64>; 3]], rho: impl Fn(&Vector3<f64>) -> f64, n: u64) -> Moments {
    let mut out = Moments::zero();
    for t in tris {
        let area = 0.5 * (t[1] - t[0]).cross(&(t[2] - t[0])).norm();
        let mut acc = Moments::zero();
        for i in 0..n {
            let s = halton(i);
            let (mut u, mut v) = (s.x, s.y);
            if u + v > 1.0 {
                u = 1.0 - u;
                v = 1.0 - v;
            }
            let r = t[0] + (t[1] - t[0]) * u + (t[2] - t[0]) * v;
            acc += Moments::point(rho(&r) * area / n as f64, r);
        }
        out += acc;
    }
    out
}

/// Quasi-Monte-Carlo moments of segments (length measure) under ρ(r).
pub fn qmc_segments(segs: &[[Vector3<f64>; 2]], rho: impl Fn(&Vector3<f64>) -> f64, n: u64) -> Moments {
    let mut out = Moments::zero();
    for [a, b] in segs {
        let l = (b - a).norm();
        for i in 0..n {
            let r = a + (b - a) * ((i as f64 + 0.5) / n as f64);
            out += Moments::point(rho(&r) * l / n as f64, r);
        }
    }
    out
}

/// Asserts two moments agree to `rel` (see `Moments::relative_difference`).
#[track_caller]
pub fn assert_close(a: &Moments, b: &Moments, rel: f64) {
    let d = a.relative_difference(b);
    assert!(d <= rel, "moments differ by {d:e} > {rel:e}:\n  {a:?}\n  {b:?}");
}

/// Relative difference of two scalars.
pub fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

/// Relative difference of two matrices (Frobenius).
pub fn rel_m(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).norm() / a.norm().max(b.norm()).max(f64::MIN_POSITIVE)
}

/// A fresh temporary directory for this test.
pub fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("faultline-moments-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// The repository root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A point as a vector.
pub fn v(p: &Point3<f64>) -> Vector3<f64> {
    p.coords
}

/// The boundary of a set of unit voxels (integer cells, scaled by `edge`) as triangles
/// (outward), only faces between a voxel and empty space: one closed shell per face-connected
/// set (non-convex sets included).
pub fn voxel_mesh(cells: &[[i32; 3]], edge: f64) -> (Vec<Point3<f64>>, Vec<[usize; 3]>) {
    let set: std::collections::HashSet<[i32; 3]> = cells.iter().copied().collect();
    let mut verts = Vec::new();
    let mut tris = Vec::new();
    for c in cells {
        for axis in 0..3 {
            for dir in [-1i32, 1] {
                let mut n = *c;
                n[axis] += dir;
                if set.contains(&n) {
                    continue;
                }
                // the face at c[axis] + (dir+1)/2 on `axis`, spanned by the other two axes
                let (u, w) = ((axis + 1) % 3, (axis + 2) % 3);
                let corner = |du: i32, dw: i32| {
                    let mut p = [c[0] as f64, c[1] as f64, c[2] as f64];
                    p[axis] += if dir > 0 { 1.0 } else { 0.0 };
                    p[u] += du as f64;
                    p[w] += dw as f64;
                    Point3::new(p[0] * edge, p[1] * edge, p[2] * edge)
                };
                let base = verts.len();
                verts.extend([corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)]);
                // (u, w, axis) is right-handed: u×w = +axis
                if dir > 0 {
                    tris.push([base, base + 1, base + 2]);
                    tris.push([base, base + 2, base + 3]);
                } else {
                    tris.push([base, base + 2, base + 1]);
                    tris.push([base, base + 3, base + 2]);
                }
            }
        }
    }
    (verts, tris)
}

/// The project's test L: four cubes of edge `a`, three stacked along z and one beside the
/// bottom along x (cells (0,0,0), (0,0,1), (0,0,2), (1,0,0)).
pub const L_CELLS: [[i32; 3]; 4] = [[0, 0, 0], [0, 0, 1], [0, 0, 2], [1, 0, 0]];
