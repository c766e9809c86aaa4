//! The one adapter from faultline's geometry to parry's shapes: primitives exactly (a box as
//! a cuboid of half extents, cylinders and capsules turned from parry's y axis onto z, a
//! sphere as a ball), meshes as triangle surfaces or, asked for, their convex hulls; each
//! with its bounding sphere for the queries' pruning.

use std::f64::consts::FRAC_PI_2;
use std::path::Path;

use faultline_kinematics::Geometry;
use nalgebra::{Isometry3, Point3, UnitQuaternion, UnitVector3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::shape::{
    Ball, Capsule, ConvexPolyhedron, Cuboid, Cylinder, HalfSpace, SharedShape, TriMesh,
};

use crate::scene::ObstacleShape;

/// How meshes become collision shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MeshMode {
    /// The surface of the mesh's triangles (exact for the surface; a body inside a closed
    /// mesh without touching its surface is not a contact).
    #[default]
    Surface,
    /// The convex hull of the mesh's vertices: faster, and conservative (never farther than
    /// the mesh itself).
    Hull,
}

/// One parry shape placed in its holder's frame (a link frame or the base frame), with the
/// bounding sphere of the placed shape (centre in the holder's frame, m; radius, m).
#[derive(Clone)]
pub struct Placed {
    /// Pose of parry's shape frame in the holder frame.
    pub pose: Isometry3<f64>,
    /// The shape.
    pub shape: SharedShape,
    /// Centre of the bounding sphere, holder frame, m (for a half-space: a point on its plane).
    pub center: Point3<f64>,
    /// Radius of the bounding sphere, m (infinite for a half-space).
    pub radius: f64,
    /// For a half-space, its outward normal in the holder frame.
    pub plane_normal: Option<UnitVector3<f64>>,
    /// For a half-space, its outward normal in parry's shape frame.
    pub local_normal: Option<UnitVector3<f64>>,
    /// The inverse of `pose` (holder frame to parry's shape frame).
    pub inv_pose: Isometry3<f64>,
    /// The shape's bounding box in its own frame (`None` for a half-space).
    pub local_aabb: Option<Aabb>,
}

impl std::fmt::Debug for Placed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Placed")
            .field("pose", &self.pose)
            .field("shape", &self.shape.shape_type())
            .field("center", &self.center)
            .field("radius", &self.radius)
            .finish()
    }
}

/// Why a mesh gave no shape.
#[derive(Debug)]
pub enum MeshFailure {
    /// The mesh file did not load.
    Load(faultline_moments::MomentsError),
    /// No triangles, or the hull failed.
    Empty,
}

/// The pose that turns parry's y-axis shapes (cylinder) onto faultline's z axis.
fn y_to_z() -> Isometry3<f64> {
    Isometry3::from_parts(Default::default(), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), FRAC_PI_2))
}

/// A placed shape with its bounding sphere computed.
fn placed(pose: Isometry3<f64>, shape: SharedShape) -> Placed {
    let sphere = shape.compute_local_bounding_sphere();
    let center = pose * sphere.center();
    let local_aabb = Some(shape.compute_local_aabb());
    Placed {
        pose,
        shape,
        center,
        radius: sphere.radius(),
        plane_normal: None,
        local_normal: None,
        inv_pose: pose.inverse(),
        local_aabb,
    }
}

/// A triangle surface or its hull, placed at `pose`.
fn mesh_shape(
    pose: Isometry3<f64>,
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
    mode: MeshMode,
) -> Result<Placed, MeshFailure> {
    if triangles.is_empty() || vertices.len() < 3 {
        return Err(MeshFailure::Empty);
    }
    let shape = match mode {
        MeshMode::Surface => {
            let mesh = faultline_kinematics::guard::quietly(move || TriMesh::new(vertices, triangles))
                .map_err(|_| MeshFailure::Empty)?
                .map_err(|_| MeshFailure::Empty)?;
            SharedShape::new(mesh)
        }
        MeshMode::Hull => {
            let hull =
                faultline_kinematics::guard::quietly(move || ConvexPolyhedron::from_convex_hull(&vertices))
                    .map_err(|_| MeshFailure::Empty)?
                    .ok_or(MeshFailure::Empty)?;
            SharedShape::new(hull)
        }
    };
    Ok(placed(pose, shape))
}

/// A mesh file's shape at `pose`.
fn mesh_file(
    pose: Isometry3<f64>,
    path: &Path,
    scale: &Vector3<f64>,
    mode: MeshMode,
) -> Result<Placed, MeshFailure> {
    let mesh = faultline_moments::load_mesh(path, scale).map_err(MeshFailure::Load)?;
    let vertices = mesh.vertices().to_vec();
    let triangles = mesh.triangles().iter().map(|t| [t[0] as u32, t[1] as u32, t[2] as u32]).collect();
    mesh_shape(pose, vertices, triangles, mode)
}

/// A link's collision geometry as a parry shape, or `Ok(None)` for geometry without volume
/// or surface (polylines, points, and kinds this build does not know).
pub fn link_shape(
    pose: &Isometry3<f64>,
    geometry: &Geometry,
    mode: MeshMode,
) -> Result<Option<Placed>, MeshFailure> {
    let pose = *pose;
    Ok(Some(match geometry {
        Geometry::Box { size } => placed(pose, SharedShape::new(Cuboid::new(size / 2.0))),
        Geometry::Cylinder { radius, length } => {
            placed(pose * y_to_z(), SharedShape::new(Cylinder::new(length / 2.0, *radius)))
        }
        Geometry::Capsule { radius, length } => {
            placed(pose, SharedShape::new(Capsule::new_z(length / 2.0, *radius)))
        }
        Geometry::Sphere { radius } => placed(pose, SharedShape::new(Ball::new(*radius))),
        Geometry::Mesh { path, scale, .. } => mesh_file(pose, path, scale, mode)?,
        Geometry::Triangles { vertices, triangles } => {
            let tris = triangles.iter().map(|t| [t[0] as u32, t[1] as u32, t[2] as u32]).collect();
            mesh_shape(pose, vertices.clone(), tris, mode)?
        }
        Geometry::Ellipsoid { radii } => {
            let (vertices, triangles) = ellipsoid_surface(radii);
            mesh_shape(pose, vertices, triangles, mode)?
        }
        Geometry::Polyline { .. } | Geometry::Points { .. } => return Ok(None),
    }))
}

/// A triangle surface containing the ellipsoid of semi-axes `radii` (m) centred on its frame:
/// a 16 × 32 latitude–longitude mesh whose vertices are pushed out by
/// 1/(cos(π/32)·cos(π/32)), so that every flat cell lies outside the curved surface (parry
/// has no ellipsoid; the clearance is conservative by at most ~1 % of the largest radius).
pub fn ellipsoid_surface(radii: &Vector3<f64>) -> (Vec<Point3<f64>>, Vec<[u32; 3]>) {
    use std::f64::consts::PI;
    let (rows, cols) = (16usize, 32usize);
    let out = 1.0 / ((PI / (2.0 * rows as f64)).cos() * (PI / cols as f64).cos());
    let mut vertices = vec![Point3::new(0.0, 0.0, radii.z * out)];
    for i in 1..rows {
        let theta = PI * i as f64 / rows as f64;
        for j in 0..cols {
            let phi = 2.0 * PI * j as f64 / cols as f64;
            vertices.push(Point3::new(
                radii.x * out * theta.sin() * phi.cos(),
                radii.y * out * theta.sin() * phi.sin(),
                radii.z * out * theta.cos(),
            ));
        }
    }
    vertices.push(Point3::new(0.0, 0.0, -radii.z * out));
    let south = (vertices.len() - 1) as u32;
    let at = |i: usize, j: usize| (1 + (i - 1) * cols + j % cols) as u32;
    let mut triangles = Vec::new();
    for j in 0..cols {
        triangles.push([0, at(1, j), at(1, j + 1)]);
        triangles.push([south, at(rows - 1, j + 1), at(rows - 1, j)]);
    }
    for i in 1..rows - 1 {
        for j in 0..cols {
            triangles.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            triangles.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    (vertices, triangles)
}

/// An obstacle's shape placed at `pose` in the base frame.
pub fn obstacle_shape(
    pose: &Isometry3<f64>,
    shape: &ObstacleShape,
    mode: MeshMode,
) -> Result<Placed, MeshFailure> {
    let pose = *pose;
    Ok(match shape {
        ObstacleShape::Box { size } => placed(pose, SharedShape::new(Cuboid::new(size / 2.0))),
        ObstacleShape::Cylinder { radius, length } => {
            placed(pose * y_to_z(), SharedShape::new(Cylinder::new(length / 2.0, *radius)))
        }
        ObstacleShape::Capsule { radius, length } => {
            placed(pose, SharedShape::new(Capsule::new_z(length / 2.0, *radius)))
        }
        ObstacleShape::Sphere { radius } => placed(pose, SharedShape::new(Ball::new(*radius))),
        ObstacleShape::Mesh { path, scale } => mesh_file(pose, path, scale, mode)?,
        ObstacleShape::Triangles { vertices, triangles } => {
            mesh_shape(pose, vertices.clone(), triangles.clone(), mode)?
        }
        ObstacleShape::HalfSpace { normal } => Placed {
            pose,
            shape: SharedShape::new(HalfSpace::new(*normal)),
            center: pose * Point3::origin(),
            radius: f64::INFINITY,
            plane_normal: Some(pose.rotation * *normal),
            local_normal: Some(*normal),
            inv_pose: pose.inverse(),
            local_aabb: None,
        },
    })
}
