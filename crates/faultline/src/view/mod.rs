//! The data of `faultline view` and the page that draws it: one self-contained HTML file
//! (three.js embedded, no network) showing the arm in its base frame, each joint's failure
//! motion q_i + t·q̃_i with the healthy joints held, the links' shares of the selected
//! joint's measure and, on request, the self-motion loops with the cost along them.
//!
//! [`scene`] computes a [`Scene`] (plain data, serialised into the page as
//! `<script type="application/json" id="faultline-scene">`); [`page`] writes the page.
//! The scene's `robot`, `q` and `joints[].{joint, name, axis_point, axis_direction,
//! measure, q_error}` are the numbers of `faultline frames --json` and `faultline measure
//! --json` at the start configuration (a contract: fields are added, never renamed).
//!
//! What the page draws of a link: its visual shapes (mesh files read with
//! `faultline_moments::load_mesh`, quantised to 16 bits per coordinate over each mesh's
//! bounding box; primitives as parameters, built in the browser), its collision shapes, and
//! its interest object as the *equivalent ellipsoid*: the uniform solid ellipsoid with the
//! same m, h and I as the link's `Moments` of the chosen weighting (what every measure
//! reads), drawn with the robot file's explicit objects (D-H segments, points).

mod geometry;
mod motion;
mod page;

use faultline_kinematics::Frames;
use faultline_measures::{multi_object_measures, MeasureScratch, Measures, Object};
use nalgebra::Isometry3;
use serde::Serialize;

use crate::analysis;
use crate::cost::{CostSpec, MeasureSpec};
use crate::error::Result;
use crate::model::Model;

pub use geometry::{Ellipsoid, MeshData, ObstacleShapeView, ShapeView};
pub use motion::{LoopView, MarkView, SelfMotionView};
pub use page::{embedded_scene, page, SCENE_ID};

/// A rigid pose in the base frame (or in the frame a field names): position, m, and the
/// rotation as a unit quaternion `[x, y, z, w]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    /// Origin, m.
    pub p: [f64; 3],
    /// Rotation, unit quaternion `[x, y, z, w]`.
    pub r: [f64; 4],
}

impl From<&Isometry3<f64>> for Pose {
    fn from(t: &Isometry3<f64>) -> Pose {
        let v = t.translation.vector;
        let q = t.rotation.coords;
        Pose { p: [v.x, v.y, v.z], r: [q.x, q.y, q.z, q.w] }
    }
}

/// One joint of the scene at the start configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointView {
    /// The joint, 1..n.
    pub joint: usize,
    /// Its name in the robot file.
    pub name: String,
    /// `revolute` or `prismatic`.
    pub kind: &'static str,
    /// A point on its axis (the joint frame's origin), m, base frame (as `frames --json`).
    pub axis_point: [f64; 3],
    /// Its unit axis direction, base frame (as `frames --json`).
    pub axis_direction: [f64; 3],
    /// δ̂_i, or o_i(Ω_K) with a link K, ρ-units × m² (as `measure --json`'s `measure`).
    pub measure: f64,
    /// q̃_i, rad or m (as `measure --json`'s `joint_error`).
    pub q_error: f64,
    /// The failure model's outcome for the joint (`bounded`, `settled`, ...).
    pub status: &'static str,
    /// The joint frame in link frame i − 1 (the chain's `before` transform), for the page's
    /// axes at other configurations.
    pub before: Pose,
    /// The axis in the joint frame (unit).
    pub axis_local: [f64; 3],
    /// Each link's share of `measure` as a fraction, links i..=n (entry 0 is link i; links
    /// before i do not move), rounded to 1e-4: o_i of that link's object over δ̂_i.
    pub link_share: Vec<f64>,
    /// Each link's contribution o_i(Ω_k), ρ-units × m², links 0..=n (zero below link i);
    /// they sum to `measure`.
    #[serde(skip)]
    pub shares: Vec<f64>,
    /// The clearance of the failure motion against the obstacles (with a scene; the numbers
    /// of `faultline clearance --json`'s joint entries), null without a scene.
    pub clearance: Option<ClearanceView>,
}

/// One joint's clearance against the scene's obstacles: `faultline clearance --json`'s entry
/// (its names, flattened) and the link's index, which the page tints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClearanceView {
    /// The entry of `faultline clearance --json` for this joint.
    #[serde(flatten)]
    pub report: crate::clearances::JointReport,
    /// The closest (or contacting) link, 0..=n.
    pub link_index: Option<usize>,
}

/// One obstacle of the scene, base frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObstacleView {
    /// Its name in the scene.
    pub name: String,
    /// The obstacle's frame in the base frame.
    pub pose: Pose,
    /// Its shape (`type` and the shape's parameters), obstacle frame.
    #[serde(flatten)]
    pub shape: ObstacleShapeView,
}

/// One link of the scene: its pose at the start and what is drawn of it, in its own frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinkView {
    /// The link, 0..=n (0 the base).
    pub link: usize,
    /// Its name.
    pub name: String,
    /// Link frame k at the start configuration, base frame (as `frames --json`).
    pub pose: Pose,
    /// Visual shapes, link frame.
    pub visual: Vec<ShapeView>,
    /// Collision shapes, link frame.
    pub collision: Vec<ShapeView>,
    /// The robot file's explicit interest objects, link frame.
    pub objects: Vec<ShapeView>,
    /// The equivalent ellipsoid of the link's interest moments (none when m = 0), link frame.
    pub ellipsoid: Option<Ellipsoid>,
    /// The link's segment, m, link frame: from the axis point of the joint that moves it
    /// (the base's origin for the base) to the next joint's axis point (the tool frame's
    /// origin for the last link) — both rigid with the link; drawn for every robot.
    pub segment: [[f64; 3]; 2],
    /// Points of the interest object whose failure paths the page draws, m, link frame: the
    /// ellipsoid's centre and the two ends of its longest axis.
    pub points: Vec<[f64; 3]>,
}

/// Everything the page draws, base frame (JSON: a contract, add fields, never rename).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scene {
    /// The chain's name.
    pub robot: String,
    /// The start configuration, rad or m.
    pub q: Vec<f64>,
    /// n.
    pub dof: usize,
    /// `euclidean` or `path-length`.
    pub phi: &'static str,
    /// The failure spec as given.
    pub failure: String,
    /// `geometry` or `inertial`.
    pub weighting: &'static str,
    /// The link K of o_i(Ω_K), if one was given.
    pub link: Option<usize>,
    /// The measure in words (`δ̂_i`, `o_i(Ω_7)`).
    pub measure_name: String,
    /// The measure's unit in words.
    pub units: &'static str,
    /// Gravity, m/s², base frame.
    pub gravity: [f64; 3],
    /// The joint with the largest measure, 1..n.
    pub worst_joint: usize,
    /// Joints 1..n.
    pub joints: Vec<JointView>,
    /// Links 0..=n.
    pub links: Vec<LinkView>,
    /// The triangle meshes the shapes name by index.
    pub meshes: Vec<MeshData>,
    /// The self-motion loops, when asked for.
    pub self_motion: Option<SelfMotionView>,
    /// The scene's obstacles (empty without a scene).
    pub obstacles: Vec<ObstacleView>,
    /// Whether the clearances took meshes as convex hulls (null without a scene).
    pub hull: Option<bool>,
}

/// What to put in a view: the measure at the start and, optionally, the self-motion.
#[derive(Debug, Clone)]
pub struct ViewSpec {
    /// The measure (failure, φ, weighting, mesh policy, link K).
    pub measure: MeasureSpec,
    /// The self-motion to trace: the task, the cost over it (its measure should be
    /// `measure`'s) and whether to search every loop of the task value.
    pub self_motion: Option<(faultline_redundancy::Task, CostSpec, bool)>,
}

/// The scene of `model` at `q` (rad or m) for `spec`: poses, shapes, the measure with each
/// link's share, and the self-motion loops when asked for.
pub fn scene(model: &Model, q: &[f64], spec: &ViewSpec) -> Result<Scene> {
    let chain = model.chain();
    let n = chain.dof();
    let report = analysis::measure(model, q, &spec.measure)?;
    let objects = model.link_objects(spec.measure.weighting, spec.measure.mesh_policy)?;
    let frames = Frames::at(chain, q)?;
    let shares = link_shares(&frames, &objects.moments, &spec.measure, &report.failure.errors)?;
    let value = &report.measures.value;
    let joints = (0..n)
        .map(|i| {
            let j = &chain.joints[i];
            let axis = &frames.axes()[i];
            let row: Vec<f64> = (0..=n).map(|k| shares[k].value[i]).collect();
            let total = value[i];
            JointView {
                joint: i + 1,
                name: j.name.clone(),
                kind: j.kind.as_str(),
                axis_point: [axis.point.x, axis.point.y, axis.point.z],
                axis_direction: [axis.direction.x, axis.direction.y, axis.direction.z],
                measure: total,
                q_error: report.failure.errors.value[i],
                status: report.failure.statuses[i].as_str(),
                before: Pose::from(&j.before),
                axis_local: [j.axis.x, j.axis.y, j.axis.z],
                link_share: row[i + 1..]
                    .iter()
                    .map(|s| if total > 0.0 { (s / total * 1e4).round() / 1e4 } else { 0.0 })
                    .collect(),
                shares: row,
                clearance: None,
            }
        })
        .collect::<Vec<_>>();
    let worst_joint = (0..n).max_by(|&a, &b| value[a].total_cmp(&value[b])).map_or(0, |i| i + 1);
    let mut meshes = geometry::Meshes::default();
    let mut links = Vec::with_capacity(n + 1);
    let axes = frames.axes();
    for (k, body) in chain.bodies.iter().enumerate() {
        let ellipsoid = Ellipsoid::of(&objects.moments[k]);
        let pose = &frames.link_poses()[k];
        let from = if k == 0 { pose.translation.vector.into() } else { axes[k - 1].point };
        let to = if k == n { frames.tool_pose().translation.vector.into() } else { axes[k].point };
        let local = |p: nalgebra::Point3<f64>| {
            let v = pose.inverse_transform_point(&p);
            [v.x, v.y, v.z]
        };
        links.push(LinkView {
            link: k,
            name: body.name.clone(),
            pose: Pose::from(pose),
            segment: [local(from), local(to)],
            visual: meshes.shapes(&body.visual)?,
            collision: meshes.shapes(&body.collision)?,
            objects: meshes.shapes(&body.objects)?,
            points: ellipsoid.as_ref().map_or_else(Vec::new, Ellipsoid::path_points),
            ellipsoid,
        });
    }
    let self_motion = match &spec.self_motion {
        Some((task, cost, all_loops)) => Some(motion::self_motion(model, q, task, cost, *all_loops)?),
        None => None,
    };
    Ok(Scene {
        robot: chain.name.clone(),
        q: q.to_vec(),
        dof: n,
        phi: spec.measure.phi.as_str(),
        failure: spec.measure.failure.clone(),
        weighting: spec.measure.weighting.as_str(),
        link: spec.measure.link,
        measure_name: match spec.measure.link {
            Some(k) => format!("o_i(Ω_{k})"),
            None => "δ̂_i".to_string(),
        },
        units: "ρ-units × m²",
        gravity: [model.robot.gravity.x, model.robot.gravity.y, model.robot.gravity.z],
        worst_joint,
        joints,
        links,
        meshes: meshes.into_data(),
        self_motion,
        obstacles: Vec::new(),
        hull: None,
    })
}

/// Adds the obstacles of `obstacles` to `view` (the scene of `model` at `q`) and, per
/// joint, the clearance of its failure motion of `view.failure` against them (what
/// `faultline clearance` computes; `hull`: meshes as convex hulls).
pub fn add_obstacles(
    view: &mut Scene,
    model: &Model,
    q: &[f64],
    obstacles: &faultline_clearance::Scene,
    hull: bool,
) -> Result<()> {
    let clearance = crate::clearances::model(&model.robot, obstacles, hull)?;
    let report = crate::clearances::clearance(&model.robot, &clearance, q, &view.failure, None)?;
    for (j, r) in view.joints.iter_mut().zip(report.reports(&clearance)) {
        j.clearance = Some(ClearanceView { link_index: r.link_index, report: r });
    }
    let mut meshes = geometry::Meshes::resume(std::mem::take(&mut view.meshes));
    view.obstacles = obstacles
        .obstacles()
        .iter()
        .map(|o| {
            Ok(ObstacleView {
                name: o.name.clone(),
                pose: Pose::from(&o.pose),
                shape: meshes.obstacle_shape(&o.shape)?,
            })
        })
        .collect::<Result<_>>()?;
    view.meshes = meshes.into_data();
    view.hull = Some(hull);
    Ok(())
}

/// From the per-link measures of [`link_shares`]: each joint's measure (their sum over the
/// links) and each link's fraction of it, links i..=n, rounded to 1e-4.
fn per_joint(shares: &[Measures]) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = shares.len().saturating_sub(1);
    (0..n)
        .map(|i| {
            let total: f64 = shares.iter().map(|s| s.value[i]).sum();
            let fractions = shares[i + 1..]
                .iter()
                .map(|s| if total > 0.0 { (s.value[i] / total * 1e4).round() / 1e4 } else { 0.0 })
                .collect();
            (total, fractions)
        })
        .unzip()
}

/// Per link k (0..=n), the measures o_i(Ω_k) of link k's object alone for every joint i
/// (zero for links not measured: the base, and every link but K with a link K): their sum
/// over k is the measure δ̂_i, the integral over the union of the links' objects.
fn link_shares(
    frames: &Frames,
    moments: &[faultline_moments::Moments],
    spec: &MeasureSpec,
    errors: &faultline_composite::JointErrors,
) -> Result<Vec<Measures>> {
    let n = frames.dof();
    let phi = spec.phi.phi();
    let mut ws = MeasureScratch::new(n);
    let mut out = Vec::with_capacity(n + 1);
    for (k, m) in moments.iter().enumerate() {
        let mut values = Measures::new(n);
        let measured = k > 0 && spec.link.is_none_or(|link| link == k) && m.m != 0.0;
        if measured {
            multi_object_measures(
                frames,
                &Object { link: k, moments: m },
                phi,
                errors,
                &mut ws,
                &mut values,
            )?;
        }
        out.push(values);
    }
    Ok(out)
}
