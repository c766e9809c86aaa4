//! The MJCF model as faultline reads it: the `<worldbody>` body tree with each body's
//! frame, joints, geoms and inertials (all in the body's frame), the mesh assets, the
//! gravity and the keyframes, with defaults applied and every number checked.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Matrix3, Translation3, Vector3};

use super::defaults::{Attrs, Defaults};
use super::orient::{z2vec, Compiler};
use super::problem::MjcfProblem;
use super::xml::Node;
use crate::chain::{Geometry, Inertial, JointKind, Shape};

/// How an MJCF joint moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    /// hinge or slide: a chain joint.
    Moving(JointKind),
    Ball,
    Free,
}

/// One `<joint>` (or `<freejoint>`), in its body's frame.
#[derive(Debug, Clone)]
pub(super) struct MjJoint {
    pub(super) name: String,
    pub(super) kind: Kind,
    /// Anchor, m, body frame.
    pub(super) pos: Vector3<f64>,
    /// Unit axis, body frame.
    pub(super) axis: Vector3<f64>,
    /// Range (rad or m) when limited.
    pub(super) range: Option<(f64, f64)>,
    /// `ref` (rad or m): qpos0, where the joint's motion is the identity.
    pub(super) reference: f64,
}

/// One `<body>` (index 0 is the world).
#[derive(Debug, Clone)]
pub(super) struct MjBody {
    pub(super) name: String,
    pub(super) parent: Option<usize>,
    pub(super) children: Vec<usize>,
    /// Pose in the parent body's frame.
    pub(super) frame: Isometry3<f64>,
    pub(super) joints: Vec<MjJoint>,
    /// Inertials, each with its frame in the body frame.
    pub(super) inertials: Vec<(Isometry3<f64>, Inertial)>,
    pub(super) collision: Vec<Shape>,
    /// Each collision geom's name (its `name`, else `BODY:geomK`, K its index in the body).
    pub(super) collision_names: Vec<String>,
    pub(super) visual: Vec<Shape>,
}

/// The read model.
#[derive(Debug, Clone)]
pub(super) struct Model {
    pub(super) name: String,
    pub(super) bodies: Vec<MjBody>,
    pub(super) gravity: Vector3<f64>,
    /// (name, qpos) per `<key>`.
    pub(super) keys: Vec<(String, Vec<f64>)>,
    /// Geoms skipped (planes), as (body, geom) pairs.
    pub(super) skipped: Vec<(String, String)>,
}

struct Reader<'a> {
    defaults: Defaults,
    compiler: Compiler,
    meshes: HashMap<String, (PathBuf, String, Vector3<f64>)>,
    bodies: Vec<MjBody>,
    skipped: Vec<(String, String)>,
    dir: &'a Path,
}

impl Model {
    pub(super) fn read(root: &Node, path: &Path) -> Result<Self, MjcfProblem> {
        let dir = path.parent().unwrap_or(Path::new(""));
        let defaults = Defaults::read(root)?;
        let compiler = Compiler::read(root)?;
        let mut r = Reader {
            defaults,
            compiler,
            meshes: HashMap::new(),
            bodies: Vec::new(),
            skipped: Vec::new(),
            dir,
        };
        for asset in root.children.iter().filter(|n| n.name == "asset") {
            for mesh in asset.children.iter().filter(|n| n.name == "mesh") {
                r.mesh_asset(mesh)?;
            }
        }
        let mut gravity = Vector3::new(0.0, 0.0, -9.81);
        for option in root.children.iter().filter(|n| n.name == "option") {
            let g = Attrs::own(option).array("gravity", gravity.into())?;
            gravity = Vector3::from(g);
        }
        let world = root.children.iter().filter(|n| n.name == "worldbody").collect::<Vec<_>>();
        if world.is_empty() {
            return Err(MjcfProblem::NoWorldbody);
        }
        r.bodies.push(MjBody {
            name: "world".into(),
            parent: None,
            children: Vec::new(),
            frame: Isometry3::identity(),
            joints: Vec::new(),
            inertials: Vec::new(),
            collision: Vec::new(),
            collision_names: Vec::new(),
            visual: Vec::new(),
        });
        for w in world {
            r.body_contents(w, 0, "main")?;
        }
        let mut seen = HashMap::new();
        for b in &r.bodies {
            if seen.insert(b.name.as_str(), ()).is_some() {
                return Err(MjcfProblem::DuplicateBody { body: b.name.clone() });
            }
        }
        let mut keys = Vec::new();
        for (k, key) in root
            .children
            .iter()
            .filter(|n| n.name == "keyframe")
            .flat_map(|n| n.children.iter().filter(|c| c.name == "key"))
            .enumerate()
        {
            let a = Attrs::own(key);
            let name = key.attr("name").map_or_else(|| format!("key{k}"), str::to_string);
            if let Some(q) = a.numbers("qpos", 0, usize::MAX)? {
                keys.push((name, q));
            }
        }
        let name = root.attr("model").unwrap_or("MuJoCo Model").to_string();
        Ok(Model { name, bodies: r.bodies, gravity, keys, skipped: r.skipped })
    }

    /// Each joint's qpos address (bodies in file order, joints in body order; free 7, ball 4, else 1) and nq.
    pub(super) fn qpos_addresses(&self) -> (HashMap<(usize, usize), usize>, usize) {
        let mut out = HashMap::new();
        let mut adr = 0;
        for (b, body) in self.bodies.iter().enumerate() {
            for (j, joint) in body.joints.iter().enumerate() {
                out.insert((b, j), adr);
                adr += match joint.kind {
                    Kind::Free => 7,
                    Kind::Ball => 4,
                    Kind::Moving(_) => 1,
                };
            }
        }
        (out, adr)
    }
}

impl Reader<'_> {
    fn mesh_asset(&mut self, node: &Node) -> Result<(), MjcfProblem> {
        let a = self.defaults.resolve(node, "main")?;
        let file = a
            .get("file")
            .ok_or_else(|| MjcfProblem::MissingAttribute { element: a.element.clone(), attribute: "file" })?
            .to_string();
        let name = match a.get("name") {
            Some(n) => n.to_string(),
            None => Path::new(&file).file_stem().and_then(|s| s.to_str()).unwrap_or(&file).to_string(),
        };
        let scale = Vector3::from(a.array("scale", [1.0; 3])?);
        let written = Path::new(&file);
        let resolved = if written.is_absolute() {
            written.to_path_buf()
        } else {
            self.dir.join(&self.compiler.meshdir).join(written)
        };
        if !resolved.is_file() {
            return Err(MjcfProblem::MissingMeshFile { mesh: name, file: resolved });
        }
        self.meshes.insert(name, (resolved, file, scale));
        Ok(())
    }

    /// Reads the elements of `node` (a `<worldbody>` or `<body>`) into body `index`.
    fn body_contents(&mut self, node: &Node, index: usize, class: &str) -> Result<(), MjcfProblem> {
        let class = node.attr("childclass").unwrap_or(class).to_string();
        if !self.defaults.has(&class) {
            return Err(MjcfProblem::UnknownClass { element: node.describe(), class });
        }
        let mut explicit = Vec::new();
        let mut geom_inertials = Vec::new();
        let mut mesh_geom = None;
        for child in &node.children {
            match child.name.as_str() {
                "body" => {
                    let a = Attrs::own(child);
                    let k = self.bodies.len();
                    let name = child.attr("name").map_or_else(|| format!("body{k}"), str::to_string);
                    self.bodies.push(MjBody {
                        name,
                        parent: Some(index),
                        children: Vec::new(),
                        frame: self.compiler.frame(&a)?,
                        joints: Vec::new(),
                        inertials: Vec::new(),
                        collision: Vec::new(),
                        collision_names: Vec::new(),
                        visual: Vec::new(),
                    });
                    self.bodies[index].children.push(k);
                    self.body_contents(child, k, &class)?;
                }
                "joint" | "freejoint" => {
                    let j = self.joint(child, index, &class)?;
                    self.bodies[index].joints.push(j);
                }
                "inertial" => explicit.push(self.inertial(child)?),
                "geom" => {
                    let a = self.defaults.resolve(child, &class)?;
                    if let Some((shape, visual, inertial)) = self.geom(&a, index)? {
                        match inertial {
                            GeomMass::Solid(i) => geom_inertials.push(i),
                            GeomMass::Mesh => mesh_geom = mesh_geom.or(Some(a.element.clone())),
                        }
                        let body = &mut self.bodies[index];
                        if visual {
                            body.visual.push(shape)
                        } else {
                            let name = a.get("name").map_or_else(
                                || format!("{}:geom{}", body.name, body.collision.len()),
                                str::to_string,
                            );
                            body.collision_names.push(name);
                            body.collision.push(shape)
                        }
                    }
                }
                "frame" | "replicate" | "attach" | "composite" | "flexcomp" => {
                    return Err(MjcfProblem::UnsupportedElement {
                        element: child.name.clone(),
                        body: self.bodies[index].name.clone(),
                    })
                }
                _ => {}
            }
        }
        let from_geoms = match self.compiler.inertiafromgeom {
            Some(v) => v,
            None => explicit.is_empty(),
        };
        let inertials = if from_geoms && index != 0 {
            if let Some(geom) = mesh_geom {
                return Err(MjcfProblem::MeshInertia { body: self.bodies[index].name.clone(), geom });
            }
            geom_inertials
        } else {
            explicit
        };
        self.bodies[index].inertials = inertials;
        Ok(())
    }

    fn joint(&self, node: &Node, body: usize, class: &str) -> Result<MjJoint, MjcfProblem> {
        let a = self.defaults.resolve(node, class)?;
        let body_name = self.bodies[body].name.clone();
        let name = a.get("name").map_or_else(|| format!("{body_name}_joint"), str::to_string);
        let kind = if node.name == "freejoint" { "free" } else { a.get("type").unwrap_or("hinge") };
        let kind = match kind {
            "hinge" => Kind::Moving(JointKind::Revolute),
            "slide" => Kind::Moving(JointKind::Prismatic),
            "ball" => Kind::Ball,
            "free" => Kind::Free,
            other => {
                return Err(MjcfProblem::UnknownJointType {
                    joint: name,
                    body: body_name,
                    kind: crate::error::one_line(other),
                })
            }
        };
        let pos = Vector3::from(a.array("pos", [0.0; 3])?);
        let axis_written = a.array("axis", [0.0, 0.0, 1.0])?;
        let mut axis = Vector3::z();
        if let Kind::Moving(_) = kind {
            axis = Vector3::from(axis_written)
                .try_normalize(0.0)
                .filter(|v| v.iter().all(|x| x.is_finite()))
                .ok_or(MjcfProblem::ZeroAxis {
                    joint: name.clone(),
                    body: body_name.clone(),
                    axis: axis_written,
                })?;
        }
        let unit = if kind == Kind::Moving(JointKind::Revolute) { self.compiler.angle } else { 1.0 };
        let written = a.numbers("range", 2, 2)?;
        let limited = match a.flag("limited", None)? {
            Some(v) => v,
            None => self.compiler.autolimits && written.is_some(),
        };
        let range = match (limited, written) {
            (true, Some(r)) => Some((r[0] * unit, r[1] * unit)),
            (true, None) => Some((0.0, 0.0)),
            (false, _) => None,
        };
        if let Some((lower, upper)) = range {
            if lower > upper {
                return Err(MjcfProblem::RangeReversed { joint: name, lower, upper });
            }
        }
        let reference = a.number("ref", 0.0)? * unit;
        Ok(MjJoint { name, kind, pos, axis, range, reference })
    }

    fn inertial(&self, node: &Node) -> Result<(Isometry3<f64>, Inertial), MjcfProblem> {
        let a = Attrs::own(node);
        let frame = self.compiler.frame(&a)?;
        let mass = a.number("mass", 0.0)?;
        if mass < 0.0 {
            return Err(MjcfProblem::BadAttribute {
                element: a.element.clone(),
                attribute: "mass".into(),
                value: mass.to_string(),
                expected: "a mass not below zero",
            });
        }
        let inertia = if let Some(f) = a.numbers("fullinertia", 6, 6)? {
            Matrix3::new(f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2])
        } else if let Some(d) = a.numbers("diaginertia", 3, 3)? {
            Matrix3::from_diagonal(&Vector3::new(d[0], d[1], d[2]))
        } else {
            return Err(MjcfProblem::MissingAttribute {
                element: a.element.clone(),
                attribute: "diaginertia",
            });
        };
        Ok((frame, Inertial { mass, com: Vector3::zeros(), inertia_com: inertia }))
    }

    /// A geom's shape (in the body frame), whether it is visual only (contype and
    /// conaffinity both 0), and its mass properties; `None` for a plane (skipped).
    fn geom(&mut self, a: &Attrs, body: usize) -> Result<Option<(Shape, bool, GeomMass)>, MjcfProblem> {
        let kind = a.get("type").unwrap_or("sphere").to_string();
        let mut size = a.numbers("size", 0, 3)?.unwrap_or_default();
        if size.iter().any(|&s| s < 0.0) {
            return Err(MjcfProblem::BadSize { element: a.element.clone(), size });
        }
        size.resize(3, 0.0);
        let mut frame = self.compiler.frame(a)?;
        if let Some(ft) = a.numbers("fromto", 6, 6)? {
            if matches!(kind.as_str(), "capsule" | "cylinder" | "box" | "ellipsoid") {
                let from = Vector3::new(ft[0], ft[1], ft[2]);
                let to = Vector3::new(ft[3], ft[4], ft[5]);
                frame = Isometry3::from_parts(Translation3::from((from + to) / 2.0), z2vec(&(from - to)));
                let half = (to - from).norm() / 2.0;
                if matches!(kind.as_str(), "capsule" | "cylinder") {
                    size[1] = half;
                } else {
                    size[1] = size[0];
                    size[2] = half;
                }
            }
        }
        let visual = a.integer("contype", 1)? == 0 && a.integer("conaffinity", 1)? == 0;
        let [s0, s1, s2] = [size[0], size[1], size[2]];
        let pi = std::f64::consts::PI;
        // (geometry, volume, principal inertia per unit mass)
        let (geometry, volume, unit) = match kind.as_str() {
            "plane" => {
                self.skipped.push((self.bodies[body].name.clone(), a.element.clone()));
                return Ok(None);
            }
            "sphere" => {
                (Geometry::Sphere { radius: s0 }, 4.0 / 3.0 * pi * s0.powi(3), Vector3::repeat(0.4 * s0 * s0))
            }
            "capsule" => {
                let (r, h) = (s0, 2.0 * s1);
                let volume = pi * r * r * h + 4.0 / 3.0 * pi * r.powi(3);
                let sphere = 4.0 * r / (4.0 * r + 3.0 * h);
                let cyl = 1.0 - sphere;
                let t = cyl * (3.0 * r * r + h * h) / 12.0
                    + 0.4 * sphere * r * r
                    + sphere * h * (3.0 * r + 2.0 * h) / 8.0;
                let z = cyl * r * r / 2.0 + 0.4 * sphere * r * r;
                (Geometry::Capsule { radius: r, length: h }, volume, Vector3::new(t, t, z))
            }
            "cylinder" => {
                let (r, h) = (s0, 2.0 * s1);
                let t = (3.0 * r * r + h * h) / 12.0;
                (Geometry::Cylinder { radius: r, length: h }, pi * r * r * h, Vector3::new(t, t, r * r / 2.0))
            }
            "ellipsoid" => (
                Geometry::Ellipsoid { radii: Vector3::new(s0, s1, s2) },
                4.0 / 3.0 * pi * s0 * s1 * s2,
                Vector3::new(s1 * s1 + s2 * s2, s0 * s0 + s2 * s2, s0 * s0 + s1 * s1) / 5.0,
            ),
            "box" => {
                let e = Vector3::new(2.0 * s0, 2.0 * s1, 2.0 * s2);
                (
                    Geometry::Box { size: e },
                    e.x * e.y * e.z,
                    Vector3::new(e.y * e.y + e.z * e.z, e.x * e.x + e.z * e.z, e.x * e.x + e.y * e.y) / 12.0,
                )
            }
            "mesh" => {
                let mesh = a.get("mesh").ok_or_else(|| MjcfProblem::MissingAttribute {
                    element: a.element.clone(),
                    attribute: "mesh",
                })?;
                let (path, uri, scale) = self.meshes.get(mesh).cloned().ok_or_else(|| {
                    MjcfProblem::UnknownMesh { element: a.element.clone(), mesh: mesh.to_string() }
                })?;
                let shape =
                    Shape { pose: frame, geometry: Geometry::Mesh { path, uri, scale }, density: None };
                return Ok(Some((shape, visual, GeomMass::Mesh)));
            }
            "hfield" | "sdf" => {
                return Err(MjcfProblem::UnsupportedGeomType { element: a.element.clone(), kind })
            }
            _ => {
                return Err(MjcfProblem::UnknownGeomType {
                    element: a.element.clone(),
                    kind: crate::error::one_line(&kind),
                })
            }
        };
        let mass = match a.get("mass") {
            Some(_) => a.number("mass", 0.0)?,
            None => a.number("density", 1000.0)? * volume,
        };
        if mass < 0.0 {
            return Err(MjcfProblem::BadAttribute {
                element: a.element.clone(),
                attribute: "mass".into(),
                value: mass.to_string(),
                expected: "a mass (or density) not below zero",
            });
        }
        let inertial =
            Inertial { mass, com: Vector3::zeros(), inertia_com: Matrix3::from_diagonal(&(unit * mass)) };
        let shape = Shape { pose: frame, geometry, density: None };
        Ok(Some((shape, visual, GeomMass::Solid((frame, inertial)))))
    }
}

/// A geom's mass properties: a solid primitive's, or a mesh's (not computed).
enum GeomMass {
    Solid((Isometry3<f64>, Inertial)),
    Mesh,
}
