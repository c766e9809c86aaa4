use faultline_moments::{Cuboid, Primitive, Solid, Source, Sphere, TriangleMesh, Union};
use nalgebra::{Isometry3, Vector3};

use crate::common::{assert_close, qmc_solid, voxel_mesh, L_CELLS};

fn l_union(a: f64) -> Union {
    let centres: Vec<Vector3<f64>> = L_CELLS
        .iter()
        .map(|c| Vector3::new(c[0] as f64 + 0.5, c[1] as f64 + 0.5, c[2] as f64 + 0.5) * a)
        .collect();
    Union::cubes(a, &centres).unwrap()
}

/// The paper's L of four 0.06 m cubes: the union of cubes, the single non-convex L mesh
/// and quasi-Monte-Carlo agree.
#[test]
fn l_of_four_cubes() {
    let a = 0.06;
    let u = l_union(a);
    let exact = u.moments(1.0);
    assert!((exact.m - 4.0 * a.powi(3)).abs() < 1e-18);
    // centroid: x = (3·a/2 + 3a/2)/4, z = (a/2 + 3a/2 + 5a/2 + a/2)/4
    let c = exact.centroid().unwrap();
    assert!((c - Vector3::new(0.75 * a, 0.5 * a, 1.25 * a)).norm() < 1e-15);

    let (v, t) = voxel_mesh(&L_CELLS, a);
    let mesh = TriangleMesh::new(v, t).unwrap();
    let topo = mesh.welded().topology();
    assert!(topo.is_solid() && topo.shells == 1, "{topo:?}");
    let solid = Solid::new(&mesh).unwrap();
    assert_close(&solid.moments(1.0), &exact, 1e-13);

    let inside = |r: &Vector3<f64>| {
        let cell = [(r.x / a).floor() as i32, (r.y / a).floor() as i32, (r.z / a).floor() as i32];
        L_CELLS.contains(&cell)
    };
    let q = qmc_solid(inside, |_| 1.0, Vector3::zeros(), Vector3::new(2.0 * a, a, 3.0 * a), 300_000);
    assert_close(&q, &exact, 2e-3);
}

#[test]
fn union_transforms_like_its_parts() {
    let pose = Isometry3::new(Vector3::new(0.1, 0.2, 0.3), Vector3::new(0.3, -0.1, 0.7));
    let u = l_union(0.06);
    let moved = Union::new(
        u.parts
            .iter()
            .map(|p| match p {
                Primitive::Box(b) => Primitive::Box(b.with_pose(pose * b.pose).unwrap()),
                other => *other,
            })
            .collect(),
    );
    assert_close(&moved.moments(1.0), &u.moments(1.0).transformed(&pose), 1e-13);
}

#[test]
fn mixed_union_sums_parts() {
    let b = Cuboid::new(Vector3::repeat(0.1)).unwrap();
    let s = Sphere::new(0.05).unwrap().with_pose(Isometry3::translation(0.3, 0.0, 0.0)).unwrap();
    let u = Union::new(vec![Primitive::Box(b), Primitive::Sphere(s)]);
    assert_close(&u.moments(2.0), &(b.moments(2.0) + s.moments(2.0)), 1e-15);
}
