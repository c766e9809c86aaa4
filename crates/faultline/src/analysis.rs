//! The quantities at one configuration: a failure model's joint errors q̃ and ∇q̃ with each
//! joint's status, the measures δ̂_i (or o_i(Ω_K)) with their gradients, and where one
//! free-swinging joint comes to rest.

use faultline_composite::JointErrors;
use faultline_failures::{joint_index, FailureScratch, FreeSwinging, FreeSwingingScratch, Status};
use faultline_kinematics::{Frames, Robot};
use faultline_measures::{multi_object_gradients, MeasureScratch, Measures, Object};
use faultline_moments::Notice;

use crate::cost::MeasureSpec;
use crate::error::Result;
use crate::model::Model;

/// A failure model's outcome at q.
#[derive(Debug, Clone, PartialEq)]
pub struct FailureOutcome {
    /// q̃_i and ∂q̃_i/∂q_j (rad or m).
    pub errors: JointErrors,
    /// What the model found for each joint, `statuses[i-1]` for joint i.
    pub statuses: Vec<Status>,
}

/// The failure model `failure` (a spec) of `robot` evaluated at `frames`.
fn evaluate(robot: &Robot, failure: &str, frames: &Frames) -> Result<FailureOutcome> {
    let n = robot.chain.dof();
    let model = faultline_failures::parse_failure(failure, robot)?;
    let mut ws = FailureScratch::new(n);
    let mut errors = JointErrors::zeros(n);
    model.evaluate(frames, &mut ws, &mut errors)?;
    Ok(FailureOutcome { errors, statuses: ws.status })
}

/// The joint errors of the failure spec `failure` at q.
pub fn joint_errors(robot: &Robot, q: &[f64], failure: &str) -> Result<FailureOutcome> {
    let frames = Frames::at(&robot.chain, q)?;
    evaluate(robot, failure, &frames)
}

/// The measures at q with the failure model's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasureReport {
    /// The failure model's q̃, ∇q̃ and statuses.
    pub failure: FailureOutcome,
    /// δ̂_i or o_i(Ω_K) for i = 1..n and their gradients (ρ-units × m²).
    pub measures: Measures,
    /// What computing the link objects decided about the links measured.
    pub notices: Vec<Notice>,
}

/// The measures of `spec` at q, with their gradients.
pub fn measure(model: &Model, q: &[f64], spec: &MeasureSpec) -> Result<MeasureReport> {
    let chain = model.chain();
    let n = chain.dof();
    let objects = spec.objects(n)?;
    let link_objects = model.link_objects(spec.weighting, spec.mesh_policy)?;
    let frames = Frames::at(chain, q)?;
    let failure = evaluate(&model.robot, &spec.failure, &frames)?;
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let phi = spec.phi.phi();
    let moments = &link_objects.moments;
    match objects {
        faultline_redundancy::CostMeasure::AllLinks => {
            multi_object_gradients(&frames, moments, phi, &failure.errors, &mut ws, &mut out)?
        }
        faultline_redundancy::CostMeasure::Object { link } => multi_object_gradients(
            &frames,
            &Object { link, moments: &moments[link] },
            phi,
            &failure.errors,
            &mut ws,
            &mut out,
        )?,
    }
    let notices = link_objects.notices_of(chain, spec.link).cloned().collect();
    Ok(MeasureReport { failure, measures: out, notices })
}

/// Where a free-swinging joint comes to rest.
#[derive(Debug, Clone, PartialEq)]
pub struct Settled {
    /// The joint, 1..n.
    pub joint: usize,
    /// q̃_i: how far it swings (rad or m).
    pub joint_error: f64,
    /// ∂q̃_i/∂q_j for j = 1..n.
    pub gradient: Vec<f64>,
    /// The outcome: settled, at a stop, neutral.
    pub status: Status,
    /// The amplitude of gravity's drive on the joint (N·m or N).
    pub gravity_load: f64,
    /// The configuration it comes to rest in.
    pub settled_q: Vec<f64>,
}

/// Where joint `joint` (1..n) of `robot` comes to rest if it loses torque at q (O(n) memory).
pub fn settle(robot: &Robot, q: &[f64], joint: usize) -> Result<Settled> {
    let chain = &robot.chain;
    let n = chain.dof();
    let index = joint_index(joint, n)?;
    let model = FreeSwinging::from_robot(robot)?.only(index)?;
    let frames = Frames::at(chain, q)?;
    let mut ws = FailureScratch::new(n);
    let mut gradient = vec![0.0; n];
    let joint_error = model.settle_one(&frames, &mut ws, index, &mut gradient)?;
    let status = ws.status_of(index)?;
    let mut settled_q = q.to_vec();
    settled_q[index] += joint_error;
    let gravity_load = FreeSwingingScratch::of(&ws).map_or(0.0, |s| s.gravity_load[index]);
    Ok(Settled { joint, joint_error, gradient, status, gravity_load, settled_q })
}
