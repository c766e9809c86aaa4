//! Tests of `src/hull.rs`: the parry3d convex hull adapter.

use faultline_moments::{convex_hull, Cuboid, MomentsError, Solid, Source, Sphere};
use nalgebra::{Point3, Vector3};

mod common;
use common::{assert_close, halton};

#[test]
fn hull_of_box_corners_and_inner_points_is_the_box() {
    let b = Cuboid::new(Vector3::new(0.3, 0.2, 0.1)).unwrap();
    let mut pts: Vec<Point3<f64>> = b.mesh().vertices().to_vec();
    pts.extend((0..200).map(|i| {
        Point3::from((halton(i) - Vector3::repeat(0.5)).component_mul(&Vector3::new(0.29, 0.19, 0.09)))
    }));
    let hull = convex_hull(&pts, "pts".as_ref()).unwrap();
    let s = Solid::new(&hull).unwrap();
    assert_close(&s.moments(1.0), &b.moments(1.0), 1e-12);
}

#[test]
fn hull_of_a_sphere_mesh_is_the_mesh() {
    let mesh = Sphere::new(0.5).unwrap().mesh(32);
    let direct = Solid::new(&mesh).unwrap().moments(1.0);
    let hull = Solid::new(&convex_hull(mesh.vertices(), "s".as_ref()).unwrap()).unwrap().moments(1.0);
    assert_close(&hull, &direct, 1e-12);
}

#[test]
fn degenerate_point_sets_are_errors() {
    let e = convex_hull(&[Point3::origin(), Point3::new(1.0, 0.0, 0.0)], "two".as_ref()).unwrap_err();
    assert!(matches!(
        e,
        MomentsError::Hull { problem: faultline_moments::HullProblem::TooFewPoints { count: 2 }, .. }
    ));
    let flat: Vec<Point3<f64>> = (0..20).map(|i| Point3::new(halton(i).x, halton(i).y, 0.0)).collect();
    // a flat hull has no volume: either the builder refuses it or the solid does
    match convex_hull(&flat, "flat".as_ref()) {
        Err(MomentsError::Hull { .. }) => {}
        Ok(h) => assert!(matches!(
            Solid::new(&h),
            Err(MomentsError::NoVolume { .. }) | Err(MomentsError::OpenMesh { .. })
        )),
        Err(e) => panic!("unexpected {e}"),
    }
}
