//! Mesh files: STL (ASCII and binary), OBJ and COLLADA (DAE) through `mesh-loader`, with a
//! per-axis scale, every sub-mesh of the file merged and coincident vertices welded. A
//! COLLADA file's geometry instances are placed by this crate (node transforms parent
//! first, `<unit meter>` outermost, every instance counted; `<up_axis>` ignored as in ROS),
//! not by mesh-loader, which misplaces them. Feature `mesh-files`.

use std::path::Path;

use nalgebra::{Point3, Vector3};

use crate::error::{MomentsError, NoVolumeReason, Result};
use crate::mesh::TriangleMesh;
use crate::notice::{MeshNotice, Notice};
use crate::policy::{MeshObject, MeshPolicy};

/// The most triangles a mesh file may hold (all its parts together).
pub const MAX_TRIANGLES: usize = 20_000_000;

/// Size (bounding-box diagonal, m) above which a mesh is reported as likely in millimetres.
pub const LARGE_MESH: f64 = 10.0;

/// Reads the mesh file at `path` (format from the extension, else sniffed), scales it per
/// axis by `scale` (dimensionless, each entry finite and non-zero) and welds coincident
/// vertices. The result is in the file's frame, in m (after scaling).
pub fn load_mesh(path: &Path, scale: &Vector3<f64>) -> Result<TriangleMesh> {
    check_scale(path, scale)?;
    if path.is_dir() {
        return Err(MomentsError::IsDirectory { path: path.to_path_buf() });
    }
    let bytes = faultline_kinematics::read::read_limited(path)
        .map_err(|source| MomentsError::Io { path: path.to_path_buf(), source })?;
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
        return Err(MomentsError::NoVolume { path: p(), reason: NoVolumeReason::EmptyFile });
    }
    let parts = if is_collada(bytes, path) { collada_parts(bytes, path)? } else { plain_parts(bytes, path)? };
    let count: usize = parts.iter().map(|p| p.faces.len()).sum();
    if count > MAX_TRIANGLES {
        return Err(MomentsError::TooManyTriangles { path: p(), triangles: count, limit: MAX_TRIANGLES });
    }
    let mut vertices: Vec<Point3<f64>> = Vec::new();
    let mut triangles: Vec<[usize; 3]> = Vec::new();
    let mirror_scale = scale.x * scale.y * scale.z < 0.0;
    for part in parts {
        let off = vertices.len();
        vertices.extend(part.vertices.iter().map(|v| Point3::from(v.coords.component_mul(scale))));
        let flip = part.mirrored != mirror_scale;
        triangles.extend(part.faces.iter().map(|f| {
            let [a, b, c] = [f[0] as usize + off, f[1] as usize + off, f[2] as usize + off];
            if flip {
                [a, c, b]
            } else {
                [a, b, c]
            }
        }));
    }
    if triangles.is_empty() {
        return Err(MomentsError::NoVolume { path: p(), reason: NoVolumeReason::FileHoldsNoTriangles });
    }
    Ok(TriangleMesh::named(vertices, triangles, path)?.welded())
}

/// One placed sub-mesh of a file, in the file's frame (m, before the URDF scale).
struct Part {
    vertices: Vec<Point3<f64>>,
    faces: Vec<[u32; 3]>,
    /// Whether its placement mirrors (then its triangles are reversed to stay outward).
    mirrored: bool,
}

fn load_scene(bytes: &[u8], path: &Path) -> Result<mesh_loader::Scene> {
    let owned = bytes.to_vec();
    let name = path.to_path_buf();
    faultline_kinematics::guard::quietly(move || {
        mesh_loader::Loader::default().load_from_slice(&owned, &name)
    })
    .map_err(|_| MomentsError::ParserPanicked { path: path.to_path_buf() })?
    .map_err(|source| MomentsError::MeshParse { path: path.to_path_buf(), source })
}

/// A binary STL's length must match its header's triangle count (84 + 50 per triangle);
/// a file that does not, and does not start with `solid` (ASCII STL), is an error — the
/// parser would read a truncated file silently.
fn check_stl_length(bytes: &[u8], path: &Path) -> Result<()> {
    let triangles = if bytes.len() >= 84 {
        u64::from(u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]))
    } else {
        0
    };
    let expected = 84 + 50 * triangles;
    if bytes.len() as u64 == expected || bytes.trim_ascii_start().starts_with(b"solid") {
        return Ok(());
    }
    Err(MomentsError::StlLength { path: path.to_path_buf(), triangles, expected, got: bytes.len() as u64 })
}

/// Whether an STL that starts with `solid` is binary all the same: its length is exactly
/// 84 + 50 × the header's triangle count (at least one) and its triangle data holds bytes
/// that no ASCII STL has (control or non-ASCII bytes).
fn binary_with_solid_header(bytes: &[u8]) -> bool {
    if bytes.len() < 134 || !bytes.trim_ascii_start().starts_with(b"solid") {
        return false;
    }
    let triangles = u64::from(u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]));
    triangles > 0
        && bytes.len() as u64 == 84 + 50 * triangles
        && bytes[84..].iter().any(|&b| b >= 0x80 || (b < 0x20 && !b"\t\n\r\x0c".contains(&b)))
}

/// STL and OBJ: every sub-mesh as it is.
fn plain_parts(bytes: &[u8], path: &Path) -> Result<Vec<Part>> {
    let extension = path.extension().and_then(|e| e.to_str()).unwrap_or_default().to_ascii_lowercase();
    match extension.as_str() {
        "stl" => check_stl_length(bytes, path)?,
        "obj" => {}
        _ => {
            return Err(MomentsError::UnsupportedFormat {
                path: path.to_path_buf(),
                extension: path.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_default(),
            })
        }
    }
    let relabelled;
    let bytes = if extension == "stl" && binary_with_solid_header(bytes) {
        // a binary STL whose 80-byte header begins with `solid` (robosuite's Jaco meshes, many
        // CAD exports): the parser would read it as ASCII; the header carries no geometry
        let mut owned = bytes.to_vec();
        owned[..80].fill(0);
        relabelled = owned;
        &relabelled[..]
    } else {
        bytes
    };
    let scene = load_scene(bytes, path)?;
    Ok(scene
        .meshes
        .into_iter()
        .map(|m| Part {
            vertices: m
                .vertices
                .iter()
                .map(|v| Point3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2])))
                .collect(),
            faces: m.faces,
            mirrored: false,
        })
        .collect())
}

/// Whether the file is COLLADA: by extension (any case), else by a `<COLLADA` near the start.
fn is_collada(bytes: &[u8], path: &Path) -> bool {
    let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("dae") => true,
        Some("stl" | "obj") => false,
        _ => bytes[..bytes.len().min(1024)].windows(8).any(|w| w == b"<COLLADA"),
    }
}

/// COLLADA: each geometry instance of the visual scene, placed by its node transforms and
/// `<unit meter>` (see `crate::collada`); mesh-loader reads the geometries only.
fn collada_parts(bytes: &[u8], path: &Path) -> Result<Vec<Part>> {
    let text = decode_text(bytes).ok_or_else(|| MomentsError::NotText { path: path.to_path_buf() })?;
    let scene = crate::collada::read(&text)
        .map_err(|problem| MomentsError::Collada { path: path.to_path_buf(), problem })?;
    let geometry = load_scene(scene.stripped.as_bytes(), &path.with_extension("dae"))?;
    let by_id: std::collections::HashMap<&str, &mesh_loader::Mesh> =
        geometry.meshes.iter().map(|m| (m.name.as_str(), m)).collect();
    let place = |m: &mesh_loader::Mesh, t: &nalgebra::Matrix4<f64>| Part {
        vertices: m
            .vertices
            .iter()
            .map(|v| {
                let p = Point3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]));
                Point3::from(t.fixed_view::<3, 3>(0, 0) * p.coords + t.fixed_view::<3, 1>(0, 3))
            })
            .collect(),
        faces: m.faces.clone(),
        mirrored: t.fixed_view::<3, 3>(0, 0).determinant() < 0.0,
    };
    if scene.instances.is_empty() {
        // no visual scene, or one that places nothing: every geometry once, in metres
        let unit = nalgebra::Matrix4::new_nonuniform_scaling(&Vector3::repeat(scene.unit));
        return Ok(geometry.meshes.iter().map(|m| place(m, &unit)).collect());
    }
    // instances of geometries mesh-loader could not read (splines, ...) are skipped
    Ok(scene.instances.iter().filter_map(|(id, t)| by_id.get(id.as_str()).map(|m| place(m, t))).collect())
}

/// Text of a file in UTF-8 (optional BOM) or UTF-16 with a BOM.
fn decode_text(bytes: &[u8]) -> Option<String> {
    let utf16 = |b: &[u8], le: bool| {
        let units: Vec<u16> = b
            .chunks_exact(2)
            .map(|c| if le { u16::from_le_bytes([c[0], c[1]]) } else { u16::from_be_bytes([c[0], c[1]]) })
            .collect();
        String::from_utf16(&units).ok()
    };
    if let Some(rest) = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        std::str::from_utf8(rest).ok().map(str::to_string)
    } else if let Some(rest) = bytes.strip_prefix(&[0xFF, 0xFE]) {
        utf16(rest, true)
    } else if let Some(rest) = bytes.strip_prefix(&[0xFE, 0xFF]) {
        utf16(rest, false)
    } else {
        std::str::from_utf8(bytes).ok().map(str::to_string)
    }
}

/// Reads the mesh file at `path` scaled by `scale` and interprets it under `policy`
/// ([`MeshObject::from_mesh`]); notices (policy choices, shells, a mesh larger than
/// [`LARGE_MESH`] m that is likely in millimetres) are appended to `notices`.
pub fn load_mesh_object(
    path: &Path,
    scale: &Vector3<f64>,
    policy: MeshPolicy,
    notices: &mut Vec<Notice>,
) -> Result<MeshObject> {
    let mesh = load_mesh(path, scale)?;
    let size = mesh.diagonal();
    if size > LARGE_MESH {
        notices.push(Notice::Mesh {
            link: None,
            path: path.to_path_buf(),
            kind: MeshNotice::LikelyMillimetres { size, scale: (*scale).into() },
        });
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
