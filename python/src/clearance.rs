//! `Robot.clearance`: each joint's failure motion against a scene of obstacles (issue 31),
//! a list of dicts with the command line's JSON names (`faultline clearance --json`).

use std::path::PathBuf;

use faultline::clearance::{ClearanceModel, JointClearance, Outcome};
use faultline::clearances;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::Error;

/// One joint's result as a dict of the JSON contract's names (and `outcome`, `direction`).
fn joint_dict<'py>(
    py: Python<'py>,
    model: &ClearanceModel,
    c: &JointClearance,
    both: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("joint", c.joint)?;
    d.set_item("q_error", c.q_error)?;
    d.set_item("start_clearance", c.start_clearance.is_finite().then_some(c.start_clearance))?;
    d.set_item("min_clearance", c.min_clearance())?;
    d.set_item("at_fraction", c.at_fraction())?;
    d.set_item("contact", c.contact())?;
    d.set_item("first_contact_fraction", c.first_contact_fraction())?;
    d.set_item("link", c.link.map(|k| model.link_name(k).to_string()))?;
    d.set_item("obstacle", c.obstacle.map(|o| model.obstacle_name(o).to_string()))?;
    d.set_item(
        "outcome",
        match c.outcome {
            Outcome::Clear { .. } => "clear",
            Outcome::Contact { .. } => "contact",
            Outcome::StartInContact => "start_in_contact",
            Outcome::NothingMoves => "nothing_moves",
        },
    )?;
    d.set_item("direction", both.then_some(if c.q_error < 0.0 { -1.0 } else { 1.0 }))?;
    Ok(d)
}

/// The clearance of every joint's failure motion (or `joint`'s, 1..n) at q against the scene
/// file `scene` (None: the robot file's own surroundings, an MJCF worldbody's geoms off the
/// chain), as `faultline clearance --json`'s `joints` list.
pub fn clearance<'py>(
    py: Python<'py>,
    robot: &faultline::kinematics::Robot,
    q: &[f64],
    failure: &str,
    scene: Option<PathBuf>,
    joint: Option<usize>,
    hull: bool,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let (model, report) = py
        .detach(|| -> faultline::Result<_> {
            let s = clearances::scene_for(robot, scene.as_deref())?;
            let model = clearances::model(robot, &s, hull)?;
            let report = clearances::clearance(robot, &model, q, failure, joint)?;
            Ok((model, report))
        })
        .map_err(Error::from)?;
    report.joints.iter().map(|c| joint_dict(py, &model, c, report.both_ways)).collect()
}
