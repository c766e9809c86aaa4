//! Robot objects: each link's interest object (its explicit objects, else its collision
//! geometry, else its visual geometry) or its physical inertials, reduced to [`Moments`] in
//! the link's own frame.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use faultline_kinematics::{Chain, Geometry, LinkBody, Shape};

use crate::error::{MomentsError, Result};
use crate::mesh::TriangleMesh;
use crate::moments::Moments;
use crate::notice::Notice;
use crate::policy::{MeshObject, MeshPolicy};
use crate::sources::{Capsule, Cuboid, Curve, Cylinder, Ellipsoid, Points, Source, Sphere, Surface};

/// Which weighting defines a link's object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Weighting {
    /// The link's geometry (objects, else collision, else visual), ρ = each shape's density
    /// or 1 (per m, m² or m³).
    #[default]
    Geometry,
    /// The link's physical inertials (ρ = its mass density, kg/m³): m in kg, I in kg·m².
    Inertial,
}

impl Weighting {
    /// The lower-case name (`geometry`, `inertial`).
    pub fn as_str(self) -> &'static str {
        match self {
            Weighting::Geometry => "geometry",
            Weighting::Inertial => "inertial",
        }
    }
}

impl std::str::FromStr for Weighting {
    type Err = MomentsError;
    /// Parses `geometry` or `inertial` (any case); else [`MomentsError::UnknownWeighting`].
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "geometry" => Ok(Weighting::Geometry),
            "inertial" => Ok(Weighting::Inertial),
            _ => Err(MomentsError::UnknownWeighting { text: s.to_string() }),
        }
    }
}

/// The moments of every link's object, each in its own link frame: index k is link k, for
/// k = 0..=n (index 0 the base link, never moved by a joint, included so that the indices
/// match `chain.bodies`), plus the notices (policy choices, fallbacks, likely-millimetre
/// meshes), each naming its link ([`Notice::link`]). Meshes used twice are read once.
///
/// ```
/// use faultline_kinematics::{Chain, Geometry, LinkBody, Shape};
/// use faultline_moments::{link_moments, MeshPolicy, Weighting};
/// use nalgebra::{Isometry3, Vector3};
/// let cube = Shape { pose: Isometry3::identity(), geometry: Geometry::Box { size: Vector3::new(1.0, 1.0, 1.0) }, density: None };
/// let body = LinkBody { name: "base".into(), collision: vec![cube], ..Default::default() };
/// let chain = Chain::new("one", vec![], vec![body], Isometry3::identity()).unwrap();
/// let (moments, _notices) = link_moments(&chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
/// assert_eq!(moments[0].m, 1.0);
/// ```
pub fn link_moments(
    chain: &Chain,
    weighting: Weighting,
    policy: MeshPolicy,
) -> Result<(Vec<Moments>, Vec<Notice>)> {
    let mut cache = MeshCache::default();
    let mut notices = Vec::new();
    let mut out = Vec::with_capacity(chain.bodies.len());
    for (k, body) in chain.bodies.iter().enumerate() {
        let m = body_moments(body, weighting, policy, &mut cache, &mut notices)
            .map_err(|e| MomentsError::Link { index: k, link: body.name.clone(), source: Box::new(e) })?;
        out.push(m);
    }
    Ok((out, notices))
}

/// Reads each mesh file (per scale and policy) once, and remembers the notices reading it
/// gave, so that every link using the mesh reports them.
#[derive(Debug, Default)]
pub struct MeshCache {
    meshes: HashMap<MeshKey, (MeshObject, Vec<Notice>)>,
}

/// A mesh file, its scale (bit patterns) and the policy it was read under.
type MeshKey = (PathBuf, [u64; 3], &'static str);

/// The moments of one link body's object in the link frame (see [`link_moments`]), notices
/// appended to `notices`; meshes are read through `cache`.
pub fn body_moments(
    body: &LinkBody,
    weighting: Weighting,
    policy: MeshPolicy,
    cache: &mut MeshCache,
    notices: &mut Vec<Notice>,
) -> Result<Moments> {
    match weighting {
        Weighting::Inertial => {
            if body.inertials.is_empty() {
                notices.push(Notice::NoInertial { link: body.name.clone() });
            }
            Ok(body
                .inertials
                .iter()
                .map(|(pose, i)| Moments::from_inertial(i.mass, i.com, i.inertia_com).transformed(pose))
                .sum())
        }
        Weighting::Geometry => {
            let (shapes, what) = if !body.objects.is_empty() {
                (&body.objects, "objects")
            } else if !body.collision.is_empty() {
                (&body.collision, "collision")
            } else {
                (&body.visual, "visual")
            };
            if shapes.is_empty() {
                notices.push(Notice::NoGeometry { link: body.name.clone() });
            } else if what == "visual" {
                notices.push(Notice::VisualFallback { link: body.name.clone() });
            }
            let mut local = Vec::new();
            let mut total = Moments::zero();
            for shape in shapes {
                total += shape_moments(shape, policy, cache, &mut local)?;
            }
            notices.extend(local.into_iter().map(|n| n.on_link(&body.name)));
            Ok(total)
        }
    }
}

/// The moments of one shape in the frame holding it (its pose applied), under its density
/// (or 1); meshes are read through `cache` and interpreted under `policy`.
pub fn shape_moments(
    shape: &Shape,
    policy: MeshPolicy,
    cache: &mut MeshCache,
    notices: &mut Vec<Notice>,
) -> Result<Moments> {
    let rho = shape.density.unwrap_or(1.0);
    if !rho.is_finite() {
        return Err(MomentsError::NonFinite { what: "shape density", at: None, value: rho });
    }
    let local = match &shape.geometry {
        Geometry::Mesh { path, scale, .. } => {
            let key =
                (path.clone(), [scale.x.to_bits(), scale.y.to_bits(), scale.z.to_bits()], policy.as_str());
            if let Some((obj, read)) = cache.meshes.get(&key) {
                notices.extend(read.iter().cloned());
                obj.moments(rho)
            } else {
                let mut read = Vec::new();
                let obj = read_mesh(path, scale, policy, &mut read)?;
                let m = obj.moments(rho);
                notices.extend(read.iter().cloned());
                cache.meshes.insert(key, (obj, read));
                m
            }
        }
        Geometry::Box { size } => Cuboid::new(*size)?.moments(rho),
        Geometry::Cylinder { radius, length } => Cylinder::new(*radius, *length)?.moments(rho),
        Geometry::Sphere { radius } => Sphere::new(*radius)?.moments(rho),
        Geometry::Ellipsoid { radii } => Ellipsoid::new(*radii)?.moments(rho),
        Geometry::Capsule { radius, length } => Capsule::new(*radius, *length)?.moments(rho),
        Geometry::Polyline { points } => Curve::polyline(points)?.moments(rho),
        Geometry::Triangles { vertices, triangles } => {
            // named by the object's type in the robot file; the caller adds the link
            let name = Path::new("`triangles` object");
            Surface::new(TriangleMesh::named(vertices.clone(), triangles.clone(), name)?).moments(rho)
        }
        Geometry::Points { points, weights } => Points::new(points.clone(), weights.clone())?.moments(rho),
    };
    let pose = &shape.pose;
    let ok = pose.translation.vector.iter().all(|v| v.is_finite())
        && pose.rotation.coords.iter().all(|v| v.is_finite());
    if !ok {
        return Err(MomentsError::InvalidShape {
            shape: "shape",
            problem: crate::error::ShapeProblem::PoseNotFinite,
        });
    }
    Ok(local.transformed(pose))
}

#[cfg(feature = "mesh-files")]
fn read_mesh(
    path: &std::path::Path,
    scale: &nalgebra::Vector3<f64>,
    policy: MeshPolicy,
    notices: &mut Vec<Notice>,
) -> Result<MeshObject> {
    crate::load::load_mesh_object(path, scale, policy, notices)
}

/// Without the `mesh-files` feature a mesh shape is [`MomentsError::MeshFilesDisabled`].
#[cfg(not(feature = "mesh-files"))]
fn read_mesh(
    path: &std::path::Path,
    _scale: &nalgebra::Vector3<f64>,
    _policy: MeshPolicy,
    _notices: &mut Vec<Notice>,
) -> Result<MeshObject> {
    Err(MomentsError::MeshFilesDisabled { path: path.to_path_buf() })
}
