//! The result objects: read-only attributes holding numpy arrays (base frame, SI units),
//! each made from the application layer's value of the same name.

use faultline::resolve::{sorted_arcs, Optimized};
use faultline::LinkObjects;
use faultline_redundancy::LoopPoint as RustLoopPoint;
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;

use crate::convert::{array1, array2, array3, homogeneous};

/// Forward kinematics at q (base frame; m, rad).
#[pyclass(module = "faultline", frozen, get_all)]
pub struct Frames {
    /// The configuration (n,).
    pub q: Py<PyArray1<f64>>,
    /// A point on each joint axis (n×3, m): joint i turns about axis i−1's line.
    pub axis_points: Py<PyArray2<f64>>,
    /// Each joint axis's unit direction (n×3).
    pub axis_directions: Py<PyArray2<f64>>,
    /// Each link frame as a 4×4 homogeneous matrix ((n+1)×4×4, the base at [0]).
    pub link_poses: Py<PyArray3<f64>>,
    /// The tool frame (4×4).
    pub tool_pose: Py<PyArray2<f64>>,
    /// The tool Jacobian (6×n): rows linear velocity (m/s) then angular (rad/s) per q̇.
    pub jacobian: Py<PyArray2<f64>>,
}

impl Frames {
    /// The arrays of `f`, forward kinematics at `q`.
    pub fn new(py: Python<'_>, q: Vec<f64>, f: &faultline_kinematics::Frames) -> PyResult<Frames> {
        let n = f.axes().len();
        let links = f.link_poses().len();
        let poses: Vec<f64> = f.link_poses().iter().flat_map(homogeneous).collect();
        let jac = f.tool_jacobian();
        let jac: Vec<f64> =
            (0..6).flat_map(|r| (0..n).map(move |c| (r, c))).map(|(r, c)| jac[(r, c)]).collect();
        let points = f.axes().iter().flat_map(|a| [a.point.x, a.point.y, a.point.z]).collect();
        let directions =
            f.axes().iter().flat_map(|a| [a.direction.x, a.direction.y, a.direction.z]).collect();
        Ok(Frames {
            q: array1(py, q),
            axis_points: array2(py, points, n, 3)?,
            axis_directions: array2(py, directions, n, 3)?,
            link_poses: array3(py, poses, links, 4, 4)?,
            tool_pose: array2(py, homogeneous(f.tool_pose()).to_vec(), 4, 4)?,
            jacobian: array2(py, jac, 6, n)?,
        })
    }
}

#[pymethods]
impl Frames {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!("Frames(q={})", self.q.bind(py))
    }
}

/// Each link's interest object's moments in its own link frame (eqs. 13–15), base at [0].
#[pyclass(module = "faultline", frozen, get_all)]
pub struct Moments {
    /// Zeroth moments m = ∫ρ dω ((n+1,); kg for the inertial weighting).
    pub mass: Py<PyArray1<f64>>,
    /// First moments h = ∫ρ r dω ((n+1)×3).
    pub first: Py<PyArray2<f64>>,
    /// Second moments I = ∫ρ(‖r‖²E − r rᵀ) dω about the frame origin ((n+1)×3×3).
    pub inertia: Py<PyArray3<f64>>,
    /// `geometry` or `inertial`.
    pub weighting: &'static str,
    /// What the loader decided (hulls of open meshes, shapes used), as sentences.
    pub notes: Vec<String>,
}

impl Moments {
    /// The arrays of `objects`, made with `weighting`.
    pub fn new(py: Python<'_>, objects: &LinkObjects, weighting: &'static str) -> PyResult<Moments> {
        let m = &objects.moments;
        let count = m.len();
        let inertia =
            m.iter().flat_map(|x| (0..3).flat_map(move |r| (0..3).map(move |c| x.inertia[(r, c)]))).collect();
        Ok(Moments {
            mass: array1(py, m.iter().map(|x| x.m).collect()),
            first: array2(py, m.iter().flat_map(|x| [x.h.x, x.h.y, x.h.z]).collect(), count, 3)?,
            inertia: array3(py, inertia, count, 3, 3)?,
            weighting,
            notes: objects.notices.iter().map(ToString::to_string).collect(),
        })
    }
}

#[pymethods]
impl Moments {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!("Moments(weighting='{}', mass={})", self.weighting, self.mass.bind(py))
    }
}

/// Where a free-swinging joint comes to rest (Sec. IV-C).
#[pyclass(module = "faultline", frozen, get_all)]
pub struct Settle {
    /// The joint, 1..n.
    pub joint: usize,
    /// q̃_i: how far it swings, rad or m.
    pub joint_error: f64,
    /// ∇q̃_i (n,): ∂q̃_i/∂q_j.
    pub gradient: Py<PyArray1<f64>>,
    /// Whether a joint limit stopped it before the gravity minimum.
    pub hit_stop: bool,
    /// Whether gravity does not drive it (q̃ = 0, ∇q̃ = 0 by convention).
    pub neutral: bool,
    /// The outcome: `settled`, `stop-lower`, `stop-upper`, `neutral-...`.
    pub status: &'static str,
    /// The configuration it comes to rest in (n,).
    pub settled_q: Py<PyArray1<f64>>,
}

#[pymethods]
impl Settle {
    fn __repr__(&self) -> String {
        format!("Settle(joint={}, joint_error={}, status='{}')", self.joint, self.joint_error, self.status)
    }
}

/// An inverse-kinematics solution inside the joint limits.
#[pyclass(module = "faultline", frozen, get_all)]
pub struct IkSolution {
    /// The configuration (n,).
    pub q: Py<PyArray1<f64>>,
    /// Remaining position error, m.
    pub position_residual: f64,
    /// Remaining orientation error, rad.
    pub orientation_residual: f64,
    /// Iterations of the successful run.
    pub iterations: usize,
}

#[pymethods]
impl IkSolution {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!("IkSolution(q={}, position_residual={:e})", self.q.bind(py), self.position_residual)
    }
}

/// The outcome of `Robot.optimize` (same fields as `faultline optimize --json`).
///
/// ```python
/// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
/// >>> o = robot.optimize("home", failure="free-swinging", task="plane")
/// >>> o.direction, o.method, o.task, o.stop
/// ('best', 'gradient-projection', 'plane', 'converged')
/// >>> o.cost < o.start_cost, o.q.shape
/// (True, (3,))
///
/// ```
#[pyclass(module = "faultline", frozen, get_all)]
pub struct Optimum {
    /// `best` or `worst`.
    pub direction: &'static str,
    /// `gradient-projection` or `extended-jacobian`.
    pub method: String,
    /// `pose`, `position` or `plane`.
    pub task: &'static str,
    /// The start (n,).
    pub start_q: Py<PyArray1<f64>>,
    /// The configuration reached (n,).
    pub q: Py<PyArray1<f64>>,
    /// The cost at the start, projected onto the task (ρ-units × m²).
    pub start_cost: f64,
    /// The cost at q.
    pub cost: f64,
    /// ‖task error‖ at q (m and rad).
    pub task_error: f64,
    /// ‖(I − J⁺J)∇f‖ at q.
    pub projected_gradient_norm: f64,
    /// Steps taken.
    pub iterations: usize,
    /// Why it stopped (`converged`, `max-iterations`, `singular`, ...).
    pub stop: &'static str,
    /// Joints (1..n) held at a limit at the end.
    pub active_limits: Vec<usize>,
    /// The extended-Jacobian outcome, if that method was asked for.
    pub extended_outcome: Option<&'static str>,
    /// The cost at the start and after each accepted iteration (k,), as `optimize --plot` draws it.
    pub history: Py<PyArray1<f64>>,
}

impl Optimum {
    /// The attributes of `o`, found in `direction` with `method` for a `task` task.
    pub fn new(
        py: Python<'_>,
        direction: &'static str,
        method: &'static str,
        task: &'static str,
        o: Optimized,
    ) -> Self {
        Optimum {
            direction,
            method: method.to_string(),
            task,
            start_q: array1(py, o.start_q),
            q: array1(py, o.q),
            start_cost: o.start_cost,
            cost: o.cost,
            task_error: o.task_error,
            projected_gradient_norm: o.projected_gradient_norm,
            iterations: o.iterations,
            stop: o.stop,
            active_limits: o.active_limits,
            extended_outcome: o.extended_outcome,
            history: array1(py, o.history),
        }
    }
}

#[pymethods]
impl Optimum {
    fn __repr__(&self) -> String {
        format!(
            "Optimum(direction='{}', cost={:e}, start_cost={:e}, iterations={}, stop='{}')",
            self.direction, self.cost, self.start_cost, self.iterations, self.stop
        )
    }
}

/// A configuration on a self-motion loop with its cost.
#[pyclass(module = "faultline", frozen, get_all)]
pub struct LoopPoint {
    /// The configuration (n,), inside the limits.
    pub q: Py<PyArray1<f64>>,
    /// The cost there (ρ-units × m²).
    pub cost: f64,
    /// The loop it lies on (index into `SelfMotion.loops`).
    pub loop_index: usize,
    /// Whether it ends an arc at a joint limit rather than being an interior extremum.
    pub at_limit: bool,
    /// Its arc-length position along the loop (rad).
    pub arc: f64,
}

impl LoopPoint {
    /// The point `p` as a Python object.
    pub fn new(py: Python<'_>, p: &RustLoopPoint) -> PyResult<Py<LoopPoint>> {
        let point = LoopPoint {
            q: array1(py, p.q.clone()),
            cost: p.value,
            loop_index: p.loop_index,
            at_limit: p.at_limit,
            arc: p.arc,
        };
        Py::new(py, point)
    }
}

#[pymethods]
impl LoopPoint {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!("LoopPoint(cost={:e}, loop_index={}, q={})", self.cost, self.loop_index, self.q.bind(py))
    }
}

/// One traced self-motion loop.
#[pyclass(module = "faultline", frozen, get_all)]
pub struct Loop {
    /// Whether the trace came back to its first point.
    pub closed: bool,
    /// Its arc length in joint space (rad, or m for prismatic joints).
    pub length: f64,
    /// The fraction of the length inside the joint limits.
    pub feasible_fraction: f64,
    /// The traced configurations (m×n).
    pub points: Py<PyArray2<f64>>,
    /// Each point's arc-length position (m,).
    pub arc_positions: Py<PyArray1<f64>>,
    /// The arcs inside the limits as [start, end] arc-length positions (k×2).
    pub arcs: Py<PyArray2<f64>>,
    /// Per joint, the turns of 2π a revolute joint makes around the loop.
    pub winding: Vec<i64>,
}

#[pymethods]
impl Loop {
    fn __repr__(&self) -> String {
        format!(
            "Loop(closed={}, length={:.4}, feasible_fraction={:.3})",
            self.closed, self.length, self.feasible_fraction
        )
    }
}

/// The outcome of `Robot.self_motion` (same fields as `faultline self-motion --json`).
///
/// ```python
/// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
/// >>> s = robot.self_motion("home", failure="free-swinging", task="plane")
/// >>> len(s.loops), round(s.best.cost, 6), round(s.worst.cost, 6)
/// (1, 8.788883, 14.397434)
/// >>> loop = s.loops[0]
/// >>> loop.closed, loop.feasible_fraction, loop.points.shape[1]
/// (True, 1.0, 3)
/// >>> s.best.loop_index, s.best.at_limit, len(s.local_minima) >= 1
/// (0, False, True)
///
/// ```
#[pyclass(module = "faultline", frozen, get_all)]
pub struct SelfMotion {
    /// The loops traced (the one through the start first).
    pub loops: Vec<Py<Loop>>,
    /// The largest cost inside the limits (None if no configuration is).
    pub worst: Option<Py<LoopPoint>>,
    /// The smallest cost inside the limits.
    pub best: Option<Py<LoopPoint>>,
    /// Every interior local minimum inside the limits.
    pub local_minima: Vec<Py<LoopPoint>>,
    /// Every interior local maximum inside the limits.
    pub local_maxima: Vec<Py<LoopPoint>>,
    /// The cost at the start projected onto the task.
    pub start_cost: f64,
}

impl SelfMotion {
    /// The loops and extrema of `s` for an `n`-joint chain.
    pub fn new(py: Python<'_>, s: &faultline::resolve::SelfMotion, n: usize) -> PyResult<SelfMotion> {
        let analyses = &s.extrema.loops;
        let point = |p: &RustLoopPoint| LoopPoint::new(py, p);
        let mut loops = Vec::with_capacity(analyses.len());
        for a in analyses {
            let arcs = sorted_arcs(a);
            let count = a.trace.points.len();
            let l = Loop {
                closed: a.trace.closed,
                length: a.trace.length,
                feasible_fraction: a.feasible_fraction,
                points: array2(py, a.trace.points.concat(), count, n)?,
                arc_positions: array1(py, a.trace.arc.clone()),
                arcs: array2(py, arcs.concat(), arcs.len(), 2)?,
                winding: a.trace.winding.clone(),
            };
            loops.push(Py::new(py, l)?);
        }
        Ok(SelfMotion {
            loops,
            worst: s.extrema.worst.as_ref().map(point).transpose()?,
            best: s.extrema.best.as_ref().map(point).transpose()?,
            local_minima: analyses
                .iter()
                .flat_map(|a| a.local_minima.iter().map(point))
                .collect::<PyResult<_>>()?,
            local_maxima: analyses
                .iter()
                .flat_map(|a| a.local_maxima.iter().map(point))
                .collect::<PyResult<_>>()?,
            start_cost: s.start_cost,
        })
    }
}

#[pymethods]
impl SelfMotion {
    fn __repr__(&self) -> String {
        let cost = |p: &Option<Py<LoopPoint>>| {
            p.as_ref().map_or("None".to_string(), |p| format!("{:e}", p.get().cost))
        };
        format!(
            "SelfMotion(loops={}, best={}, worst={})",
            self.loops.len(),
            cost(&self.best),
            cost(&self.worst)
        )
    }
}
