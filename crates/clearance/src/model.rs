//! The constant clearance model of one robot in one scene: every link's collision shapes in
//! its link frame and every obstacle's shape in the base frame, as parry shapes, built once
//! ([`ClearanceModel::new`]) and read by every query.

use faultline_kinematics::{Chain, JointKind};

use crate::error::{ClearanceError, Result};
use crate::scene::Scene;
use crate::shapes::{link_shape, obstacle_shape, MeshFailure, MeshMode, Placed};

/// What building the model decided for the user, naming the link it concerns.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Notice {
    /// A link without `<collision>` geometry: its visual geometry stands in.
    VisualForCollision {
        /// The link's name.
        link: String,
    },
    /// A link with neither collision nor visual geometry but interest objects (a D-H robot
    /// file's `[[link.objects]]`): the objects stand in.
    ObjectsForCollision {
        /// The link's name.
        link: String,
    },
    /// A link with neither collision nor visual geometry: it can hit nothing.
    NoGeometry {
        /// The link's name.
        link: String,
    },
    /// A shape without volume or surface (a polyline, points, an unknown kind) is left out.
    ShapeLeftOut {
        /// The link's name.
        link: String,
        /// The geometry's kind.
        kind: &'static str,
    },
}

impl std::fmt::Display for Notice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Notice::VisualForCollision { link } => {
                write!(
                    f,
                    "link '{link}' has no collision geometry: its visual geometry is used for clearance"
                )
            }
            Notice::ObjectsForCollision { link } => {
                write!(f, "link '{link}' has no collision or visual geometry: its interest objects are used for clearance")
            }
            Notice::NoGeometry { link } => write!(f, "link '{link}' has no geometry: it hits nothing"),
            Notice::ShapeLeftOut { link, kind } => {
                write!(f, "link '{link}': a {kind} has no volume or surface and is left out of clearance")
            }
        }
    }
}

/// The collision model: link shapes (link frames) and obstacle shapes (base frame).
#[derive(Debug, Clone)]
pub struct ClearanceModel {
    /// `links[k]`: link k's shapes in its frame (k = 0..=n; link 0 never moves).
    pub(crate) links: Vec<Vec<Placed>>,
    /// `link_names[k]`: link k's name in the robot file.
    link_names: Vec<String>,
    /// The obstacles' shapes, base frame.
    pub(crate) obstacles: Vec<Placed>,
    /// The obstacles' names.
    obstacle_names: Vec<String>,
    /// The joints' kinds.
    pub(crate) kinds: Vec<JointKind>,
    /// The arm's length scale, m (sampling and tolerances follow it).
    pub(crate) scale: f64,
    /// How meshes were made.
    mode: MeshMode,
    /// What building decided.
    notices: Vec<Notice>,
}

/// The name of a geometry's kind, for notices.
fn kind_name(g: &faultline_kinematics::Geometry) -> &'static str {
    use faultline_kinematics::Geometry as G;
    match g {
        G::Polyline { .. } => "polyline",
        G::Points { .. } => "point set",
        _ => "shape",
    }
}

impl ClearanceModel {
    /// Builds the model of `chain` in `scene`: each link's `<collision>` shapes (its visual
    /// shapes, else its interest objects, with a notice, when it has none), meshes as `mode`
    /// says; each obstacle's shape.
    pub fn new(chain: &Chain, scene: &Scene, mode: MeshMode) -> Result<ClearanceModel> {
        let mut notices = Vec::new();
        let mut links = Vec::with_capacity(chain.bodies.len());
        for body in &chain.bodies {
            let source = if !body.collision.is_empty() {
                &body.collision
            } else if !body.visual.is_empty() {
                notices.push(Notice::VisualForCollision { link: body.name.clone() });
                &body.visual
            } else if !body.objects.is_empty() {
                notices.push(Notice::ObjectsForCollision { link: body.name.clone() });
                &body.objects
            } else {
                notices.push(Notice::NoGeometry { link: body.name.clone() });
                &body.collision
            };
            let mut shapes = Vec::with_capacity(source.len());
            for s in source {
                match link_shape(&s.pose, &s.geometry, mode) {
                    Ok(Some(p)) => shapes.push(p),
                    Ok(None) => notices
                        .push(Notice::ShapeLeftOut { link: body.name.clone(), kind: kind_name(&s.geometry) }),
                    Err(MeshFailure::Load(e)) => {
                        return Err(ClearanceError::LinkMesh { link: body.name.clone(), source: Box::new(e) })
                    }
                    Err(MeshFailure::Empty) => {
                        return Err(ClearanceError::EmptyLinkMesh { link: body.name.clone() })
                    }
                }
            }
            links.push(shapes);
        }
        let mut obstacles = Vec::with_capacity(scene.obstacles().len());
        for o in scene.obstacles() {
            let p = obstacle_shape(&o.pose, &o.shape, mode).map_err(|e| match e {
                MeshFailure::Load(e) => {
                    ClearanceError::ObstacleMesh { obstacle: o.name.clone(), source: Box::new(e) }
                }
                MeshFailure::Empty => ClearanceError::Obstacle {
                    file: scene.file().map(Into::into),
                    obstacle: o.name.clone(),
                    problem: crate::error::ObstacleProblem::EmptyMesh,
                },
            })?;
            obstacles.push(p);
        }
        Ok(ClearanceModel {
            links,
            link_names: chain.bodies.iter().map(|b| b.name.clone()).collect(),
            obstacles,
            obstacle_names: scene.obstacles().iter().map(|o| o.name.clone()).collect(),
            kinds: chain.joints.iter().map(|j| j.kind).collect(),
            scale: chain.length_scale().max(f64::MIN_POSITIVE),
            mode,
            notices,
        })
    }

    /// Joints of the chain, n.
    pub fn dof(&self) -> usize {
        self.kinds.len()
    }

    /// Link k's name in the robot file (k = 0..=n).
    pub fn link_name(&self, link: usize) -> &str {
        &self.link_names[link]
    }

    /// The obstacle's name (its position in the scene, from 0).
    pub fn obstacle_name(&self, obstacle: usize) -> &str {
        &self.obstacle_names[obstacle]
    }

    /// Collision shapes on link k (k = 0..=n).
    pub fn shape_count(&self, link: usize) -> usize {
        self.links[link].len()
    }

    /// How meshes were made (triangle surfaces or convex hulls).
    pub fn mesh_mode(&self) -> MeshMode {
        self.mode
    }

    /// What building decided (links without collision geometry, shapes left out).
    pub fn notices(&self) -> &[Notice] {
        &self.notices
    }
}
