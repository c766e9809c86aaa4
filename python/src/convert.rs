//! Numpy arrays in and out, and the small text arguments (φ, weighting, mesh policy).
//!
//! Results move into numpy without a copy: a `Vec<f64>` becomes the array's buffer and an
//! n×n gradient is that buffer reshaped (a view, row-major, row i for joint i+1).

use faultline::{CostSpec, MeasureSpec, Orientation, TaskSpec};
use faultline_kinematics::Robot;
use faultline_measures::PhiKind;
use faultline_moments::{MeshPolicy, Weighting};
use nalgebra::{Isometry3, UnitQuaternion};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyString;

use crate::errors::{Error, Result};

/// A configuration from Python: a name (`"home"`, `"zeros"`, a named configuration of the
/// robot file), a 1-D float array or any sequence of floats; checked for length and finiteness.
pub fn configuration(robot: &Robot, q: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let values = if let Ok(name) = q.cast::<PyString>() {
        robot.parse_q(&name.to_cow()?).map_err(Error::from)?
    } else {
        vector(q, "q")?
    };
    robot.chain.check_q(&values).map_err(Error::from)?;
    Ok(values)
}

/// A 1-D float vector from a numpy array or a sequence (`what` names it in the error).
pub fn vector(v: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    if let Ok(array) = v.extract::<PyReadonlyArray1<'_, f64>>() {
        return Ok(array.as_array().to_vec());
    }
    v.extract::<Vec<f64>>()
        .map_err(|_| Error::invalid(format!("{what}: expected a 1-D sequence of floats")).into())
}

/// `count` finite floats (`what` names them in the error).
pub fn fixed(v: &Bound<'_, PyAny>, what: &str, count: usize) -> PyResult<Vec<f64>> {
    let values = vector(v, what)?;
    if values.len() != count {
        return Err(Error::invalid(format!("{what} takes {count} values, got {}", values.len())).into());
    }
    if let Some(x) = values.iter().find(|x| !x.is_finite()) {
        return Err(Error::invalid(format!("{what}: {x} is not finite")).into());
    }
    Ok(values)
}

/// A tool pose from a position (m, base frame) and an orientation: `rpy` (roll, pitch, yaw
/// about fixed x, y, z, rad), or `rotation` (3×3, or 9 values row-major), or none (identity;
/// used when only the position matters).
pub fn pose(
    xyz: &Bound<'_, PyAny>,
    rpy: Option<&Bound<'_, PyAny>>,
    rotation: Option<&Bound<'_, PyAny>>,
) -> PyResult<Isometry3<f64>> {
    Ok(faultline::task::pose(position(xyz)?, &orientation_of(rpy, rotation)?).map_err(Error::from)?)
}

/// A position (m, base frame): 3 finite floats.
fn position(xyz: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let p = fixed(xyz, "xyz", 3)?;
    Ok([p[0], p[1], p[2]])
}

/// The orientation of `rpy` or `rotation` (see [`pose`]), not yet checked as a rotation.
fn orientation_of(
    rpy: Option<&Bound<'_, PyAny>>,
    rotation: Option<&Bound<'_, PyAny>>,
) -> PyResult<Orientation> {
    match (rpy, rotation) {
        (Some(_), Some(_)) => Err(Error::invalid("give rpy or rotation, not both").into()),
        (Some(r), None) => {
            let r = fixed(r, "rpy", 3)?;
            Ok(Orientation::Rpy([r[0], r[1], r[2]]))
        }
        (None, Some(m)) => {
            let flat = match m.extract::<numpy::PyReadonlyArray2<'_, f64>>() {
                Ok(a) => a.as_array().iter().copied().collect::<Vec<f64>>(),
                Err(_) => match m.extract::<Vec<Vec<f64>>>() {
                    Ok(rows) => rows.concat(),
                    Err(_) => vector(m, "rotation")?,
                },
            };
            match <[f64; 9]>::try_from(flat.as_slice()) {
                Ok(values) if values.iter().all(|x| x.is_finite()) => Ok(Orientation::Matrix(values)),
                _ => {
                    Err(Error::invalid("rotation takes a 3×3 matrix (or 9 finite values, row-major)").into())
                }
            }
        }
        (None, None) => Ok(Orientation::Free),
    }
}

/// An orientation from `rpy` or `rotation` (see [`pose`]); identity when neither is given.
pub fn orientation(
    rpy: Option<&Bound<'_, PyAny>>,
    rotation: Option<&Bound<'_, PyAny>>,
) -> PyResult<UnitQuaternion<f64>> {
    Ok(orientation_of(rpy, rotation)?.rotation().map_err(Error::from)?)
}

/// The task of `task` (`pose`, `position`, `plane`) at `xyz` with `rpy`/`rotation`, or where
/// the start puts the tool when `xyz` is None.
pub fn task_spec(
    task: &str,
    xyz: Option<&Bound<'_, PyAny>>,
    rpy: Option<&Bound<'_, PyAny>>,
    rotation: Option<&Bound<'_, PyAny>>,
) -> PyResult<TaskSpec> {
    let kind = faultline::task::task_kind(task).map_err(Error::from)?;
    let position = xyz.map(position).transpose()?;
    let spec = TaskSpec { kind, position, orientation: orientation_of(rpy, rotation)? };
    match spec.target() {
        Err(faultline::Error::OrientationWithoutPosition) => {
            Err(Error::invalid("rpy or rotation given without xyz: give the target position too").into())
        }
        Err(faultline::Error::PoseTaskNeedsOrientation) => {
            Err(Error::invalid("a pose task holds the orientation too: give rpy or rotation").into())
        }
        Err(e) => Err(Error::from(e).into()),
        Ok(_) => Ok(spec),
    }
}

/// The measures named by the keyword arguments (see [`faultline::MeasureSpec`]).
pub fn measure_spec(
    failure: &str,
    phi_name: &str,
    weighting_name: &str,
    mesh_policy_name: &str,
    link: Option<usize>,
) -> Result<MeasureSpec> {
    Ok(MeasureSpec {
        failure: failure.to_string(),
        phi: phi(phi_name)?,
        weighting: weighting(weighting_name)?,
        mesh_policy: mesh_policy(mesh_policy_name)?,
        link,
    })
}

/// The failure cost of the keyword arguments every cost-taking method shares.
pub fn cost_spec(
    failure: &str,
    phi: &str,
    weighting: &str,
    mesh_policy: &str,
    link: Option<usize>,
    joint: Option<usize>,
) -> Result<CostSpec> {
    Ok(CostSpec { measure: measure_spec(failure, phi, weighting, mesh_policy, link)?, joint })
}

/// φ from its name (`euclidean`, eq. 3, or `path-length`, eq. 2).
pub fn phi(name: &str) -> Result<PhiKind> {
    Ok(name.parse::<PhiKind>()?)
}

/// The interest-object weighting from its name (`geometry` or `inertial`).
pub fn weighting(name: &str) -> Result<Weighting> {
    Ok(name.parse::<Weighting>()?)
}

/// The open-mesh policy from its name (`hull`, `surface` or `error`).
pub fn mesh_policy(name: &str) -> Result<MeshPolicy> {
    Ok(name.parse::<MeshPolicy>()?)
}

/// A 1-D array owning `v` (no copy).
pub fn array1(py: Python<'_>, v: Vec<f64>) -> Py<PyArray1<f64>> {
    PyArray1::from_vec(py, v).unbind()
}

/// A rows×cols array over the row-major buffer `v` (no copy: a reshaped view).
pub fn array2(py: Python<'_>, v: Vec<f64>, rows: usize, cols: usize) -> PyResult<Py<PyArray2<f64>>> {
    Ok(PyArray1::from_vec(py, v).reshape([rows, cols])?.unbind())
}

/// An a×b×c array over the row-major buffer `v` (no copy).
pub fn array3(py: Python<'_>, v: Vec<f64>, a: usize, b: usize, c: usize) -> PyResult<Py<PyArray3<f64>>> {
    Ok(PyArray1::from_vec(py, v).reshape([a, b, c])?.unbind())
}

/// The 4×4 homogeneous matrix of a pose, row-major.
pub fn homogeneous(pose: &Isometry3<f64>) -> [f64; 16] {
    let m = pose.to_homogeneous();
    let mut out = [0.0; 16];
    for r in 0..4 {
        for c in 0..4 {
            out[4 * r + c] = m[(r, c)];
        }
    }
    out
}
