//! The TOML scene file (feature `scene-file`): `[[obstacle]]` tables of `name`, `shape`,
//! the shape's sizes, `xyz` (m) and `rpy` (rad, roll about x, pitch about y, yaw about z,
//! fixed axes, as URDF), all in the robot's base frame. A mesh's `file` is relative to the
//! scene file's folder. Every error names the file and the obstacle.
//!
//! ```toml
//! [[obstacle]]
//! name = "table"
//! shape = "box"            # box: size = full extents [x, y, z]
//! size = [0.8, 1.2, 0.04]  # cylinder: radius, length (along its own z); capsule: radius, length
//! xyz = [0.65, 0.0, -0.02] # sphere: radius; mesh: file, scale
//! rpy = [0.0, 0.0, 0.0]    # half-space: normal, xyz a point on its plane, solid opposite the normal
//! ```
//!
//! A cylinder's or capsule's `radius` and `length` may also be written `size = [radius, length]`,
//! a sphere's `radius` as `size = [radius]`.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use toml::{Table, Value};

use crate::error::{ClearanceError, ObstacleProblem, Result};
use crate::scene::{Obstacle, ObstacleShape, Scene};

/// Keys every obstacle may have.
const COMMON: &[&str] = &["name", "shape", "xyz", "rpy"];

/// Reads the scene file at `path` (size-limited, as every input file).
pub fn load_scene(path: &Path) -> Result<Scene> {
    let bytes = faultline_kinematics::read::read_limited(path)
        .map_err(|source| ClearanceError::Io { path: path.to_path_buf(), source })?;
    let text = String::from_utf8(bytes).map_err(|_| ClearanceError::Syntax {
        path: path.to_path_buf(),
        message: "not UTF-8 text".to_string(),
    })?;
    let folder = path.parent().unwrap_or(Path::new("."));
    parse_scene(&text, path, folder)
}

/// Parses scene TOML `text`; errors name `path`, mesh files resolve against `folder`.
pub fn parse_scene(text: &str, path: &Path, folder: &Path) -> Result<Scene> {
    let syntax = |message: String| ClearanceError::Syntax { path: path.to_path_buf(), message };
    let table: Table = text.parse().map_err(|e: toml::de::Error| syntax(e.message().to_string()))?;
    for key in table.keys() {
        if key != "obstacle" {
            return Err(syntax(format!("unknown key '{key}' (a scene is [[obstacle]] tables)")));
        }
    }
    let list = match table.get("obstacle") {
        None => return Err(ClearanceError::EmptyScene { file: Some(path.to_path_buf()) }),
        Some(Value::Array(list)) => list,
        Some(_) => return Err(syntax("'obstacle' must be [[obstacle]] tables".to_string())),
    };
    let mut obstacles = Vec::with_capacity(list.len());
    for (k, item) in list.iter().enumerate() {
        let Value::Table(t) = item else {
            return Err(syntax(format!("obstacle #{} is not a table", k + 1)));
        };
        let name = match t.get("name") {
            Some(Value::String(s)) if !s.trim().is_empty() => s.clone(),
            _ => format!("#{}", k + 1),
        };
        let bad = |problem| ClearanceError::Obstacle {
            file: Some(path.to_path_buf()),
            obstacle: name.clone(),
            problem,
        };
        if !matches!(t.get("name"), Some(Value::String(s)) if !s.trim().is_empty()) {
            return Err(bad(ObstacleProblem::NoName));
        }
        let obstacle = obstacle(t, &name, folder).map_err(bad)?;
        obstacles.push(obstacle);
    }
    Scene::with_file(obstacles, Some(path.to_path_buf()))
}

/// One `[[obstacle]]` table.
fn obstacle(t: &Table, name: &str, folder: &Path) -> std::result::Result<Obstacle, ObstacleProblem> {
    let shape = match t.get("shape") {
        Some(Value::String(s)) => s.trim().to_ascii_lowercase(),
        Some(_) => return Err(ObstacleProblem::UnknownShape { shape: t["shape"].to_string() }),
        None => return Err(ObstacleProblem::Missing { field: "shape" }),
    };
    let r = Reader { t };
    let (own, shape): (&[&str], ObstacleShape) = match shape.as_str() {
        "box" => (
            &["size"],
            ObstacleShape::Box { size: r.vec3("size")?.ok_or(ObstacleProblem::Missing { field: "size" })? },
        ),
        "cylinder" | "capsule" => {
            let (radius, length) = match r.numbers("size", 2)? {
                Some(v) => (v[0], v[1]),
                None => (r.need("radius")?, r.need("length")?),
            };
            let shape = if shape == "cylinder" {
                ObstacleShape::Cylinder { radius, length }
            } else {
                ObstacleShape::Capsule { radius, length }
            };
            (&["size", "radius", "length"], shape)
        }
        "sphere" => {
            let radius = match r.numbers("size", 1)? {
                Some(v) => v[0],
                None => r.need("radius")?,
            };
            (&["size", "radius"], ObstacleShape::Sphere { radius })
        }
        "mesh" => {
            let file = match t.get("file") {
                Some(Value::String(s)) => folder.join(s),
                _ => return Err(ObstacleProblem::Missing { field: "file" }),
            };
            let scale = match t.get("scale") {
                None => Vector3::repeat(1.0),
                Some(v) if v.is_float() || v.is_integer() => Vector3::repeat(r.need("scale")?),
                Some(_) => r.vec3("scale")?.unwrap_or(Vector3::repeat(1.0)),
            };
            (&["file", "scale"], ObstacleShape::Mesh { path: file, scale })
        }
        "half-space" | "halfspace" | "half_space" | "plane" => {
            let n = r.vec3("normal")?.ok_or(ObstacleProblem::Missing { field: "normal" })?;
            if !n.iter().all(|v| v.is_finite()) {
                return Err(ObstacleProblem::NotFinite { field: "normal" });
            }
            let normal = Unit::try_new(n, 1e-12).ok_or(ObstacleProblem::ZeroNormal)?;
            (&["normal"], ObstacleShape::HalfSpace { normal })
        }
        _ => return Err(ObstacleProblem::UnknownShape { shape }),
    };
    for key in t.keys() {
        if !COMMON.contains(&key.as_str()) && !own.contains(&key.as_str()) {
            return Err(ObstacleProblem::UnknownKey { key: key.clone() });
        }
    }
    let xyz = r.vec3("xyz")?.unwrap_or_else(Vector3::zeros);
    let rpy = r.vec3("rpy")?.unwrap_or_else(Vector3::zeros);
    for (field, v) in [("xyz", xyz), ("rpy", rpy)] {
        if !v.iter().all(|x| x.is_finite()) {
            return Err(ObstacleProblem::NotFinite { field });
        }
    }
    let pose = Isometry3::from_parts(
        Translation3::from(xyz),
        UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z),
    );
    Ok(Obstacle::new(name, pose, shape))
}

/// Typed reads of one obstacle table's fields.
struct Reader<'a> {
    t: &'a Table,
}

impl Reader<'_> {
    /// A number field (integers read as numbers).
    fn number(&self, field: &'static str) -> std::result::Result<Option<f64>, ObstacleProblem> {
        match self.t.get(field) {
            None => Ok(None),
            Some(v) => as_number(v).map(Some).ok_or(ObstacleProblem::NotANumber { field }),
        }
    }

    /// A number field that must be there.
    fn need(&self, field: &'static str) -> std::result::Result<f64, ObstacleProblem> {
        self.number(field)?.ok_or(ObstacleProblem::NotANumber { field })
    }

    /// An array of `len` numbers (a single number when `len` is 1).
    fn numbers(
        &self,
        field: &'static str,
        len: usize,
    ) -> std::result::Result<Option<Vec<f64>>, ObstacleProblem> {
        match self.t.get(field) {
            None => Ok(None),
            Some(Value::Array(a)) => {
                if a.len() != len {
                    return Err(ObstacleProblem::WrongLength { field, expected: len, got: a.len() });
                }
                a.iter()
                    .map(as_number)
                    .collect::<Option<Vec<_>>>()
                    .map(Some)
                    .ok_or(ObstacleProblem::NotANumber { field })
            }
            Some(v) if len == 1 => Ok(Some(vec![as_number(v).ok_or(ObstacleProblem::NotANumber { field })?])),
            Some(_) => Err(ObstacleProblem::WrongLength { field, expected: len, got: 1 }),
        }
    }

    /// A three-vector field.
    fn vec3(&self, field: &'static str) -> std::result::Result<Option<Vector3<f64>>, ObstacleProblem> {
        Ok(self.numbers(field, 3)?.map(|v| Vector3::new(v[0], v[1], v[2])))
    }
}

/// A TOML number as f64.
fn as_number(v: &Value) -> Option<f64> {
    match v {
        Value::Float(x) => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// The folder a scene file's relative mesh paths resolve against.
pub fn scene_folder(path: &Path) -> PathBuf {
    path.parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
}
