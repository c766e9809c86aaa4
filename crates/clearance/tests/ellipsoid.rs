//! The ellipsoid's triangle surface (parry has no ellipsoid): it contains the ellipsoid —
//! every densely sampled surface point lies on the inner side of every face — and is no more
//! than 1 % larger (every vertex within 1.01 of the ellipsoid's own "radius").

use faultline_clearance::ellipsoid_surface;
use nalgebra::{Point3, Vector3};

#[test]
fn the_surface_contains_the_ellipsoid_and_stays_within_one_percent() {
    for radii in [Vector3::new(1.0, 1.0, 1.0), Vector3::new(0.3, 0.1, 0.05), Vector3::new(0.02, 0.5, 0.2)] {
        let (v, t) = ellipsoid_surface(&radii);
        // faces with outward normals (the mesh is star-shaped about the centre)
        let faces: Vec<(Point3<f64>, Vector3<f64>)> = t
            .iter()
            .map(|f| {
                let (a, b, c) = (v[f[0] as usize], v[f[1] as usize], v[f[2] as usize]);
                let mut n = (b - a).cross(&(c - a)).normalize();
                if n.dot(&(a.coords + b.coords + c.coords)) < 0.0 {
                    n = -n;
                }
                (a, n)
            })
            .collect();
        let scale = radii.max();
        for i in 0..=200 {
            let theta = std::f64::consts::PI * i as f64 / 200.0;
            for j in 0..400 {
                let phi = std::f64::consts::TAU * j as f64 / 400.0;
                let p = Point3::new(
                    radii.x * theta.sin() * phi.cos(),
                    radii.y * theta.sin() * phi.sin(),
                    radii.z * theta.cos(),
                );
                for (a, n) in &faces {
                    assert!(n.dot(&(p - a)) <= 1e-12 * scale, "{radii:?}: {p:?} outside a face");
                }
            }
        }
        for p in &v {
            let r = ((p.x / radii.x).powi(2) + (p.y / radii.y).powi(2) + (p.z / radii.z).powi(2)).sqrt();
            assert!((1.0..=1.01).contains(&r), "{radii:?}: a vertex at {r} of the ellipsoid");
        }
    }
}
