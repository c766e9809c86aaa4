//! Tests of `src/policy.rs`: what open, misoriented and non-manifold meshes become.

use faultline_moments::{
    Cuboid, MeshDefect, MeshNotice, MeshObject, MeshPolicy, MomentsError, Notice, Source, Surface,
    TriangleMesh,
};
use nalgebra::Vector3;

mod common;
use common::assert_close;

fn open_box() -> (Cuboid, TriangleMesh) {
    let b = Cuboid::new(Vector3::new(0.2, 0.3, 0.4)).unwrap();
    let m = b.mesh();
    (b, TriangleMesh::new(m.vertices().to_vec(), m.triangles()[2..].to_vec()).unwrap())
}

#[test]
fn policies_on_an_open_mesh() {
    let (b, open) = open_box();
    let path = "open_box.stl".as_ref();
    let mut notices = Vec::new();
    assert!(matches!(
        MeshObject::from_mesh(&open, MeshPolicy::Error, path, &mut notices),
        Err(MomentsError::OpenMesh { .. })
    ));
    assert!(notices.is_empty());

    let hull = MeshObject::from_mesh(&open, MeshPolicy::Hull, path, &mut notices).unwrap();
    assert!(matches!(hull, MeshObject::Solid(_)));
    assert_close(&hull.moments(1.0), &b.moments(1.0), 1e-12);
    assert!(
        matches!(&notices[0], Notice::Mesh {
            link: None, path, kind: MeshNotice::ConvexHull { defect: MeshDefect::Open { .. }, .. }
        } if path.ends_with("open_box.stl")),
        "{notices:?}"
    );
    let text = notices[0].to_string();
    assert!(text.starts_with("open_box.stl: mesh is open (") && text.contains("mesh policy hull"), "{text}");

    notices.clear();
    let surf = MeshObject::from_mesh(&open, MeshPolicy::Surface, path, &mut notices).unwrap();
    assert_close(&surf.moments(2.0), &Surface::new(open.welded()).moments(2.0), 1e-14);
    assert!(
        matches!(
            &notices[0],
            Notice::Mesh { kind: MeshNotice::Surface { defect: MeshDefect::Open { .. } }, .. }
        ),
        "{notices:?}"
    );
    assert!(notices[0].to_string().contains("mesh policy surface"));
    assert_eq!(MeshPolicy::default(), MeshPolicy::Hull);
}

#[test]
fn policies_on_a_misoriented_mesh() {
    let b = Cuboid::new(Vector3::repeat(1.0)).unwrap();
    let m = b.mesh();
    let mut t = m.triangles().to_vec();
    t[5] = [t[5][1], t[5][0], t[5][2]];
    let bad = TriangleMesh::new(m.vertices().to_vec(), t).unwrap();
    let mut notices = Vec::new();
    assert!(matches!(
        MeshObject::from_mesh(&bad, MeshPolicy::Error, "f".as_ref(), &mut notices),
        Err(MomentsError::NotOriented { .. })
    ));
    let hull = MeshObject::from_mesh(&bad, MeshPolicy::Hull, "f".as_ref(), &mut notices).unwrap();
    assert_close(&hull.moments(1.0), &b.moments(1.0), 1e-12);
    assert!(
        matches!(
            &notices[0],
            Notice::Mesh { kind: MeshNotice::ConvexHull { defect: MeshDefect::NotOriented { .. }, .. }, .. }
        ),
        "{notices:?}"
    );
    assert!(notices[0].to_string().contains("not consistently oriented"));
}

#[test]
fn closed_meshes_ignore_the_policy_and_degenerate_triangles_are_dropped() {
    let b = Cuboid::new(Vector3::repeat(1.0)).unwrap();
    let m = b.mesh();
    let mut t = m.triangles().to_vec();
    t.push([0, 0, 1]);
    let with_degenerate = TriangleMesh::new(m.vertices().to_vec(), t).unwrap();
    for policy in [MeshPolicy::Error, MeshPolicy::Hull, MeshPolicy::Surface] {
        let mut notices = Vec::new();
        let o = MeshObject::from_mesh(&with_degenerate, policy, "d".as_ref(), &mut notices).unwrap();
        assert!(matches!(o, MeshObject::Solid(_)));
        assert_close(&o.moments(1.0), &b.moments(1.0), 1e-14);
        assert!(notices.iter().any(|n| matches!(
            n,
            Notice::Mesh { kind: MeshNotice::DegenerateTrianglesDropped { count: 1 }, .. }
        )));
    }
    assert_eq!("surface".parse::<MeshPolicy>().unwrap(), MeshPolicy::Surface);
    assert!(
        matches!("nope".parse::<MeshPolicy>(), Err(MomentsError::UnknownMeshPolicy { text }) if text == "nope")
    );
}

mod random_meshes {
    use faultline_moments::{MeshObject, MeshPolicy, Source, TriangleMesh};
    use nalgebra::Point3;
    use proptest::prelude::*;

    fn coord() -> impl Strategy<Value = f64> {
        prop_oneof![-1.0..1.0f64, Just(0.0), Just(1e300), Just(-1e300), Just(1e-300), any::<f64>()]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

        /// Any vertices (huge, tiny, non-finite) and any indices: an error or moments, never a panic.
        #[test]
        fn never_panics(
            v in prop::collection::vec((coord(), coord(), coord()), 0..12),
            t in prop::collection::vec((0usize..14, 0usize..14, 0usize..14), 0..20),
        ) {
            let vertices = v.into_iter().map(|(x, y, z)| Point3::new(x, y, z)).collect();
            let triangles = t.into_iter().map(|(a, b, c)| [a, b, c]).collect();
            if let Ok(mesh) = TriangleMesh::new(vertices, triangles) {
                for policy in [MeshPolicy::Error, MeshPolicy::Hull, MeshPolicy::Surface] {
                    let _ = MeshObject::from_mesh(&mesh, policy, "random".as_ref(), &mut Vec::new()).map(|o| o.moments(1.0).principal());
                }
            }
        }
    }
}
