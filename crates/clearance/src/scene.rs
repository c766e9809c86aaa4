//! A scene: named obstacles, each a shape placed in the robot's base frame. Built from a list
//! of (name, pose, shape) by [`Scene::new`] (a scene file, an MJCF worldbody, a view's list
//! all come through it), which checks every size, normal and name.

use std::path::PathBuf;

use nalgebra::{Isometry3, Point3, UnitVector3, Vector3};

use crate::error::{ClearanceError, ObstacleProblem, Result};

/// An obstacle's geometry, in its own frame (placed by [`Obstacle::pose`]); SI units (m).
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleShape {
    /// A box of full edge lengths `size` (m) along its x, y, z, centred on its origin.
    Box {
        /// Full extents, m.
        size: Vector3<f64>,
    },
    /// A cylinder along its own z axis, centred on its origin.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length along z, m.
        length: f64,
    },
    /// A capsule along its own z axis: a cylinder of `length` with hemispherical caps of `radius`.
    Capsule {
        /// Radius, m.
        radius: f64,
        /// Length of the cylindrical part along z, m.
        length: f64,
    },
    /// A sphere centred on its origin.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// A mesh file (STL, OBJ, DAE), its vertices scaled per axis; the surface of its triangles.
    Mesh {
        /// The file (a scene file's relative path already resolved against the scene's folder).
        path: PathBuf,
        /// Scale applied to the vertices (dimensionless, per axis).
        scale: Vector3<f64>,
    },
    /// A triangle surface given directly (vertices in m, triangles as vertex indices).
    Triangles {
        /// Vertices, m.
        vertices: Vec<Point3<f64>>,
        /// Triangles as indices into `vertices`.
        triangles: Vec<[u32; 3]>,
    },
    /// The half-space behind a plane through the origin: solid on the side opposite `normal`.
    HalfSpace {
        /// The plane's outward normal (unit), in the obstacle's frame.
        normal: UnitVector3<f64>,
    },
}

impl ObstacleShape {
    /// The shape's name as a scene file writes it (`box`, `half-space`, …).
    pub fn kind(&self) -> &'static str {
        match self {
            ObstacleShape::Box { .. } => "box",
            ObstacleShape::Cylinder { .. } => "cylinder",
            ObstacleShape::Capsule { .. } => "capsule",
            ObstacleShape::Sphere { .. } => "sphere",
            ObstacleShape::Mesh { .. } => "mesh",
            ObstacleShape::Triangles { .. } => "triangles",
            ObstacleShape::HalfSpace { .. } => "half-space",
        }
    }

    /// The first size that is not finite and positive, as (field, value).
    fn bad_size(&self) -> Option<(&'static str, f64)> {
        let check = |field: &'static str, v: f64| (!(v.is_finite() && v > 0.0)).then_some((field, v));
        match self {
            ObstacleShape::Box { size } => size.iter().find_map(|&v| check("size", v)),
            ObstacleShape::Cylinder { radius, length } | ObstacleShape::Capsule { radius, length } => {
                check("radius", *radius).or_else(|| check("length", *length))
            }
            ObstacleShape::Sphere { radius } => check("radius", *radius),
            ObstacleShape::Mesh { scale, .. } => scale.iter().find_map(|&v| check("scale", v)),
            ObstacleShape::Triangles { vertices, .. } => vertices
                .iter()
                .flat_map(|p| p.coords.iter().copied())
                .find(|v| !v.is_finite())
                .map(|v| ("vertices", v)),
            ObstacleShape::HalfSpace { normal } => {
                normal.iter().find(|v| !v.is_finite()).map(|&v| ("normal", v))
            }
        }
    }
}

/// One named obstacle: its shape placed by `pose` in the robot's base frame (frame 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// The obstacle's name (unique in its scene; what reports name).
    pub name: String,
    /// Pose of the obstacle's frame in the robot's base frame (m, rad).
    pub pose: Isometry3<f64>,
    /// The geometry, in the obstacle's frame.
    pub shape: ObstacleShape,
}

impl Obstacle {
    /// An obstacle named `name`, its `shape` placed at `pose` (base frame).
    pub fn new(name: impl Into<String>, pose: Isometry3<f64>, shape: ObstacleShape) -> Obstacle {
        Obstacle { name: name.into(), pose, shape }
    }
}

/// Named obstacles in the robot's base frame, checked (positive finite sizes, unique names).
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    obstacles: Vec<Obstacle>,
    file: Option<PathBuf>,
}

impl Scene {
    /// A scene of `obstacles`; checks each (sizes positive and finite, pose finite, a
    /// non-empty name used once) and that there is at least one.
    ///
    /// ```
    /// use faultline_clearance::{Obstacle, ObstacleShape, Scene};
    /// use nalgebra::{Isometry3, Vector3};
    /// let table = Obstacle::new("table", Isometry3::translation(0.6, 0.0, -0.02),
    ///     ObstacleShape::Box { size: Vector3::new(0.8, 1.2, 0.04) });
    /// let scene = Scene::new(vec![table]).unwrap();
    /// assert_eq!(scene.obstacles()[0].name, "table");
    /// assert!(Scene::new(vec![]).is_err());
    /// ```
    pub fn new(obstacles: Vec<Obstacle>) -> Result<Scene> {
        Scene::with_file(obstacles, None)
    }

    /// As [`Scene::new`], errors naming the scene `file` it was read from.
    pub fn with_file(obstacles: Vec<Obstacle>, file: Option<PathBuf>) -> Result<Scene> {
        if obstacles.is_empty() {
            return Err(ClearanceError::EmptyScene { file });
        }
        for (k, o) in obstacles.iter().enumerate() {
            let bad = |problem| ClearanceError::Obstacle {
                file: file.clone(),
                obstacle: if o.name.is_empty() { format!("#{}", k + 1) } else { o.name.clone() },
                problem,
            };
            if o.name.trim().is_empty() {
                return Err(bad(ObstacleProblem::NoName));
            }
            if obstacles[..k].iter().any(|p| p.name == o.name) {
                return Err(bad(ObstacleProblem::DuplicateName));
            }
            let t = o.pose.translation.vector;
            let r = o.pose.rotation.coords;
            if !t.iter().chain(r.iter()).all(|v| v.is_finite()) {
                return Err(bad(ObstacleProblem::NotFinite { field: "xyz" }));
            }
            if let Some((field, value)) = o.shape.bad_size() {
                return Err(bad(if value.is_finite() {
                    ObstacleProblem::NotPositive { field, value }
                } else {
                    ObstacleProblem::NotFinite { field }
                }));
            }
            if let ObstacleShape::Triangles { vertices, triangles } = &o.shape {
                let n = vertices.len() as u64;
                if triangles.is_empty() || triangles.iter().flatten().any(|&v| u64::from(v) >= n) {
                    return Err(bad(ObstacleProblem::EmptyMesh));
                }
            }
        }
        Ok(Scene { obstacles, file })
    }

    /// The obstacles, in the order given.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The scene file it was read from, if any.
    pub fn file(&self) -> Option<&std::path::Path> {
        self.file.as_deref()
    }

    /// The obstacle named `name`, if any.
    pub fn obstacle(&self, name: &str) -> Option<&Obstacle> {
        self.obstacles.iter().find(|o| o.name == name)
    }
}
