//! Tests of `src/load.rs`: STL (ASCII, binary), OBJ and COLLADA files, scale, welding,
//! several shells, and every kind of bad input (each asserting its error kind); random
//! bytes never panic.

use std::path::Path;

use faultline_moments::{
    load_mesh, load_mesh_object, parse_mesh, ColladaProblem, Cuboid, MeshNotice, MeshObject, MeshPolicy,
    MomentsError, NoVolumeReason, Notice, Source, TriangleMesh,
};
use nalgebra::{Isometry3, Point3, Vector3};
use proptest::prelude::*;

mod common;
use common::{assert_close, temp_dir};

fn tris(mesh: &TriangleMesh) -> Vec<[Point3<f64>; 3]> {
    let v = mesh.vertices();
    mesh.triangles().iter().map(|t| [v[t[0]], v[t[1]], v[t[2]]]).collect()
}

fn ascii_stl(t: &[[Point3<f64>; 3]]) -> String {
    let mut s = String::from("solid test\n");
    for f in t {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for p in f {
            s += &format!("      vertex {:e} {:e} {:e}\n", p.x, p.y, p.z);
        }
        s += "    endloop\n  endfacet\n";
    }
    s + "endsolid test\n"
}

fn binary_stl(t: &[[Point3<f64>; 3]]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&(t.len() as u32).to_le_bytes());
    for f in t {
        b.extend_from_slice(&[0u8; 12]);
        for p in f {
            for c in [p.x, p.y, p.z] {
                b.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        b.extend_from_slice(&[0u8; 2]);
    }
    b
}

fn obj(mesh: &TriangleMesh) -> String {
    let mut s = String::from("# test\no cube\n");
    for p in mesh.vertices() {
        s += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    for t in mesh.triangles() {
        s += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s
}

fn dae(mesh: &TriangleMesh, unit: f64) -> String {
    dae_scene(mesh, unit, r##"<node id="n" name="n"><instance_geometry url="#m"/></node>"##, "")
}

/// A COLLADA file holding `mesh` as geometry `m`, with `<unit meter>` = `unit`, the visual
/// scene's nodes `nodes` and `<library_nodes>` holding `library`.
fn dae_scene(mesh: &TriangleMesh, unit: f64, nodes: &str, library: &str) -> String {
    let pos: Vec<String> =
        mesh.vertices().iter().flat_map(|p| [p.x, p.y, p.z]).map(|c| c.to_string()).collect();
    let idx: Vec<String> = mesh.triangles().iter().flatten().map(|i| i.to_string()).collect();
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter="{unit}"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="m" name="m"><mesh>
      <source id="m-pos">
        <float_array id="m-pos-array" count="{n3}">{pos}</float_array>
        <technique_common><accessor source="#m-pos-array" count="{n}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="m-vtx"><input semantic="POSITION" source="#m-pos"/></vertices>
      <triangles count="{nt}"><input semantic="VERTEX" source="#m-vtx" offset="0"/><p>{idx}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_nodes>{library}</library_nodes>
  <library_visual_scenes><visual_scene id="s">{nodes}</visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"##,
        n3 = pos.len(),
        n = mesh.vertices().len(),
        nt = mesh.triangles().len(),
        pos = pos.join(" "),
        idx = idx.join(" ")
    )
}

fn test_box() -> Cuboid {
    Cuboid::new(Vector3::new(0.2, 0.3, 0.5))
        .unwrap()
        .with_pose(Isometry3::new(Vector3::new(0.1, -0.05, 0.2), Vector3::new(0.2, 0.1, -0.3)))
        .unwrap()
}

fn solid_of(
    path: &Path,
    scale: Vector3<f64>,
    policy: MeshPolicy,
) -> Result<(MeshObject, Vec<Notice>), MomentsError> {
    let mut notices = Vec::new();
    load_mesh_object(path, &scale, policy, &mut notices).map(|o| (o, notices))
}

#[test]
fn every_format_reads_the_same_box() {
    let dir = temp_dir("formats");
    let b = test_box();
    let mesh = b.mesh();
    let t = tris(&mesh);
    let files = [
        ("ascii.stl", ascii_stl(&t).into_bytes()),
        ("binary.STL", binary_stl(&t)),
        ("cube.obj", obj(&mesh).into_bytes()),
        ("cube.dae", dae(&mesh, 1.0).into_bytes()),
    ];
    for (name, bytes) in files {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        let loaded = load_mesh(&path, &Vector3::repeat(1.0)).unwrap();
        // STL stores 3 vertices per triangle: welding merges them back to the 8 corners
        assert_eq!(loaded.vertices().len(), 8, "{name}");
        assert!(loaded.topology().is_solid(), "{name}");
        let (obj, notices) = solid_of(&path, Vector3::repeat(1.0), MeshPolicy::Error).unwrap();
        assert!(notices.is_empty(), "{name}: {notices:?}");
        // f32 storage: 1e-7 relative
        assert_close(&obj.moments(1.0), &b.moments(1.0), 3e-7);
    }
}

#[test]
fn scale_is_applied_per_axis_and_mirrors_stay_outward() {
    let dir = temp_dir("scale");
    let b = Cuboid::new(Vector3::new(1.0, 1.0, 1.0)).unwrap();
    let path = dir.join("unit.stl");
    std::fs::write(&path, binary_stl(&tris(&b.mesh()))).unwrap();
    let s = Vector3::new(0.1, 0.2, 0.3);
    let (obj, _) = solid_of(&path, s, MeshPolicy::Error).unwrap();
    assert_close(&obj.moments(1.0), &Cuboid::new(s).unwrap().moments(1.0), 1e-7);
    let (mirrored, _) = solid_of(&path, Vector3::new(-0.1, 0.2, 0.3), MeshPolicy::Error).unwrap();
    assert!((mirrored.moments(1.0).m - 0.006).abs() < 1e-9);
    // COLLADA's <unit meter> is honoured
    let dae_path = dir.join("mm.dae");
    std::fs::write(&dae_path, dae(&Cuboid::new(Vector3::repeat(100.0)).unwrap().mesh(), 0.001)).unwrap();
    let (mm, _) = solid_of(&dae_path, Vector3::repeat(1.0), MeshPolicy::Error).unwrap();
    assert!((mm.moments(1.0).m - 1e-3).abs() < 1e-9, "{}", mm.moments(1.0).m);
}

/// The moments of a COLLADA file's text, read as a solid (it must be closed and oriented).
fn dae_moments(text: &str) -> faultline_moments::Moments {
    let mesh = parse_mesh(text.as_bytes(), "scene.dae".as_ref(), &Vector3::repeat(1.0)).unwrap();
    let obj = MeshObject::from_mesh(&mesh, MeshPolicy::Error, "scene.dae".as_ref(), &mut Vec::new()).unwrap();
    obj.moments(1.0)
}

/// A 100 mm cube with a corner at the origin, in millimetres (unit 0.001).
fn mm_cube() -> TriangleMesh {
    Cuboid::new(Vector3::repeat(100.0))
        .unwrap()
        .with_pose(Isometry3::translation(50.0, 50.0, 50.0))
        .unwrap()
        .mesh()
}

/// mesh-loader applied `<unit meter>` to the vertices only: node translations stayed in
/// file units (a 1000 mm offset became 1000 m).
#[test]
fn collada_unit_scales_node_translations_too() {
    let nodes = r##"<node id="a"><translate>1000 0 0</translate><instance_geometry url="#m"/></node>"##;
    let m = dae_moments(&dae_scene(&mm_cube(), 0.001, nodes, ""));
    assert!((m.m - 1e-3).abs() < 1e-12, "{}", m.m);
    assert!((m.centroid().unwrap() - Vector3::new(1.05, 0.05, 0.05)).norm() < 1e-9, "{:?}", m.centroid());
}

/// mesh-loader composed nested nodes child-first (child · parent): a child translated in a
/// rotated parent was translated in the unrotated frame.
#[test]
fn collada_nested_nodes_compose_parent_first() {
    let nodes = r##"<node id="a"><rotate>0 0 1 90</rotate>
        <node id="b"><translate>1000 0 0</translate><instance_geometry url="#m"/></node></node>"##;
    let m = dae_moments(&dae_scene(&mm_cube(), 0.001, nodes, ""));
    // Rz(90°) · (1.05, 0.05, 0.05)
    assert!((m.centroid().unwrap() - Vector3::new(-0.05, 1.05, 0.05)).norm() < 1e-9, "{:?}", m.centroid());
}

/// mesh-loader dropped every placement within 0.01 of the identity matrix (the Panda's
/// link4.dae places its parts 3 mm along y).
#[test]
fn collada_small_node_offsets_are_kept() {
    let cube = Cuboid::new(Vector3::repeat(0.1)).unwrap().mesh();
    let nodes = r##"<node id="a"><matrix sid="transform">1 0 0 0 0 1 0 0.003 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#m"/></node>"##;
    let m = dae_moments(&dae_scene(&cube, 1.0, nodes, ""));
    assert!((m.centroid().unwrap() - Vector3::new(0.0, 0.003, 0.0)).norm() < 1e-9, "{:?}", m.centroid());

    // the vendored Panda link4.dae: every vertex 3 mm along y from its raw geometry
    let path = common::repo()
        .join("fixtures/robots/panda/example-robot-data/robots/panda_description/meshes/visual/link4.dae");
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(
        text.matches("<matrix sid=\"transform\">1 0 0 0 0 1 0 0.003 0 0 1 0 0 0 0 1</matrix>").count(),
        4
    );
    let raw_text = format!("{}</COLLADA>", &text[..text.find("<library_visual_scenes").unwrap()]);
    let raw = mesh_loader::collada::from_str(&raw_text).unwrap();
    let lowest_y =
        raw.meshes.iter().flat_map(|m| &m.vertices).map(|v| f64::from(v[1])).fold(f64::INFINITY, f64::min);
    let loaded = load_mesh(&path, &Vector3::repeat(1.0)).unwrap();
    let loaded_y = loaded.vertices().iter().map(|v| v.y).fold(f64::INFINITY, f64::min);
    assert!((loaded_y - (lowest_y + 0.003)).abs() < 1e-9, "{loaded_y} vs {lowest_y} + 0.003");
}

/// mesh-loader kept one placement per geometry and ignored `<instance_node>`: a geometry
/// used twice counted once.
#[test]
fn collada_every_instance_counts() {
    let cube = Cuboid::new(Vector3::repeat(0.1)).unwrap().mesh();
    let one = Cuboid::new(Vector3::repeat(0.1)).unwrap().moments(1.0);
    let nodes = r##"<node id="a"><instance_geometry url="#m"/></node>
        <node id="b"><translate>1 0 0</translate><instance_geometry url="#m"/></node>
        <node id="c"><translate>0 2 0</translate><instance_node url="#lib"/></node>"##;
    let library = r##"<node id="lib"><translate>0 0 3</translate><instance_geometry url="#m"/></node>"##;
    let m = dae_moments(&dae_scene(&cube, 1.0, nodes, library));
    let expect = one
        + one.transformed(&Isometry3::translation(1.0, 0.0, 0.0))
        + one.transformed(&Isometry3::translation(0.0, 2.0, 3.0));
    assert_close(&m, &expect, 1e-7);
    // a cyclic <instance_node> is a parse error, not a hang
    let cyclic = r##"<node id="c"><instance_node url="#c"/></node>"##;
    let e = parse_mesh(dae_scene(&cube, 1.0, cyclic, "").as_bytes(), "c.dae".as_ref(), &Vector3::repeat(1.0));
    assert!(
        matches!(e, Err(MomentsError::Collada { problem: ColladaProblem::NodesTooDeep { .. }, .. })),
        "{e:?}"
    );
}

/// `<up_axis>` is ignored, as RViz and MoveIt ignore it: coordinates are read as they are.
#[test]
fn collada_up_axis_is_ignored_as_in_ros() {
    let b = test_box();
    let z_up = dae_moments(&dae(&b.mesh(), 1.0));
    let y_up =
        dae_moments(&dae(&b.mesh(), 1.0).replace("<up_axis>Z_UP</up_axis>", "<up_axis>Y_UP</up_axis>"));
    assert_eq!(z_up, y_up);
}

/// A mirroring node placement keeps the triangles outward-oriented (no shell needs
/// reversing).
#[test]
fn collada_mirroring_node_stays_outward() {
    let b = test_box();
    let nodes = r##"<node id="a"><scale>-1 1 1</scale><instance_geometry url="#m"/></node>"##;
    let text = dae_scene(&b.mesh(), 1.0, nodes, "");
    let mesh = parse_mesh(text.as_bytes(), "mirror.dae".as_ref(), &Vector3::repeat(1.0)).unwrap();
    let mut notices = Vec::new();
    let obj = MeshObject::from_mesh(&mesh, MeshPolicy::Error, "mirror.dae".as_ref(), &mut notices).unwrap();
    assert!(notices.is_empty(), "{notices:?}");
    assert!((obj.moments(1.0).m - b.moments(1.0).m).abs() < 1e-7);
}

#[test]
fn several_shells_in_one_file_are_summed() {
    let dir = temp_dir("shells");
    let a = test_box();
    let b =
        Cuboid::new(Vector3::repeat(0.1)).unwrap().with_pose(Isometry3::translation(1.0, 1.0, 1.0)).unwrap();
    let mut t = tris(&a.mesh());
    t.extend(tris(&b.mesh()));
    let path = dir.join("two.stl");
    std::fs::write(&path, ascii_stl(&t)).unwrap();
    let (obj, notices) = solid_of(&path, Vector3::repeat(1.0), MeshPolicy::Error).unwrap();
    assert_close(&obj.moments(1.0), &(a.moments(1.0) + b.moments(1.0)), 3e-7);
    assert!(
        notices
            .iter()
            .any(|n| matches!(n, Notice::Mesh { path: p, kind: MeshNotice::ShellsSummed { shells: 2 }, .. }
            if p.ends_with("two.stl"))),
        "{notices:?}"
    );
}

#[test]
fn a_huge_mesh_is_reported_as_likely_millimetres() {
    let dir = temp_dir("mm");
    let path = dir.join("mm.stl");
    std::fs::write(&path, binary_stl(&tris(&Cuboid::new(Vector3::repeat(100.0)).unwrap().mesh()))).unwrap();
    let (_, notices) = solid_of(&path, Vector3::repeat(1.0), MeshPolicy::Error).unwrap();
    assert!(
        notices
            .iter()
            .any(|n| matches!(n, Notice::Mesh { path: p, kind: MeshNotice::LikelyMillimetres { .. }, .. }
            if p.ends_with("mm.stl"))),
        "{notices:?}"
    );
    assert!(notices.iter().any(|n| n.to_string().contains("likely in millimetres")), "{notices:?}");
    let (_, notices) = solid_of(&path, Vector3::repeat(0.001), MeshPolicy::Error).unwrap();
    assert!(notices.is_empty());
}

#[test]
fn bad_inputs_are_typed_errors_naming_the_file() {
    let dir = temp_dir("bad");
    let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
    let t = tris(&cube);
    let write = |name: &str, bytes: &[u8]| {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    let one = Vector3::repeat(1.0);

    let open = write("open.stl", ascii_stl(&t[1..]).as_bytes());
    let e = solid_of(&open, one, MeshPolicy::Error).unwrap_err();
    assert!(matches!(&e, MomentsError::OpenMesh { path, boundary_edges: 3 } if path == &open), "{e}");

    let mut f = t.clone();
    f[0].swap(1, 2);
    let flipped = write("flipped.stl", &binary_stl(&f));
    let e = solid_of(&flipped, one, MeshPolicy::Error).unwrap_err();
    assert!(matches!(&e, MomentsError::NotOriented { path, .. } if path == &flipped), "{e}");

    let mut d = t.clone();
    d.push(t[0]);
    let doubled = write("doubled.stl", &binary_stl(&d));
    assert!(matches!(solid_of(&doubled, one, MeshPolicy::Error), Err(MomentsError::NonManifold { .. })));

    for (name, bytes) in [("empty.stl", &b""[..]), ("blank.obj", &b"\n\n  \n"[..])] {
        let p = write(name, bytes);
        let e = solid_of(&p, one, MeshPolicy::Hull).unwrap_err();
        assert!(
            matches!(&e, MomentsError::NoVolume { path, reason: NoVolumeReason::EmptyFile } if path == &p),
            "{name}: {e}"
        );
        assert!(e.to_string().contains(name));
    }

    let garbage: Vec<u8> = (0..1000u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8).collect();
    for name in ["garbage.stl", "garbage.dae", "garbage.bin"] {
        let p = write(name, &garbage);
        let e = solid_of(&p, one, MeshPolicy::Hull).unwrap_err();
        assert!(
            matches!(&e, MomentsError::MeshParse { path, .. } | MomentsError::NotText { path }
                | MomentsError::StlLength { path, .. } | MomentsError::UnsupportedFormat { path, .. }
                | MomentsError::Collada { path, problem: ColladaProblem::Xml(_) } if path == &p),
            "{name}: {e}"
        );
    }

    let mut n = t.clone();
    n[3][1].x = f64::NAN;
    let nan = write("nan.stl", &binary_stl(&n));
    let e = solid_of(&nan, one, MeshPolicy::Surface).unwrap_err();
    assert!(
        matches!(&e, MomentsError::NoVolume { path, reason: NoVolumeReason::NonFiniteVertex { .. } } if path == &nan),
        "{e}"
    );

    let good = write("good.stl", &binary_stl(&t));
    for s in
        [Vector3::new(1.0, 0.0, 1.0), Vector3::new(f64::NAN, 1.0, 1.0), Vector3::new(1.0, 1.0, f64::INFINITY)]
    {
        let e = solid_of(&good, s, MeshPolicy::Hull).unwrap_err();
        assert!(matches!(&e, MomentsError::InvalidScale { path, .. } if path == &good), "{e}");
    }

    // all coplanar: an error whatever the policy, even as a surface
    let flat = [
        [Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
        [Point3::new(1.0, 0.0, 0.0), Point3::new(1.0, 1.0, 0.0), Point3::new(0.0, 1.0, 0.0)],
    ];
    let flat_path = write("flat.stl", ascii_stl(&flat).as_bytes());
    for policy in [MeshPolicy::Error, MeshPolicy::Hull, MeshPolicy::Surface] {
        assert!(
            matches!(
                solid_of(&flat_path, one, policy),
                Err(MomentsError::NoVolume { reason: NoVolumeReason::Flat, .. })
            ),
            "{policy:?}"
        );
    }

    let missing = dir.join("missing.stl");
    assert!(matches!(solid_of(&missing, one, MeshPolicy::Hull), Err(MomentsError::Io { .. })));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// Random bytes (plain, or behind each format's magic) never panic any loader.
    /// Random XML-like text inside a COLLADA root never panics the scene reader.
    #[test]
    fn random_collada_markup_never_panics(body in "[<>/=\"' a-z0-9#:!?-]{0,300}") {
        let text = format!("<COLLADA version=\"1.4.1\">{body}</COLLADA>");
        let _ = parse_mesh(text.as_bytes(), Path::new("r.dae"), &Vector3::repeat(1.0));
        let nodes = format!("<node id=\"n\">{body}<instance_geometry url=\"#m\"/></node>");
        let cube = Cuboid::new(Vector3::repeat(1.0)).unwrap().mesh();
        let _ = parse_mesh(dae_scene(&cube, 1.0, &nodes, "").as_bytes(), Path::new("r.dae"), &Vector3::repeat(1.0));
    }

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..600), prefix in 0usize..5, ext in 0usize..5) {
        let prefixes: [&[u8]; 5] = [b"", b"solid x\n facet normal 0 0 0\n outer loop\n vertex ", b"<COLLADA version=\"1.4.1\"><library_geometries>", b"v 0 0 0\nv 1 0 0\nf 1 2 ", &[0u8; 80]];
        let exts = ["a.stl", "a.STL", "a.obj", "a.dae", "a.xyz"];
        let mut data = prefixes[prefix].to_vec();
        data.extend_from_slice(&bytes);
        let path = Path::new(exts[ext]);
        if let Ok(mesh) = parse_mesh(&data, path, &Vector3::repeat(1.0)) {
            for policy in [MeshPolicy::Error, MeshPolicy::Hull, MeshPolicy::Surface] {
                let _ = MeshObject::from_mesh(&mesh, policy, path, &mut Vec::new()).map(|o| o.moments(1.0));
            }
        }
    }
}

/// Each format's box file (ASCII and binary STL, OBJ, COLLADA) with one to three bytes
/// flipped, inserted or deleted (a seeded generator, 100 files per format) never panics
/// the loader or the mesh objects built from it; a file that loads goes on through every
/// mesh policy. The mutations that still load are counted (11, 24, 17 and 11 of 100 with
/// this seed; mesh-loader's own COLLADA panics are caught as errors) and at least 7, 15,
/// 11 and 4 must (half of what an earlier generator's mutations loaded), so the code past
/// the first syntax check is reached.
#[test]
fn mutated_box_files_never_panic() {
    let b = test_box();
    let mesh = b.mesh();
    let t = tris(&mesh);
    let files = [
        ("a.stl", ascii_stl(&t).into_bytes(), 7),
        ("b.stl", binary_stl(&t), 15),
        ("c.obj", obj(&mesh).into_bytes(), 11),
        ("d.dae", dae(&mesh, 1.0).into_bytes(), 4),
    ];
    // The workspace's seeded generator; an index below `bound` from its top bits.
    let mut rng = faultline_kinematics::rng::SeededRng::splitmix(0x2545_f491_4f6c_dd1d);
    let mut next = |bound: usize| ((rng.next_u64() >> 33) as usize) % bound.max(1);
    for (name, good, min) in files {
        let mut loaded = 0;
        for _ in 0..100 {
            let mut data = good.clone();
            for _ in 0..1 + next(3) {
                let at = next(data.len() + 1);
                let byte = 1 + next(255) as u8;
                match next(3) {
                    0 if at < data.len() => data[at] ^= byte,
                    1 => data.insert(at, byte),
                    _ if at < data.len() => {
                        data.remove(at);
                    }
                    _ => data.push(byte),
                }
            }
            let path = Path::new(name);
            if let Ok(mesh) = parse_mesh(&data, path, &Vector3::repeat(1.0)) {
                loaded += 1;
                for policy in [MeshPolicy::Error, MeshPolicy::Hull, MeshPolicy::Surface] {
                    let _ =
                        MeshObject::from_mesh(&mesh, policy, path, &mut Vec::new()).map(|o| o.moments(1.0));
                }
            }
        }
        println!("{name}: {loaded} of 100 mutated files load");
        assert!(loaded >= min, "{name}: only {loaded} of 100 mutated files load (minimum {min})");
    }
}

#[test]
fn panda_visual_collada_loads() {
    let path = common::repo()
        .join("fixtures/robots/panda/example-robot-data/robots/panda_description/meshes/visual/link1.dae");
    let mesh = load_mesh(&path, &Vector3::repeat(1.0)).unwrap();
    assert!(mesh.triangles().len() > 100);
    let (obj, notices) = solid_of(&path, Vector3::repeat(1.0), MeshPolicy::Hull).unwrap();
    let m = obj.moments(1.0);
    // trimesh 4.5.3 on the same file (fixtures/reference/trimesh_visual_reference.py):
    // the volume (to 1e-9) and centroid (to 1e-8 m, float32 vertex round-off in the sums)
    // of the placed, concatenated COLLADA scene.
    let text =
        std::fs::read_to_string(common::repo().join("fixtures/reference/panda_visual_trimesh.json")).unwrap();
    let reference: serde_json::Value = serde_json::from_str(&text).unwrap();
    let volume = reference["volume"].as_f64().unwrap();
    assert_eq!(mesh.triangles().len() as u64, reference["faces"].as_u64().unwrap());
    assert!((m.m - volume).abs() <= 1e-9 * volume, "{} vs trimesh {volume} {notices:?}", m.m);
    let c = m.h / m.m;
    for (k, want) in reference["center_mass"].as_array().unwrap().iter().enumerate() {
        assert!((c[k] - want.as_f64().unwrap()).abs() < 1e-8, "centroid {k}: {} vs {want}", c[k]);
    }
    println!("visual link1.dae: {} triangles, m = {:.6e}, {notices:?}", mesh.triangles().len(), m.m);
}

/// mesh-loader parses COLLADA recursively, so a deeply nested file used to overflow the
/// stack and abort the process; it is now a typed parse error naming the file.
#[test]
fn deeply_nested_collada_is_an_error_not_a_stack_overflow() {
    let depth = 40_000;
    let text = format!(
        "<COLLADA version=\"1.4.1\"><library_geometries>{}{}</library_geometries></COLLADA>",
        "<extra>".repeat(depth),
        "</extra>".repeat(depth)
    );
    let err = parse_mesh(text.as_bytes(), Path::new("deep.dae"), &Vector3::repeat(1.0)).unwrap_err();
    assert!(
        matches!(&err, MomentsError::Collada { path, problem: ColladaProblem::TooDeep { .. } } if path == Path::new("deep.dae")),
        "{err:?}"
    );
    assert!(err.to_string().contains("deep.dae"), "{err}");
    assert!(err.to_string().contains("nested deeper"), "{err}");
}

/// Regression: a binary STL whose header counts more triangles than the file holds loaded
/// silently (truncated files passed, and 1 of 10⁹ claimed triangles read as "flat").
#[test]
fn truncated_binary_stl_is_an_error() {
    let full = binary_stl(&tris(&test_box().mesh()));
    let cut = &full[..full.len() - 50];
    let e = parse_mesh(cut, "cut.stl".as_ref(), &Vector3::repeat(1.0)).unwrap_err();
    assert!(
        matches!(e, MomentsError::StlLength { triangles: 12, got, .. } if got == cut.len() as u64),
        "{e}"
    );
    let mut huge = full[..84 + 50].to_vec();
    huge[80..84].copy_from_slice(&1_000_000_000u32.to_le_bytes());
    let e = parse_mesh(&huge, "huge.stl".as_ref(), &Vector3::repeat(1.0)).unwrap_err();
    assert!(matches!(e, MomentsError::StlLength { triangles: 1_000_000_000, .. }), "{e}");
    assert!(parse_mesh(&full, "full.stl".as_ref(), &Vector3::repeat(1.0)).is_ok());
}

/// Regression: a binary STL whose 80-byte header begins with `solid` (robosuite's Jaco
/// meshes) was read as ASCII and failed; it reads as the same file with a blank header.
#[test]
fn binary_stl_with_a_solid_header_reads_as_binary() {
    let plain = binary_stl(&tris(&test_box().mesh()));
    let mut labelled = plain.clone();
    labelled[..14].copy_from_slice(b"solid shoulder");
    let a = parse_mesh(&plain, "plain.stl".as_ref(), &Vector3::repeat(1.0)).unwrap();
    let b = parse_mesh(&labelled, "labelled.stl".as_ref(), &Vector3::repeat(1.0)).unwrap();
    assert_eq!(a.vertices(), b.vertices());
    assert_eq!(a.triangles(), b.triangles());
    assert_eq!(a.triangles().len(), 12);
    // an ASCII STL still reads as ASCII
    let text = ascii_stl(&tris(&test_box().mesh()));
    assert_eq!(
        parse_mesh(text.as_bytes(), "t.stl".as_ref(), &Vector3::repeat(1.0)).unwrap().triangles().len(),
        12
    );
}

/// Regression: an unknown extension reached the parser, whose message carried a literal
/// `{path:?}`; a directory as mesh path said "Is a directory".
#[test]
fn unsupported_extension_and_directory_are_clear_errors() {
    let text = ascii_stl(&tris(&test_box().mesh()));
    let e = parse_mesh(text.as_bytes(), "box.ply".as_ref(), &Vector3::repeat(1.0)).unwrap_err();
    assert!(matches!(&e, MomentsError::UnsupportedFormat { extension, .. } if extension == "ply"), "{e}");
    assert!(!e.to_string().contains("{path"), "{e}");
    let dir = temp_dir("mesh-dir");
    let e = load_mesh(&dir, &Vector3::repeat(1.0)).unwrap_err();
    assert!(matches!(e, MomentsError::IsDirectory { .. }), "{e}");
}

/// Regression: COLLADA `<p>` indices past the vertex count panicked inside mesh-loader and
/// the panic text (with the build machine's paths) reached the user. The error is typed;
/// (that nothing is printed is checked through the CLI in crates/examples/tests/cli.rs).
#[test]
fn collada_index_past_the_vertices_is_a_typed_error() {
    let good = dae(&test_box().mesh(), 1.0);
    let start = good.find("<p>").unwrap() + 3;
    let bad = format!("{}999 {}", &good[..start], &good[start..]);
    let e = parse_mesh(bad.as_bytes(), "bad.dae".as_ref(), &Vector3::repeat(1.0)).unwrap_err();
    assert!(
        matches!(
            e,
            MomentsError::ParserPanicked { .. }
                | MomentsError::MeshParse { .. }
                | MomentsError::Collada { .. }
        ),
        "{e}"
    );
}
