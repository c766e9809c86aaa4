//! The clearance of every joint's failure motion at q against a scene: the failure spec's
//! joint errors q̃ (a calibration bound both ways) handed to faultline-clearance's query.
//! Shared by `faultline clearance` and Python's `Robot.clearance`.

use std::path::Path;

use faultline_clearance::{ClearanceModel, ClearanceScratch, JointClearance, MeshMode, Scene};
use faultline_failures::{joint_index, FailureSpec};
use faultline_kinematics::{Chain, Frames, Robot};
use faultline_redundancy::{
    loops_from, optimize as gradient_projection, wrap_into_limits, ClearanceCost, Criterion, Direction,
    GpOptions, LoopPoint, LoopSearchOptions, SelfMotionLoop, Task, TraceOptions,
};

use crate::resolve::Optimized;

use crate::analysis;
use crate::error::Result;

/// The robot file's own surroundings as a scene (an MJCF worldbody's collision geoms off the
/// chain, [`Robot::surroundings`]), each obstacle named for its geom; None when the file
/// places nothing around the robot (D-H files, URDF). An ellipsoid geom becomes the triangle
/// surface of [`faultline_clearance::ellipsoid_surface`], which contains it (conservative).
pub fn surroundings_scene(robot: &Robot) -> Result<Option<Scene>> {
    use faultline_clearance::{Obstacle, ObstacleShape};
    use faultline_kinematics::Geometry;
    if robot.surroundings.is_empty() {
        return Ok(None);
    }
    let obstacles = robot
        .surroundings
        .iter()
        .filter_map(|s| {
            let shape = match &s.shape.geometry {
                Geometry::Box { size } => ObstacleShape::Box { size: *size },
                Geometry::Cylinder { radius, length } => {
                    ObstacleShape::Cylinder { radius: *radius, length: *length }
                }
                Geometry::Capsule { radius, length } => {
                    ObstacleShape::Capsule { radius: *radius, length: *length }
                }
                Geometry::Sphere { radius } => ObstacleShape::Sphere { radius: *radius },
                Geometry::Mesh { path, scale, .. } => {
                    ObstacleShape::Mesh { path: path.clone(), scale: *scale }
                }
                Geometry::Triangles { vertices, triangles } => ObstacleShape::Triangles {
                    vertices: vertices.clone(),
                    triangles: triangles.iter().map(|t| [t[0] as u32, t[1] as u32, t[2] as u32]).collect(),
                },
                Geometry::Ellipsoid { radii } => {
                    let (vertices, triangles) = faultline_clearance::ellipsoid_surface(radii);
                    ObstacleShape::Triangles { vertices, triangles }
                }
                Geometry::Polyline { .. } | Geometry::Points { .. } => return None,
            };
            Some(Obstacle::new(s.name.clone(), s.shape.pose, shape))
        })
        .collect();
    Ok(Some(Scene::with_file(obstacles, Some(robot.source.clone()))?))
}

/// The scene of `path` (a TOML scene file), or without one the robot file's own
/// surroundings ([`surroundings_scene`]); [`crate::Error::NoScene`] when there is neither.
pub fn scene_for(robot: &Robot, path: Option<&Path>) -> Result<Scene> {
    match path {
        Some(p) => load_scene(p),
        None => {
            surroundings_scene(robot)?.ok_or_else(|| crate::Error::NoScene { robot: robot.source.clone() })
        }
    }
}

/// Reads a scene file (TOML, see `faultline_clearance::scene_file`).
pub fn load_scene(path: &Path) -> Result<Scene> {
    Ok(faultline_clearance::load_scene(path)?)
}

/// The clearance model of `robot` in `scene` (`hull`: meshes as convex hulls).
pub fn model(robot: &Robot, scene: &Scene, hull: bool) -> Result<ClearanceModel> {
    let mode = if hull { MeshMode::Hull } else { MeshMode::Surface };
    Ok(ClearanceModel::new(&robot.chain, scene, mode)?)
}

/// Whether the failure spec's q̃ is a bound both ways (a calibration model).
pub fn both_ways(failure: &str) -> Result<bool> {
    Ok(matches!(
        FailureSpec::parse(failure)?,
        FailureSpec::Calibration(_) | FailureSpec::CalibrationUniform(_)
    ))
}

/// The clearances at q.
#[derive(Debug, Clone, PartialEq)]
pub struct ClearanceReport {
    /// One per joint analysed (every joint, or the one asked for), in joint order.
    pub joints: Vec<JointClearance>,
    /// Whether each q̃ was taken both ways (calibration).
    pub both_ways: bool,
}

/// One joint's clearance as `faultline clearance --json`, Python's `Robot.clearance` and the
/// view report it (the field names are the JSON contract of issue 31: add, never rename).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JointReport {
    /// The joint, 1..n.
    pub joint: usize,
    /// q̃_i of the motion reported, rad or m (for a calibration bound: the worse sign).
    pub q_error: f64,
    /// Distance at the start, m (0 in contact; null when no outboard link has geometry).
    pub start_clearance: Option<f64>,
    /// Smallest distance along the motion, m (0 on contact).
    pub min_clearance: Option<f64>,
    /// Fraction t ∈ [0, 1] of the motion where it occurs (the first contact on contact).
    pub at_fraction: Option<f64>,
    /// Whether the motion touches an obstacle.
    pub contact: bool,
    /// Fraction t of the first contact (to 1e-9), null without contact; 0 for a start in contact.
    pub first_contact_fraction: Option<f64>,
    /// The robot file's name of the closest (or contacting) link.
    pub link: Option<String>,
    /// The scene's name of the closest (or contacting) obstacle.
    pub obstacle: Option<String>,
    /// `clear`, `contact`, `start_in_contact` or `nothing_moves`.
    pub outcome: &'static str,
    /// For a calibration bound: +1 or −1, the direction reported; else null.
    pub direction: Option<f64>,
    /// That link's index 0..=n in the chain (not in the command line's JSON).
    #[serde(skip)]
    pub link_index: Option<usize>,
}

impl ClearanceReport {
    /// Each joint's result in words and numbers, names from `model` (the model it was computed with).
    pub fn reports(&self, model: &ClearanceModel) -> Vec<JointReport> {
        use faultline_clearance::Outcome;
        self.joints
            .iter()
            .map(|c| JointReport {
                joint: c.joint,
                q_error: c.q_error,
                start_clearance: c.start_clearance.is_finite().then_some(c.start_clearance),
                min_clearance: c.min_clearance(),
                at_fraction: c.at_fraction(),
                contact: c.contact(),
                first_contact_fraction: c.first_contact_fraction(),
                link: c.link.map(|k| model.link_name(k).to_string()),
                obstacle: c.obstacle.map(|o| model.obstacle_name(o).to_string()),
                outcome: match c.outcome {
                    Outcome::Clear { .. } => "clear",
                    Outcome::Contact { .. } => "contact",
                    Outcome::StartInContact => "start_in_contact",
                    Outcome::NothingMoves => "nothing_moves",
                },
                direction: self.both_ways.then_some(if c.q_error < 0.0 { -1.0 } else { 1.0 }),
                link_index: c.link,
            })
            .collect()
    }
}

/// The clearance of the failure motions of `failure` (a spec) at `q` against the scene of
/// `clearance`; `joint` (1..n) restricts it to one joint.
pub fn clearance(
    robot: &Robot,
    clearance: &ClearanceModel,
    q: &[f64],
    failure: &str,
    joint: Option<usize>,
) -> Result<ClearanceReport> {
    let n = robot.chain.dof();
    let errors = analysis::joint_errors(robot, q, failure)?.errors;
    let both = both_ways(failure)?;
    let frames = Frames::at(&robot.chain, q)?;
    let mut scratch = ClearanceScratch::new(clearance);
    let indices: Vec<usize> = match joint {
        Some(j) => vec![joint_index(j, n)?],
        None => (0..n).collect(),
    };
    let mut joints = Vec::with_capacity(indices.len());
    for i in indices {
        let e = errors.value[i];
        joints.push(if both {
            clearance.joint_clearance_both(&frames, i, e, &mut scratch)?
        } else {
            clearance.joint_clearance(&frames, i, e, &mut scratch)?
        });
    }
    Ok(ClearanceReport { joints, both_ways: both })
}

/// The clearance criterion (the worst joint's clearance, negated: a cost to minimise) of
/// `failure` in `scene`; `smoothing` (m) > 0 for the soft-min that gradient projection reads.
pub fn criterion(
    robot: &Robot,
    scene: &Scene,
    failure: &str,
    hull: bool,
    smoothing: f64,
) -> Result<ClearanceCost> {
    let failure_model = faultline_failures::parse_failure(failure, robot)?;
    let cost = ClearanceCost::new(
        robot.chain.clone(),
        failure_model,
        model(robot, scene, hull)?,
        both_ways(failure)?,
    );
    Ok(cost.smoothed(smoothing))
}

/// A criterion's global search over self-motion loops by value alone: every traced point
/// inside the limits evaluated (the trace's own step, no gradient).
#[derive(Debug, Clone)]
pub struct LoopSearch {
    /// The loops traced (the one through the start first).
    pub loops: Vec<SelfMotionLoop>,
    /// The smallest value over the points inside the limits (the most clearance).
    pub best: Option<LoopPoint>,
    /// The largest.
    pub worst: Option<LoopPoint>,
    /// The value at the start projected onto the task.
    pub start_value: f64,
    /// Points evaluated.
    pub evaluated: usize,
    /// Per loop, the value at every traced point (inside the limits or not, each at its
    /// 2π-equivalent inside them where it has one), in order; a closed loop's first point
    /// repeated at arc position `length`.
    pub profiles: Vec<Vec<crate::resolve::ProfilePoint>>,
}

/// Traces the self-motion through `start` (every loop of its task value with `all_loops`)
/// and evaluates `criterion` at every traced point inside the limits.
pub fn self_motion_search(
    chain: &Chain,
    task: &Task,
    criterion: &dyn Criterion,
    start: &[f64],
    all_loops: bool,
) -> Result<LoopSearch> {
    let (projected, loops) =
        loops_from(chain, task, start, all_loops, &TraceOptions::default(), &LoopSearchOptions::default())?;
    let mut frames = Frames::at(chain, &projected)?;
    let start_value = criterion.value(&frames, &projected);
    let (mut best, mut worst): (Option<LoopPoint>, Option<LoopPoint>) = (None, None);
    let mut evaluated = 0;
    let mut profiles = Vec::with_capacity(loops.len());
    for (li, lp) in loops.iter().enumerate() {
        let mut profile = Vec::with_capacity(lp.points.len() + 1);
        for (q, &arc) in lp.points.iter().zip(&lp.arc) {
            let wrapped = wrap_into_limits(chain, q);
            frames.update(chain, wrapped.as_deref().unwrap_or(q))?;
            let value = criterion.value(&frames, wrapped.as_deref().unwrap_or(q));
            profile.push(crate::resolve::ProfilePoint { arc, cost: value, feasible: wrapped.is_some() });
            let Some(w) = wrapped else { continue };
            evaluated += 1;
            if !value.is_finite() {
                continue;
            }
            let point = LoopPoint { q: w, value, loop_index: li, arc, at_limit: false };
            if best.as_ref().is_none_or(|b| value < b.value) {
                best = Some(point.clone());
            }
            if worst.as_ref().is_none_or(|b| value > b.value) {
                worst = Some(point);
            }
        }
        if let (true, Some(first)) = (lp.closed, profile.first().copied()) {
            profile.push(crate::resolve::ProfilePoint { arc: lp.length, ..first });
        }
        profiles.push(profile);
    }
    Ok(LoopSearch { loops, best, worst, start_value, evaluated, profiles })
}

/// Gradient projection on the smoothed clearance criterion (built with `smoothing` > 0: the
/// soft-min over joints, its gradient by central differences) from `start`, the hand held on
/// `task`; the field names are those of `faultline optimize --json`. `Direction::Best` is
/// the most clearance (the criterion is minus the clearance).
pub fn optimize(
    chain: &Chain,
    task: &Task,
    criterion: &ClearanceCost,
    start: &[f64],
    direction: Direction,
) -> Result<Optimized> {
    let opt =
        gradient_projection(chain, task, criterion, start, &GpOptions { direction, ..GpOptions::default() })?;
    let frames = Frames::at(chain, &opt.q)?;
    Ok(Optimized {
        start_q: start.to_vec(),
        task_error: task.error_norm(&frames),
        q: opt.q.clone(),
        start_cost: opt.start_value,
        cost: opt.value,
        projected_gradient_norm: opt.projected_gradient_norm,
        iterations: opt.iterations,
        stop: opt.stop.as_str(),
        active_limits: opt.active_limits,
        extended_outcome: None,
        history: opt.history,
    })
}
