//! Mesh files: STL (ASCII and binary), OBJ and COLLADA (DAE) through `mesh-loader`, with a
//! per-axis scale, every sub-mesh of the file merged and coincident vertices welded.

use std::path::Path;

use nalgebra::{Point3, Vector3};

use crate::error::{MomentsError, Result};
use crate::mesh::TriangleMesh;
use crate::policy::{MeshObject, MeshPolicy};

/// Size (bounding-box diagonal, m) above which a mesh is reported as likely in millimetres.
pub const LARGE_MESH: f64 = 10.0;

/// Reads the mesh file at `path` (format from the extension, else sniffed), scales it per
/// axis by `scale` (dimensionless, each entry finite and non-zero) and welds coincident
/// vertices. The result is in the file's frame, in m (after scaling).
pub fn load_mesh(path: &Path, scale: &Vector3<f64>) -> Result<TriangleMesh> {
    check_scale(path, scale)?;
    let bytes =
        std::fs::read(path).map_err(|source| MomentsError::Io { path: path.to_path_buf(), source })?;
    parse_mesh(&bytes, path, scale)
}

/// As [`load_mesh`], from the file's bytes; `path` names the format (by extension) and the
/// mesh in errors.
///
/// ```
/// use faultline_moments::parse_mesh;
/// use nalgebra::Vector3;
/// let stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
/// let mesh = parse_mesh(stl.as_bytes(), "t.stl".as_ref(), &Vector3::new(2.0, 2.0, 2.0)).unwrap();
/// assert_eq!(mesh.vertices()[1].x, 2.0);
/// ```
pub fn parse_mesh(bytes: &[u8], path: &Path, scale: &Vector3<f64>) -> Result<TriangleMesh> {
    check_scale(path, scale)?;
    let p = || path.to_path_buf();
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(MomentsError::NoVolume { path: p(), reason: "the file is empty".into() });
    }
    let owned = bytes.to_vec();
    let name = path.to_path_buf();
    let scene =
        std::panic::catch_unwind(move || mesh_loader::Loader::default().load_from_slice(&owned, &name))
            .map_err(|_| MomentsError::Parse { path: p(), message: "the mesh parser panicked".into() })?
            .map_err(|e| MomentsError::Parse { path: p(), message: e.to_string() })?;
    let mut vertices: Vec<Point3<f64>> = Vec::new();
    let mut triangles: Vec<[usize; 3]> = Vec::new();
    for m in &scene.meshes {
        let off = vertices.len();
        vertices.extend(m.vertices.iter().map(|v| {
            Point3::new(f64::from(v[0]) * scale.x, f64::from(v[1]) * scale.y, f64::from(v[2]) * scale.z)
        }));
        triangles
            .extend(m.faces.iter().map(|f| [f[0] as usize + off, f[1] as usize + off, f[2] as usize + off]));
    }
    if triangles.is_empty() {
        return Err(MomentsError::NoVolume { path: p(), reason: "the file holds no triangles".into() });
    }
    if scale.x * scale.y * scale.z < 0.0 {
        for t in &mut triangles {
            t.swap(1, 2);
        }
    }
    Ok(TriangleMesh::named(vertices, triangles, path)?.welded())
}

/// Reads the mesh file at `path` scaled by `scale` and interprets it under `policy`
/// ([`MeshObject::from_mesh`]); notices (policy choices, shells, a mesh larger than
/// [`LARGE_MESH`] m that is likely in millimetres) are appended to `notices`.
pub fn load_mesh_object(
    path: &Path,
    scale: &Vector3<f64>,
    policy: MeshPolicy,
    notices: &mut Vec<String>,
) -> Result<MeshObject> {
    let mesh = load_mesh(path, scale)?;
    let size = mesh.diagonal();
    if size > LARGE_MESH {
        notices.push(format!(
            "{}: the mesh spans {size:.1} m (after scale {:?}): likely in millimetres; a scale of 0.001 may be missing",
            path.display(),
            scale.as_slice()
        ));
    }
    MeshObject::from_mesh(&mesh, policy, path, notices)
}

fn check_scale(path: &Path, scale: &Vector3<f64>) -> Result<()> {
    if scale.iter().all(|s| s.is_finite() && *s != 0.0) {
        Ok(())
    } else {
        Err(MomentsError::InvalidScale { path: path.to_path_buf(), scale: [scale.x, scale.y, scale.z] })
    }
}
