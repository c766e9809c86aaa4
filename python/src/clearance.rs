//! `Robot.clearance`: each joint's failure motion against a scene of obstacles (issue 31),
//! a list of dicts with the command line's JSON names (`faultline clearance --json`).

use std::path::PathBuf;

use faultline::clearances;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::Error;

/// One joint's result as a dict of the JSON contract's names (and `outcome`, `direction`).
fn joint_dict<'py>(py: Python<'py>, r: &clearances::JointReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("joint", r.joint)?;
    d.set_item("q_error", r.q_error)?;
    d.set_item("start_clearance", r.start_clearance)?;
    d.set_item("min_clearance", r.min_clearance)?;
    d.set_item("at_fraction", r.at_fraction)?;
    d.set_item("contact", r.contact)?;
    d.set_item("first_contact_fraction", r.first_contact_fraction)?;
    d.set_item("link", &r.link)?;
    d.set_item("obstacle", &r.obstacle)?;
    d.set_item("outcome", r.outcome)?;
    d.set_item("direction", r.direction)?;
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
    report.reports(&model).iter().map(|r| joint_dict(py, r)).collect()
}
