//! What the page draws of a link, in the link's frame: shapes (primitives as parameters,
//! meshes as 16-bit quantised vertices), and the equivalent ellipsoid of its moments.

use std::collections::HashMap;
use std::path::PathBuf;

use base64::Engine as _;
use faultline_clearance::ObstacleShape;
use faultline_kinematics::{Geometry, Shape};
use faultline_moments::{load_mesh, Moments};
use nalgebra::{Matrix3, Point3, Rotation3, UnitQuaternion, Vector3};
use serde::Serialize;

use super::Pose;
use crate::error::Result;

/// One shape of a link, in the link frame (`pose` places the shape's own frame).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ShapeView {
    /// A triangle mesh: `mesh` indexes the scene's `meshes` (vertices in the shape frame, m).
    Mesh {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Index into the scene's meshes.
        mesh: usize,
    },
    /// A box of full edge lengths `size`, m, centred on the shape frame.
    Box {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Edge lengths along x, y, z, m.
        size: [f64; 3],
    },
    /// A cylinder along the shape frame's z, centred.
    Cylinder {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Radius, m.
        radius: f64,
        /// Length, m.
        length: f64,
    },
    /// A sphere at the shape frame's origin.
    Sphere {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Radius, m.
        radius: f64,
    },
    /// An ellipsoid centred on its frame, semi-axes along its x, y, z.
    Ellipsoid {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Semi-axes, m.
        radii: [f64; 3],
    },
    /// A capsule along z: a cylinder of `length` with hemispherical caps.
    Capsule {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Radius, m.
        radius: f64,
        /// Length of the cylindrical part, m.
        length: f64,
    },
    /// A polyline (a curve object), m, shape frame.
    Polyline {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Vertices, m.
        points: Vec<[f64; 3]>,
    },
    /// Weighted points, m, shape frame.
    Points {
        /// The shape frame in the link frame.
        pose: Pose,
        /// Positions, m.
        points: Vec<[f64; 3]>,
    },
}

/// An obstacle's shape as the page reads it, in the obstacle's frame (the scene file's
/// parameters, SI units; `type` is the scene file's shape name).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum ObstacleShapeView {
    /// Full edge lengths, m, centred.
    Box {
        /// Edge lengths along x, y, z, m.
        size: [f64; 3],
    },
    /// Along z, centred.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length, m.
        length: f64,
    },
    /// Along z: a cylinder of `length` with hemispherical caps.
    Capsule {
        /// Radius, m.
        radius: f64,
        /// Length of the cylindrical part, m.
        length: f64,
    },
    /// Centred on the origin.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// A mesh file: `mesh` indexes the scene's `meshes` (vertices scaled, m).
    Mesh {
        /// Index into the scene's meshes.
        mesh: usize,
        /// The file.
        path: String,
        /// The scale applied to its vertices.
        scale: [f64; 3],
    },
    /// Triangles given inline: `mesh` indexes the scene's `meshes`.
    Triangles {
        /// Index into the scene's meshes.
        mesh: usize,
    },
    /// The half-space behind the plane through the origin with outward normal `normal`.
    HalfSpace {
        /// Outward unit normal, obstacle frame.
        normal: [f64; 3],
    },
}

/// A triangle mesh as the page reads it: vertices quantised to 16 bits per coordinate over
/// the bounding box (error ≤ half a step, (max − min)/131070 per axis), little-endian, base64.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshData {
    /// Where it was read from (for a file) or `inline`.
    pub source: String,
    /// The bounding box's low corner, m, shape frame.
    pub min: [f64; 3],
    /// The bounding box's high corner, m, shape frame.
    pub max: [f64; 3],
    /// Number of vertices.
    pub vertices: usize,
    /// Number of triangles.
    pub triangles: usize,
    /// x, y, z per vertex as u16 steps from `min` (65535 = `max`), base64.
    pub positions: String,
    /// Three vertex indices per triangle as u16 (fewer than 65536 vertices) or u32, base64.
    pub indices: String,
    /// 16 or 32: the width of `indices`.
    pub index_bits: u32,
}

impl MeshData {
    /// Quantises `vertices` (m) and `triangles` into the page's form.
    pub fn new(source: String, vertices: &[Point3<f64>], triangles: &[[usize; 3]]) -> MeshData {
        let mut lo = Vector3::repeat(f64::INFINITY);
        let mut hi = Vector3::repeat(f64::NEG_INFINITY);
        for v in vertices {
            lo = lo.inf(&v.coords);
            hi = hi.sup(&v.coords);
        }
        if vertices.is_empty() {
            (lo, hi) = (Vector3::zeros(), Vector3::zeros());
        }
        let mut pos = Vec::with_capacity(vertices.len() * 6);
        for v in vertices {
            for a in 0..3 {
                let span = hi[a] - lo[a];
                let step = if span > 0.0 { ((v[a] - lo[a]) / span * 65535.0).round() } else { 0.0 };
                pos.extend_from_slice(&(step.clamp(0.0, 65535.0) as u16).to_le_bytes());
            }
        }
        let wide = vertices.len() > usize::from(u16::MAX);
        let mut idx = Vec::with_capacity(triangles.len() * if wide { 12 } else { 6 });
        for t in triangles {
            for &i in t {
                if wide {
                    idx.extend_from_slice(&(i as u32).to_le_bytes());
                } else {
                    idx.extend_from_slice(&(i as u16).to_le_bytes());
                }
            }
        }
        let b64 = base64::engine::general_purpose::STANDARD;
        MeshData {
            source,
            min: [lo.x, lo.y, lo.z],
            max: [hi.x, hi.y, hi.z],
            vertices: vertices.len(),
            triangles: triangles.len(),
            positions: b64.encode(pos),
            indices: b64.encode(idx),
            index_bits: if wide { 32 } else { 16 },
        }
    }
}

/// The meshes read so far, each file (with its scale) once.
#[derive(Debug, Default)]
pub(super) struct Meshes {
    data: Vec<MeshData>,
    by_file: HashMap<(PathBuf, [u64; 3]), usize>,
}

impl Meshes {
    /// The page's shapes of `shapes`, reading each mesh file once.
    pub(super) fn shapes(&mut self, shapes: &[Shape]) -> Result<Vec<ShapeView>> {
        shapes.iter().map(|s| self.shape(s)).collect()
    }

    fn shape(&mut self, shape: &Shape) -> Result<ShapeView> {
        let pose = Pose::from(&shape.pose);
        let pts = |p: &[Point3<f64>]| p.iter().map(|v| [v.x, v.y, v.z]).collect();
        Ok(match &shape.geometry {
            Geometry::Mesh { path, scale, .. } => {
                let key = (path.clone(), [scale.x.to_bits(), scale.y.to_bits(), scale.z.to_bits()]);
                let mesh = match self.by_file.get(&key) {
                    Some(&i) => i,
                    None => {
                        let m = load_mesh(path, scale)?;
                        let source = path.display().to_string();
                        self.data.push(MeshData::new(source, m.vertices(), m.triangles()));
                        self.by_file.insert(key, self.data.len() - 1);
                        self.data.len() - 1
                    }
                };
                ShapeView::Mesh { pose, mesh }
            }
            Geometry::Triangles { vertices, triangles } => {
                self.data.push(MeshData::new("inline".to_string(), vertices, triangles));
                ShapeView::Mesh { pose, mesh: self.data.len() - 1 }
            }
            Geometry::Box { size } => ShapeView::Box { pose, size: [size.x, size.y, size.z] },
            Geometry::Cylinder { radius, length } => {
                ShapeView::Cylinder { pose, radius: *radius, length: *length }
            }
            Geometry::Sphere { radius } => ShapeView::Sphere { pose, radius: *radius },
            Geometry::Ellipsoid { radii } => {
                ShapeView::Ellipsoid { pose, radii: [radii.x, radii.y, radii.z] }
            }
            Geometry::Capsule { radius, length } => {
                ShapeView::Capsule { pose, radius: *radius, length: *length }
            }
            Geometry::Polyline { points } => ShapeView::Polyline { pose, points: pts(points) },
            Geometry::Points { points, .. } => ShapeView::Points { pose, points: pts(points) },
        })
    }

    /// Goes on after `data` (the meshes of a scene already built; files not re-used).
    pub(super) fn resume(data: Vec<MeshData>) -> Meshes {
        Meshes { data, by_file: HashMap::new() }
    }

    /// The page's shape of a scene's obstacle shape (in the obstacle's frame), reading a mesh
    /// file once.
    pub(super) fn obstacle_shape(&mut self, shape: &ObstacleShape) -> Result<ObstacleShapeView> {
        Ok(match shape {
            ObstacleShape::Box { size } => ObstacleShapeView::Box { size: [size.x, size.y, size.z] },
            ObstacleShape::Cylinder { radius, length } => {
                ObstacleShapeView::Cylinder { radius: *radius, length: *length }
            }
            ObstacleShape::Capsule { radius, length } => {
                ObstacleShapeView::Capsule { radius: *radius, length: *length }
            }
            ObstacleShape::Sphere { radius } => ObstacleShapeView::Sphere { radius: *radius },
            ObstacleShape::Mesh { path, scale } => {
                let key = (path.clone(), [scale.x.to_bits(), scale.y.to_bits(), scale.z.to_bits()]);
                let mesh = match self.by_file.get(&key) {
                    Some(&i) => i,
                    None => {
                        let m = load_mesh(path, scale)?;
                        self.data.push(MeshData::new(
                            path.display().to_string(),
                            m.vertices(),
                            m.triangles(),
                        ));
                        self.by_file.insert(key, self.data.len() - 1);
                        self.data.len() - 1
                    }
                };
                ObstacleShapeView::Mesh {
                    mesh,
                    path: path.display().to_string(),
                    scale: [scale.x, scale.y, scale.z],
                }
            }
            ObstacleShape::Triangles { vertices, triangles } => {
                let t: Vec<[usize; 3]> = triangles.iter().map(|t| t.map(|i| i as usize)).collect();
                self.data.push(MeshData::new("inline".to_string(), vertices, &t));
                ObstacleShapeView::Triangles { mesh: self.data.len() - 1 }
            }
            ObstacleShape::HalfSpace { normal } => {
                ObstacleShapeView::HalfSpace { normal: [normal.x, normal.y, normal.z] }
            }
        })
    }

    /// The meshes, in the order the shapes name them.
    pub(super) fn into_data(self) -> Vec<MeshData> {
        self.data
    }
}

/// The uniform solid ellipsoid with a link's interest moments m, h, I: centre h/m, axes the
/// principal axes of the second moment about the centre, semi-axes a_x² = 5(I_y + I_z −
/// I_x)/(2m) (and cyclically; a negative value, from a flat or curve object, is drawn as 0).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ellipsoid {
    /// Centre and principal axes in the link frame (the ellipsoid's own frame).
    pub pose: Pose,
    /// Semi-axes along the pose's x, y, z, m.
    pub radii: [f64; 3],
    /// The zeroth moment m, ρ-units.
    pub m: f64,
}

impl Ellipsoid {
    /// The equivalent ellipsoid of `moments`, or `None` when m is zero or not finite.
    pub fn of(moments: &Moments) -> Option<Ellipsoid> {
        let m = moments.m;
        if !(m.is_finite() && m > 0.0) {
            return None;
        }
        let c = moments.h / m;
        // I about the origin = I about the centre + m(‖c‖²E − c cᵀ)
        let shift = m * (Matrix3::identity() * c.norm_squared() - c * c.transpose());
        let about_centre = moments.inertia - shift;
        let eigen = (about_centre + about_centre.transpose()).scale(0.5).symmetric_eigen();
        let mut axes = eigen.eigenvectors;
        if axes.determinant() < 0.0 {
            axes.set_column(2, &(-axes.column(2)));
        }
        let i = eigen.eigenvalues;
        let semi = |a: usize, b: usize, c: usize| (5.0 * (i[b] + i[c] - i[a]) / (2.0 * m)).max(0.0).sqrt();
        let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(axes));
        let q = rotation.coords;
        Some(Ellipsoid {
            pose: Pose { p: [c.x, c.y, c.z], r: [q.x, q.y, q.z, q.w] },
            radii: [semi(0, 1, 2), semi(1, 2, 0), semi(2, 0, 1)],
            m,
        })
    }

    /// The centre and the two ends of the longest axis, m, link frame.
    pub fn path_points(&self) -> Vec<[f64; 3]> {
        let [x, y, z, w] = self.pose.r;
        let rotation = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
        let c = Vector3::from(self.pose.p);
        let longest = (0..3).max_by(|&a, &b| self.radii[a].total_cmp(&self.radii[b])).unwrap_or(0);
        let mut axis = Vector3::zeros();
        axis[longest] = self.radii[longest];
        let d = rotation * axis;
        [c, c + d, c - d].iter().map(|v| [v.x, v.y, v.z]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_solid_boxs_ellipsoid_has_its_moments() {
        // a uniform box a × b × c, centred at (0.1, 0.2, 0.3): I about the centre is
        // m/12 diag(b² + c², ...); the ellipsoid with the same I has a_x² = 5 a²/12 ...
        let (a, b, c, m) = (0.4, 0.2, 0.1, 2.0);
        let centre = Vector3::new(0.1, 0.2, 0.3);
        let ic =
            Matrix3::from_diagonal(&Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b)) * (m / 12.0);
        let inertia = ic + m * (Matrix3::identity() * centre.norm_squared() - centre * centre.transpose());
        let e = Ellipsoid::of(&Moments { m, h: centre * m, inertia }).unwrap();
        let mut r = e.radii;
        r.sort_by(f64::total_cmp);
        let want = [c, b, a].map(|s| (5.0 * s * s / 12.0_f64).sqrt());
        for k in 0..3 {
            assert!((r[k] - want[k]).abs() < 1e-12, "{r:?} {want:?}");
            assert!((e.pose.p[k] - centre[k]).abs() < 1e-12);
        }
        let p = e.path_points();
        assert!((Vector3::from(p[1]) - Vector3::from(p[2])).norm() - 2.0 * want[2] < 1e-12);
    }

    #[test]
    fn quantised_vertices_are_within_half_a_step() {
        let v = [Point3::new(0.0, -1.0, 2.0), Point3::new(0.3, 0.7, 2.0), Point3::new(0.1234567, 0.5, 2.0)];
        let d = MeshData::new("t".into(), &v, &[[0, 1, 2]]);
        let bytes = base64::engine::general_purpose::STANDARD.decode(&d.positions).unwrap();
        for (k, p) in v.iter().enumerate() {
            for a in 0..3 {
                let s = u16::from_le_bytes([bytes[6 * k + 2 * a], bytes[6 * k + 2 * a + 1]]);
                let span = d.max[a] - d.min[a];
                let back = d.min[a] + f64::from(s) / 65535.0 * span;
                assert!((back - p[a]).abs() <= span / 131070.0 + 1e-15);
            }
        }
        assert_eq!(d.index_bits, 16);
        assert_eq!(base64::engine::general_purpose::STANDARD.decode(&d.indices).unwrap(), [0, 0, 1, 0, 2, 0]);
    }
}
