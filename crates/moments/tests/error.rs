//! Tests of `src/error.rs`: messages name what they are about.

use std::path::PathBuf;

use faultline_moments::MomentsError;

#[test]
fn messages_name_the_file_and_the_link() {
    let path = PathBuf::from("meshes/link3.stl");
    let inner = MomentsError::OpenMesh { path: path.clone(), boundary_edges: 7 };
    assert!(inner.to_string().contains("meshes/link3.stl") && inner.to_string().contains('7'));
    let outer = MomentsError::Link { index: 3, link: "panda_link3".into(), source: Box::new(inner) };
    let s = outer.to_string();
    assert!(s.contains("panda_link3") && s.contains("link3.stl"), "{s}");
    assert!(std::error::Error::source(&outer).is_some());
    let e = MomentsError::InvalidScale { path, scale: [1.0, 0.0, 1.0] };
    assert!(e.to_string().contains("scale"));
}

/// Without the `mesh-files` feature a mesh shape is a typed error naming the file.
#[cfg(not(feature = "mesh-files"))]
#[test]
fn mesh_shapes_need_the_mesh_files_feature() {
    use faultline_kinematics::{Geometry, Shape};
    use faultline_moments::{shape_moments, MeshCache, MeshPolicy};
    let shape = Shape {
        pose: nalgebra::Isometry3::identity(),
        geometry: Geometry::Mesh {
            path: PathBuf::from("meshes/a.stl"),
            uri: "meshes/a.stl".into(),
            scale: nalgebra::Vector3::repeat(1.0),
        },
        density: None,
    };
    let e = shape_moments(&shape, MeshPolicy::Hull, &mut MeshCache::default(), &mut Vec::new()).unwrap_err();
    assert!(
        matches!(&e, MomentsError::MeshFilesDisabled { path } if path == &PathBuf::from("meshes/a.stl")),
        "{e}"
    );
}
