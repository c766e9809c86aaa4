//! The result objects: read-only attributes holding numpy arrays (base frame, SI units).

use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;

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
