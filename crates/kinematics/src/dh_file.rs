//! The D-H robot file (TOML; feature `dh-file`): a chain in Paul's D-H convention with
//! link bodies, gravity and named configurations. The schema is documented in
//! `docs/robot-file.md`.

use std::collections::BTreeMap;
use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;

use crate::chain::{Chain, Geometry, Inertial, JointKind, Limits, LinkBody, Shape};
use crate::description::{RobotDescription, Settings};
use crate::dh::DhLink;
use crate::error::{Item, KinematicsError, ParameterProblem, Result, RobotFileProblem};

/// A pose written as `xyz` (m) and `rpy` (rad, URDF order: roll about x, pitch about y, yaw about z, fixed axes).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PoseSpec {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
}

impl PoseSpec {
    fn iso(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(self.xyz[0], self.xyz[1], self.xyz[2]),
            UnitQuaternion::from_euler_angles(self.rpy[0], self.rpy[1], self.rpy[2]),
        )
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotSpec {
    name: String,
    #[serde(default)]
    gravity: Option<[f64; 3]>,
    #[serde(default)]
    configurations: BTreeMap<String, Vec<f64>>,
    #[serde(default)]
    tool: Option<PoseSpec>,
    #[serde(default)]
    base: Option<PoseSpec>,
    #[serde(rename = "link")]
    links: Vec<LinkSpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkSpec {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    joint: Option<String>,
    #[serde(default = "revolute")]
    kind: JointKind,
    a: f64,
    d: f64,
    alpha: f64,
    #[serde(default)]
    theta: f64,
    #[serde(default)]
    lower: Option<f64>,
    #[serde(default)]
    upper: Option<f64>,
    #[serde(default)]
    inertial: Option<InertialSpec>,
    #[serde(default)]
    objects: Vec<ObjectSpec>,
}

fn revolute() -> JointKind {
    JointKind::Revolute
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct InertialSpec {
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    #[serde(default)]
    inertia: Option<[[f64; 3]; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
enum ObjectSpec {
    Box {
        size: [f64; 3],
        #[serde(flatten)]
        place: Place,
    },
    Cylinder {
        radius: f64,
        length: f64,
        #[serde(flatten)]
        place: Place,
    },
    Sphere {
        radius: f64,
        #[serde(flatten)]
        place: Place,
    },
    Capsule {
        radius: f64,
        length: f64,
        #[serde(flatten)]
        place: Place,
    },
    Mesh {
        file: String,
        #[serde(default)]
        scale: Option<[f64; 3]>,
        #[serde(flatten)]
        place: Place,
    },
    Segment {
        from: [f64; 3],
        to: [f64; 3],
        #[serde(flatten)]
        place: Place,
    },
    Polyline {
        points: Vec<[f64; 3]>,
        #[serde(flatten)]
        place: Place,
    },
    Triangles {
        vertices: Vec<[f64; 3]>,
        triangles: Vec<[usize; 3]>,
        #[serde(flatten)]
        place: Place,
    },
    Points {
        points: Vec<[f64; 3]>,
        #[serde(default)]
        weights: Option<Vec<f64>>,
        #[serde(flatten)]
        place: Place,
    },
}

#[derive(Debug, Default, Deserialize)]
struct Place {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
    #[serde(default)]
    density: Option<f64>,
}

fn p3(v: &[f64; 3]) -> Point3<f64> {
    Point3::new(v[0], v[1], v[2])
}

impl ObjectSpec {
    fn into_shape(self, dir: &Path) -> Shape {
        let (geometry, place) = match self {
            ObjectSpec::Box { size, place } => (Geometry::Box { size: size.into() }, place),
            ObjectSpec::Cylinder { radius, length, place } => (Geometry::Cylinder { radius, length }, place),
            ObjectSpec::Sphere { radius, place } => (Geometry::Sphere { radius }, place),
            ObjectSpec::Capsule { radius, length, place } => (Geometry::Capsule { radius, length }, place),
            ObjectSpec::Mesh { file, scale, place } => (
                Geometry::Mesh {
                    path: dir.join(&file),
                    uri: file,
                    scale: scale.map(Vector3::from).unwrap_or_else(|| Vector3::repeat(1.0)),
                },
                place,
            ),
            ObjectSpec::Segment { from, to, place } => {
                (Geometry::Polyline { points: vec![p3(&from), p3(&to)] }, place)
            }
            ObjectSpec::Polyline { points, place } => {
                (Geometry::Polyline { points: points.iter().map(p3).collect() }, place)
            }
            ObjectSpec::Triangles { vertices, triangles, place } => {
                (Geometry::Triangles { vertices: vertices.iter().map(p3).collect(), triangles }, place)
            }
            ObjectSpec::Points { points, weights, place } => {
                let weights = weights.unwrap_or_else(|| vec![1.0; points.len()]);
                (Geometry::Points { points: points.iter().map(p3).collect(), weights }, place)
            }
        };
        let pose = PoseSpec { xyz: place.xyz, rpy: place.rpy }.iso();
        Shape { pose, geometry, density: place.density }
    }
}

/// Keys of the top level, `tool`/`base`, `[[link]]` and `[link.inertial]` tables.
const TOP_KEYS: &[&str] = &["name", "gravity", "configurations", "tool", "base", "link"];
const POSE_KEYS: &[&str] = &["xyz", "rpy"];
const LINK_KEYS: &[&str] =
    &["name", "joint", "kind", "a", "d", "alpha", "theta", "lower", "upper", "inertial", "objects"];
const INERTIAL_KEYS: &[&str] = &["mass", "com", "inertia"];

/// Reads a D-H robot file (TOML); mesh paths are resolved relative to its folder.
pub fn load_dh_file(path: &Path) -> Result<RobotDescription> {
    let text = crate::read::read_text_limited(path)
        .map_err(|source| KinematicsError::Io { path: path.to_path_buf(), source })?;
    parse_dh_robot(&text, path)
}

/// The TOML error with its line and column in `text`.
fn toml_error(source: toml::de::Error, text: &str, path: &Path) -> KinematicsError {
    let (line, column) = match source.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            (Some(line), Some(column))
        }
        None => (None, None),
    };
    KinematicsError::Toml { path: path.to_path_buf(), line, column, source: Box::new(source) }
}

/// Rejects keys the format does not define (and `weighting`, which moved to the command line).
fn check_keys(table: &toml::Table, path: &Path) -> Result<()> {
    if table.contains_key("weighting") {
        return Err(KinematicsError::WeightingInRobotFile { path: path.to_path_buf() });
    }
    let unknown = |t: &toml::Table, known: &[&str], name: &dyn Fn() -> String| -> Result<()> {
        match t.keys().find(|k| !known.contains(&k.as_str())) {
            Some(key) => {
                Err(KinematicsError::UnknownKey { path: path.to_path_buf(), table: name(), key: key.clone() })
            }
            None => Ok(()),
        }
    };
    unknown(table, TOP_KEYS, &|| "the top level".into())?;
    for which in ["tool", "base"] {
        if let Some(toml::Value::Table(t)) = table.get(which) {
            unknown(t, POSE_KEYS, &|| which.to_string())?;
        }
    }
    if let Some(toml::Value::Array(links)) = table.get("link") {
        for (i, l) in links.iter().enumerate() {
            let toml::Value::Table(l) = l else { continue };
            unknown(l, LINK_KEYS, &|| format!("link {}", i + 1))?;
            if let Some(toml::Value::Table(t)) = l.get("inertial") {
                unknown(t, INERTIAL_KEYS, &|| format!("link {} inertial", i + 1))?;
            }
        }
    }
    Ok(())
}

/// Parses the text of a D-H robot file; `path` names it in errors and anchors relative mesh paths.
pub fn parse_dh_robot(text: &str, path: &Path) -> Result<RobotDescription> {
    let bad = |problem: RobotFileProblem| KinematicsError::RobotFile { path: path.to_path_buf(), problem };
    let table: toml::Table = toml::from_str(text).map_err(|e| toml_error(e, text, path))?;
    check_keys(&table, path)?;
    let spec: RobotSpec = toml::from_str(text).map_err(|e| toml_error(e, text, path))?;
    if spec.links.is_empty() {
        return Err(bad(RobotFileProblem::NoLinks));
    }
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let mut joints = Vec::with_capacity(spec.links.len());
    let mut bodies = vec![LinkBody { name: "base".into(), ..Default::default() }];
    for (i, l) in spec.links.into_iter().enumerate() {
        let k = i + 1;
        let link_name = l.name.clone().unwrap_or_else(|| format!("link{k}"));
        let joint_name = l.joint.clone().unwrap_or_else(|| format!("joint{k}"));
        let invalid = |item: Item, name: &str, problem: ParameterProblem| KinematicsError::InvalidParameter {
            path: path.to_path_buf(),
            item,
            name: name.to_string(),
            problem,
        };
        for (parameter, value) in [("a", l.a), ("d", l.d), ("alpha", l.alpha), ("theta", l.theta)] {
            if !value.is_finite() {
                return Err(invalid(
                    Item::Link,
                    &link_name,
                    ParameterProblem::DhNotFinite { parameter, value },
                ));
            }
        }
        let limits = match (l.lower, l.upper) {
            (None, None) => None,
            (Some(lower), Some(upper)) => Some(Limits { lower, upper }),
            _ => return Err(invalid(Item::Joint, &joint_name, ParameterProblem::HalfLimits)),
        };
        let dh = DhLink { a: l.a, d: l.d, alpha: l.alpha, theta: l.theta, kind: l.kind };
        joints.push(dh.joint(joint_name, limits));
        let mut body = LinkBody { name: link_name, ..Default::default() };
        if let Some(inertial) = l.inertial {
            let inertia =
                inertial.inertia.map(|m| Matrix3::from_fn(|r, c| m[r][c])).unwrap_or_else(Matrix3::zeros);
            if (inertia - inertia.transpose()).norm() > 1e-9 * (1.0 + inertia.norm()) {
                return Err(invalid(Item::Link, &body.name, ParameterProblem::InertiaNotSymmetric));
            }
            body.inertials.push((
                Isometry3::identity(),
                Inertial { mass: inertial.mass, com: inertial.com.into(), inertia_com: inertia },
            ));
        }
        body.objects = l.objects.into_iter().map(|o| o.into_shape(&dir)).collect();
        bodies.push(body);
    }
    let tool = spec.tool.map(|t| t.iso()).unwrap_or_else(Isometry3::identity);
    let mut chain = Chain::new(spec.name, joints, bodies, tool).map_err(|e| relocate(e, path))?;
    if let Some(b) = spec.base {
        chain.base = b.iso();
    }
    chain.validate(path)?;
    let gravity = spec.gravity.map(Vector3::from).unwrap_or_else(|| Settings::default().gravity);
    if !gravity.iter().all(|v| v.is_finite()) {
        return Err(bad(RobotFileProblem::GravityNotFinite { gravity: gravity.into() }));
    }
    for (name, q) in &spec.configurations {
        chain
            .check_q(q)
            .map_err(|e| bad(RobotFileProblem::Configuration { name: name.clone(), source: Box::new(e) }))?;
    }
    Ok(RobotDescription {
        chain,
        settings: Settings { gravity, configurations: spec.configurations, surroundings: Vec::new() },
    })
}

/// Puts the file's path into an error raised by code that did not know it.
fn relocate(e: KinematicsError, path: &Path) -> KinematicsError {
    match e {
        KinematicsError::InvalidParameter { item, name, problem, .. } => {
            KinematicsError::InvalidParameter { path: path.to_path_buf(), item, name, problem }
        }
        other => other,
    }
}
