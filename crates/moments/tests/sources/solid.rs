use faultline_moments::{
    Cuboid, MeshNotice, MomentsError, Notice, Polynomial, Quadrature, ShellChange, Solid, Source,
    TriangleMesh,
};

fn shell_change(n: &Notice) -> Option<ShellChange> {
    match n {
        Notice::Mesh { kind: MeshNotice::Shell { change, .. }, .. } => Some(*change),
        _ => None,
    }
}
use nalgebra::{Isometry3, Point3, Vector3};

use crate::common::{assert_close, qmc_solid, voxel_mesh, L_CELLS};

fn tetra() -> TriangleMesh {
    let v = vec![
        Point3::origin(),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(0.0, 1.0, 0.0),
        Point3::new(0.0, 0.0, 1.0),
    ];
    TriangleMesh::new(v, vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]).unwrap()
}

#[test]
fn unit_tetrahedron_closed_form() {
    let m = Solid::new(&tetra()).unwrap().moments(1.0);
    // V = 1/6, centroid 1/4, ∫x² = 1/60, ∫xy = 1/120
    assert!((m.m - 1.0 / 6.0).abs() < 1e-15);
    assert!((m.h - Vector3::repeat(1.0 / 24.0)).norm() < 1e-15);
    let c = m.second_moment();
    assert!((c[(0, 0)] - 1.0 / 60.0).abs() < 1e-15 && (c[(0, 1)] - 1.0 / 120.0).abs() < 1e-15);
}

#[test]
fn translation_far_away_keeps_precision() {
    let b = Cuboid::new(Vector3::new(0.1, 0.2, 0.3))
        .unwrap()
        .with_pose(Isometry3::translation(1e3, -2e3, 5e2))
        .unwrap();
    let s = Solid::new(&b.mesh()).unwrap();
    // vertices at 1e3 m carry ~1e-13 m rounding on a 0.1 m box; an apex at the origin would lose ~1e-4
    assert_close(&s.moments(1.0), &b.moments(1.0), 1e-11);
}

#[test]
fn two_shells_are_summed_and_a_cavity_subtracted() {
    let a = Cuboid::new(Vector3::repeat(1.0)).unwrap();
    let b = a.with_pose(Isometry3::translation(3.0, 0.0, 0.0)).unwrap();
    let (s, notices) = Solid::from_mesh(&a.mesh().merged(&b.mesh()), "two.stl".as_ref()).unwrap();
    assert_close(&s.moments(1.0), &(a.moments(1.0) + b.moments(1.0)), 1e-14);
    assert!(notices
        .iter()
        .any(|n| matches!(n, Notice::Mesh { kind: MeshNotice::ShellsSummed { shells: 2 }, .. })));
    assert!(notices.iter().any(|n| n.to_string() == "two.stl: 2 closed shells, summed"), "{notices:?}");
    // an inward-facing small cube inside the big one is a cavity
    let inner = Cuboid::new(Vector3::repeat(0.5)).unwrap();
    let (hollow, notices) =
        Solid::from_mesh(&a.mesh().merged(&inner.mesh().flipped()), "hollow.stl".as_ref()).unwrap();
    assert_close(&hollow.moments(1.0), &(a.moments(1.0) - inner.moments(1.0)), 1e-14);
    assert!(notices.iter().any(|n| shell_change(n) == Some(ShellChange::KeptAsCavity)), "{notices:?}");
    // an inward-facing separate cube is reversed
    let (s, notices) = Solid::from_mesh(&a.mesh().merged(&b.mesh().flipped()), "rev.stl".as_ref()).unwrap();
    assert_close(&s.moments(1.0), &(a.moments(1.0) + b.moments(1.0)), 1e-14);
    assert!(notices.iter().any(|n| shell_change(n) == Some(ShellChange::Reversed)), "{notices:?}");
}

#[test]
fn non_convex_l_with_varying_density_matches_qmc() {
    let a = 0.06;
    let (v, t) = voxel_mesh(&L_CELLS, a);
    let solid = Solid::new(&TriangleMesh::new(v, t).unwrap()).unwrap();
    let rho = |r: &Point3<f64>| 1.0 + 5.0 * r.z + (10.0 * r.x).sin();
    let q = Quadrature::new(7, 1);
    let m = solid.moments_with(&rho, q).unwrap();
    let inside = |r: &Vector3<f64>| {
        let cell = [(r.x / a).floor() as i32, (r.y / a).floor() as i32, (r.z / a).floor() as i32];
        L_CELLS.contains(&cell)
    };
    let mc = qmc_solid(
        inside,
        |r| rho(&Point3::from(*r)),
        Vector3::zeros(),
        Vector3::new(2.0 * a, a, 3.0 * a),
        300_000,
    );
    assert_close(&m, &mc, 2e-3);
    // a polynomial weighting is exact on the fan of signed tetrahedra despite non-convexity
    let p = Polynomial::new(vec![(1.0, [0, 0, 0]), (2.0, [1, 1, 0]), (-3.0, [0, 0, 3])]);
    let exact_split = solid.moments_with(&p, Quadrature::new(5, 2)).unwrap();
    let exact = solid.moments_with(&p, Quadrature::for_density(&p)).unwrap();
    assert_close(&exact, &exact_split, 1e-12);
}

#[test]
fn open_and_flat_meshes_are_rejected() {
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let open = TriangleMesh::new(cube.vertices().to_vec(), cube.triangles()[2..].to_vec()).unwrap();
    assert!(matches!(Solid::new(&open), Err(MomentsError::OpenMesh { boundary_edges: 4, .. })));
    let mut tris = cube.triangles().to_vec();
    tris[0] = [tris[0][0], tris[0][2], tris[0][1]];
    let flipped = TriangleMesh::new(cube.vertices().to_vec(), tris).unwrap();
    assert!(matches!(Solid::new(&flipped), Err(MomentsError::NotOriented { .. })));
    let flat = TriangleMesh::new(
        vec![
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
        ],
        vec![[0, 1, 2], [1, 3, 2], [0, 2, 1], [1, 2, 3]],
    )
    .unwrap();
    assert!(matches!(Solid::new(&flat), Err(MomentsError::NoVolume { .. })));
    assert!(matches!(Solid::new(&TriangleMesh::default()), Err(MomentsError::NoVolume { .. })));
}

/// Cavities were decided by bounding boxes: an inward-oriented part lying in the notch of
/// an L (inside the L's box, outside the L) was subtracted as a cavity instead of being
/// reversed and added.
#[test]
fn an_inverted_part_beside_a_solid_is_not_a_cavity() {
    let a = 0.06;
    let (v, t) = voxel_mesh(&L_CELLS, a);
    let l = TriangleMesh::new(v, t).unwrap();
    let part = Cuboid::new(Vector3::repeat(0.2 * a))
        .unwrap()
        .with_pose(Isometry3::translation(1.5 * a, 0.5 * a, 2.0 * a))
        .unwrap();
    let (s, notices) =
        Solid::from_mesh(&l.clone().merged(&part.mesh().flipped()), "notch.stl".as_ref()).unwrap();
    let expect = Solid::new(&l).unwrap().moments(1.0) + part.moments(1.0);
    assert_close(&s.moments(1.0), &expect, 1e-12);
    assert!(notices.iter().any(|n| shell_change(n) == Some(ShellChange::Reversed)), "{notices:?}");
}

/// A hollow solid whose every triangle is reversed (outer shell inward, cavity outward) is
/// the same hollow solid, not the outer solid plus the cavity's volume.
#[test]
fn an_inverted_hollow_solid_keeps_its_cavity() {
    let outer = Cuboid::new(Vector3::repeat(1.0)).unwrap();
    let inner = Cuboid::new(Vector3::repeat(0.5)).unwrap();
    let hollow = outer.mesh().merged(&inner.mesh().flipped());
    let (s, notices) = Solid::from_mesh(&hollow.flipped(), "inverted.stl".as_ref()).unwrap();
    assert_close(&s.moments(1.0), &(outer.moments(1.0) - inner.moments(1.0)), 1e-14);
    assert!(
        notices.iter().any(|n| matches!(
            shell_change(n),
            Some(ShellChange::KeptAsCavity | ShellChange::ReversedIntoCavity)
        )),
        "{notices:?}"
    );
    // a solid inside the cavity (three nested shells, all reversed) is solid again
    let core = Cuboid::new(Vector3::repeat(0.2)).unwrap();
    let nested = hollow.clone().merged(&core.mesh());
    let expect = outer.moments(1.0) - inner.moments(1.0) + core.moments(1.0);
    let (s, _) = Solid::from_mesh(&nested, "nested.stl".as_ref()).unwrap();
    assert_close(&s.moments(1.0), &expect, 1e-14);
    let (s, _) = Solid::from_mesh(&nested.flipped(), "nested-inverted.stl".as_ref()).unwrap();
    assert_close(&s.moments(1.0), &expect, 1e-14);
}
