//! Tests of `src/mesh.rs`: welding, topology, shells, scaling.

use faultline_moments::{Cuboid, MomentsError, TriangleMesh};
use nalgebra::{Point3, Vector3};

#[test]
fn welding_merges_coincident_vertices() {
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    // a triangle soup (3 vertices per triangle), as STL stores it
    let v: Vec<Point3<f64>> = cube.triangles().iter().flat_map(|t| t.map(|i| cube.vertices()[i])).collect();
    let soup = TriangleMesh::new(v, (0..12).map(|i| [3 * i, 3 * i + 1, 3 * i + 2]).collect()).unwrap();
    let topo = soup.topology();
    assert_eq!(topo.boundary_edges, 36);
    let w = soup.welded();
    assert_eq!(w.vertices().len(), 8);
    let topo = w.topology();
    assert!(topo.is_solid() && topo.shells == 1, "{topo:?}");
}

#[test]
fn topology_counts_problems() {
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let open = TriangleMesh::new(cube.vertices().to_vec(), cube.triangles()[1..].to_vec()).unwrap();
    assert_eq!(open.topology().boundary_edges, 3);
    let mut t = cube.triangles().to_vec();
    t[0].swap(1, 2);
    let bad = TriangleMesh::new(cube.vertices().to_vec(), t).unwrap();
    assert_eq!(bad.topology().misoriented_edges, 3);
    let two = cube.clone().merged(&cube.transformed(&nalgebra::Isometry3::translation(5.0, 0.0, 0.0)));
    assert_eq!(two.topology().shells, 2);
    assert!(cube.flipped().topology().is_solid());
}

#[test]
fn construction_checks_indices_and_values() {
    let e = TriangleMesh::new(vec![Point3::origin()], vec![[0, 1, 2]]).unwrap_err();
    assert!(matches!(e, MomentsError::IndexOutOfRange { index: 1, len: 1, .. }));
    let e = TriangleMesh::new(vec![Point3::new(f64::NAN, 0.0, 0.0)], vec![]).unwrap_err();
    assert!(matches!(
        e,
        MomentsError::NoVolume { reason: faultline_moments::NoVolumeReason::NonFiniteVertex { .. }, .. }
    ));
    assert!(TriangleMesh::default().is_empty());
    assert_eq!(TriangleMesh::default().diagonal(), 0.0);
    assert!(TriangleMesh::default().bounds().is_none());
}

#[test]
fn scaling_and_flatness() {
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let s = cube.scaled(&Vector3::new(2.0, 3.0, 4.0));
    let (lo, hi) = s.bounds().unwrap();
    assert_eq!(hi - lo, Vector3::new(2.0, 3.0, 4.0));
    assert!(!cube.is_flat());
    assert!(cube.scaled(&Vector3::new(1.0, 1.0, 0.0)).is_flat());
    // mirroring keeps the orientation outward
    let m = cube.scaled(&Vector3::new(-1.0, 1.0, 1.0));
    assert!(faultline_moments::Solid::from_mesh(&m, "m".as_ref()).unwrap().1.is_empty());
}

/// Regression: a mesh built in memory was called `<memory>` in errors, as if it were a
/// file of that name. Unnamed it is described as what it is; a robot file's `triangles`
/// object is named as that object (the link is added by the caller).
#[test]
fn an_in_memory_mesh_is_not_called_memory_in_errors() {
    let e = TriangleMesh::new(vec![Point3::origin()], vec![[0, 1, 2]]).unwrap_err().to_string();
    assert_eq!(
        e,
        "mesh given as vertices and triangles: triangle 0 refers to vertex 1, but there are only 1 vertices"
    );
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let open = TriangleMesh::new(cube.vertices().to_vec(), cube.triangles()[1..].to_vec()).unwrap();
    let e = faultline_moments::Solid::new(&open).unwrap_err().to_string();
    assert!(e.starts_with(TriangleMesh::UNNAMED) && !e.contains("<memory>"), "{e}");
    let shape = faultline_kinematics::Shape {
        pose: nalgebra::Isometry3::identity(),
        geometry: faultline_kinematics::Geometry::Triangles {
            vertices: vec![Point3::origin()],
            triangles: vec![[0, 0, 3]],
        },
        density: None,
    };
    let mut cache = faultline_moments::MeshCache::default();
    let policy = faultline_moments::MeshPolicy::Hull;
    let e = faultline_moments::shape_moments(&shape, policy, &mut cache, &mut Vec::new()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "`triangles` object: triangle 0 refers to vertex 3, but there are only 1 vertices"
    );
}
