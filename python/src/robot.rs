//! `faultline.Robot`: a robot file loaded once, and every analysis at a configuration.
//!
//! Each method parses its arguments while holding the GIL, then releases it for the Rust
//! work (`Python::detach`), so Python threads (and Dask's threaded workers) run in parallel.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use faultline_composite::JointErrors;
use faultline_failures::{joint_index, parse_failure, FreeSwinging, FailureScratch};
use faultline_kinematics::{solve_ik_restarts, Frames, IkOptions, JointKind, LoadOptions};
use faultline_measures::{multi_object_gradients, object_gradients, Measures, MeasureScratch};
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use faultline_redundancy::{
    loops_from, optimize, polish_extended, self_motion_extrema, CostMeasure, Direction, ExtremaOptions,
    FailureCost, GpOptions, LoopPoint as RustLoopPoint, LoopSearchOptions, NewtonOptions, Polished, Task,
    TaskKind, TraceOptions,
};
use nalgebra::Isometry3;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{self, array1, array2, array3, configuration, homogeneous, orientation};
use crate::errors::{Error, Result};
use crate::map::{cost_text, task_kind, Map};
use crate::results::{
    Frames as PyFrames, IkSolution, Loop, LoopPoint, Moments as PyMoments, Optimum, SelfMotion, Settle,
};
use faultline_maps::{map_points, Grid, MapError as RustMapError, MapMeta, MapOptions, MapTable, Shard};

/// A vector and a row-major n×n matrix, as numpy arrays.
type VectorAndMatrix = (Py<PyArray1<f64>>, Py<PyArray2<f64>>);

/// q̃ (n,), ∇q̃ (n×n) and each joint's status, as `Robot.joint_errors` returns them.
type JointErrorsOut = (Py<PyArray1<f64>>, Py<PyArray2<f64>>, Vec<&'static str>);

/// The interest objects of one (weighting, mesh policy), computed once per robot.
type MomentsCache = Mutex<HashMap<(&'static str, &'static str), Arc<(Vec<Moments>, Vec<String>)>>>;

/// A serial chain from a URDF or D-H robot file, with gravity and named configurations.
///
/// Joints are numbered 1..n in messages and 0..n-1 in arrays; link k's entries sit at
/// `[k]` with the base at `[0]`. Units SI (m, rad, kg); every vector in the base frame.
#[pyclass(module = "faultline", frozen)]
pub struct Robot {
    /// The loaded robot.
    pub robot: faultline_kinematics::Robot,
    /// Moments already computed.
    moments: MomentsCache,
}

/// What a failure cost is made of, as the keyword arguments name it.
pub struct CostSpec<'a> {
    /// The failure spec (`calibration:B`, `locked:J=V`, `free-swinging`, `free-swinging:J`).
    pub failure: &'a str,
    /// φ's name.
    pub phi: &'a str,
    /// The weighting's name.
    pub weighting: &'a str,
    /// The mesh policy's name.
    pub mesh_policy: &'a str,
    /// o_i(Ω_K) of link K (1..n) instead of δ̂_i.
    pub link: Option<usize>,
    /// Joint I's measure alone (1..n) instead of the sum.
    pub joint: Option<usize>,
}

impl Robot {
    /// Link moments for a weighting and mesh policy (cached), with the loader's notices.
    pub fn link_moments(
        &self,
        weighting: Weighting,
        policy: MeshPolicy,
    ) -> Result<Arc<(Vec<Moments>, Vec<String>)>> {
        let key = (weighting.as_str(), policy.as_str());
        if let Some(m) = self.moments.lock().map_err(|_| Error::invalid("moments cache poisoned"))?.get(&key)
        {
            return Ok(m.clone());
        }
        let (m, notices) = link_moments(&self.robot.chain, weighting, policy)?;
        let entry = Arc::new((m, notices.iter().map(ToString::to_string).collect()));
        self.moments.lock().map_err(|_| Error::invalid("moments cache poisoned"))?.insert(key, entry.clone());
        Ok(entry)
    }

    /// The failure cost Σ_i δ̂_i (or δ̂_I, Σ_i o_i(Ω_K), o_I(Ω_K)) as a criterion.
    pub fn cost(&self, spec: &CostSpec<'_>) -> Result<FailureCost> {
        let n = self.robot.chain.dof();
        let measure = match spec.link {
            None => CostMeasure::AllLinks,
            Some(k) if (1..=n).contains(&k) => CostMeasure::Object { link: k },
            Some(k) => return Err(Error::invalid(format!("link {k}: links are 1..={n}"))),
        };
        let moments =
            self.link_moments(convert::weighting(spec.weighting)?, convert::mesh_policy(spec.mesh_policy)?)?;
        let model = parse_failure(spec.failure, &self.robot)?;
        let phi = convert::phi(spec.phi)?;
        Ok(match spec.joint {
            None => FailureCost::sum(model, phi, moments.0.clone(), measure)?,
            Some(j) if (1..=n).contains(&j) => {
                FailureCost::single(model, phi, moments.0.clone(), measure, j - 1)?
            }
            Some(j) => return Err(Error::invalid(format!("joint {j}: joints are 1..={n}"))),
        })
    }

    /// The task of `kind` (`pose`, `position`, `plane`) at the pose given, or where q puts the tool.
    fn task(&self, kind: &str, q: &[f64], target: Option<Isometry3<f64>>) -> Result<Task> {
        let kind = match kind {
            "pose" => TaskKind::Pose,
            "position" => TaskKind::Position,
            "plane" => TaskKind::Plane,
            other => return Err(Error::invalid(format!("task '{other}': expected pose, position or plane"))),
        };
        Ok(match target {
            Some(t) => Task::new(kind, t),
            None => Task::at(kind, &self.robot.chain, q)?,
        })
    }
}

/// The tool target of `xyz` with `rpy`/`rotation`, or none.
fn target(
    xyz: Option<&Bound<'_, PyAny>>,
    rpy: Option<&Bound<'_, PyAny>>,
    rotation: Option<&Bound<'_, PyAny>>,
    task: &str,
) -> PyResult<Option<Isometry3<f64>>> {
    match xyz {
        None if rpy.is_some() || rotation.is_some() => {
            Err(Error::invalid("rpy or rotation given without xyz: give the target position too").into())
        }
        None => Ok(None),
        Some(p) => {
            if task == "pose" && rpy.is_none() && rotation.is_none() {
                return Err(
                    Error::invalid("a pose task holds the orientation too: give rpy or rotation").into()
                );
            }
            Ok(Some(convert::pose(p, rpy, rotation)?))
        }
    }
}

fn loop_point(py: Python<'_>, p: &RustLoopPoint) -> PyResult<Py<LoopPoint>> {
    Py::new(
        py,
        LoopPoint {
            q: array1(py, p.q.clone()),
            cost: p.value,
            loop_index: p.loop_index,
            at_limit: p.at_limit,
            arc: p.arc,
        },
    )
}

#[pymethods]
impl Robot {
    /// Loads a robot file: `.urdf` (meshes from `package://` through `package_paths` and the
    /// ROS environment) or a D-H `.toml`. `tip` and `base` name the chain's end links
    /// (default: the one leaf, the root).
    #[staticmethod]
    #[pyo3(signature = (path, *, tip=None, base=None, package_paths=Vec::new()))]
    fn load(
        py: Python<'_>,
        path: PathBuf,
        tip: Option<String>,
        base: Option<String>,
        package_paths: Vec<PathBuf>,
    ) -> PyResult<Robot> {
        let options = LoadOptions { base, tip, package_paths };
        let robot = py.detach(|| faultline_kinematics::Robot::load(&path, &options)).map_err(Error::from)?;
        Ok(Robot { robot, moments: Mutex::new(HashMap::new()) })
    }

    /// The chain's name.
    #[getter]
    fn name(&self) -> String {
        self.robot.chain.name.clone()
    }

    /// Degrees of freedom n.
    #[getter]
    fn dof(&self) -> usize {
        self.robot.chain.dof()
    }

    /// The joints' names, 1..n.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.robot.chain.joints.iter().map(|j| j.name.clone()).collect()
    }

    /// `revolute` or `prismatic` per joint.
    #[getter]
    fn joint_kinds(&self) -> Vec<&'static str> {
        self.robot.chain.joints.iter().map(|j| j.kind.as_str()).collect()
    }

    /// The links' names, base first (n + 1).
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.robot.chain.link_names().map(str::to_string).collect()
    }

    /// Lower joint limits (rad or m; −inf where unlimited).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Py<PyArray1<f64>> {
        array1(
            py,
            self.robot.chain.joints.iter().map(|j| j.limits.map_or(f64::NEG_INFINITY, |l| l.lower)).collect(),
        )
    }

    /// Upper joint limits (rad or m; +inf where unlimited).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Py<PyArray1<f64>> {
        array1(
            py,
            self.robot.chain.joints.iter().map(|j| j.limits.map_or(f64::INFINITY, |l| l.upper)).collect(),
        )
    }

    /// Gravity in the base frame, m/s².
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> Py<PyArray1<f64>> {
        let g = self.robot.gravity;
        array1(py, vec![g.x, g.y, g.z])
    }

    /// The named configurations of the robot file (always `home`).
    #[getter]
    fn configurations<'py>(&self, py: Python<'py>) -> HashMap<String, Py<PyArray1<f64>>> {
        self.robot.configurations.iter().map(|(k, v)| (k.clone(), array1(py, v.clone()))).collect()
    }

    /// The file it was read from.
    #[getter]
    fn source(&self) -> PathBuf {
        self.robot.source.clone()
    }

    /// What loading decided (typed notices as sentences: fixed joints merged, defaults used).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.robot.chain.notices.iter().map(ToString::to_string).collect()
    }

    /// A configuration as an array: a name (`home`, `zeros`, one of `configurations`) or values.
    fn configuration<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Py<PyArray1<f64>>> {
        Ok(array1(py, configuration(&self.robot, q)?))
    }

    /// Forward kinematics at q: joint axes, link poses and the tool Jacobian (base frame).
    fn frames(&self, py: Python<'_>, q: &Bound<'_, PyAny>) -> PyResult<PyFrames> {
        let q = configuration(&self.robot, q)?;
        let chain = &self.robot.chain;
        let f = py.detach(|| Frames::at(chain, &q)).map_err(Error::from)?;
        let n = chain.dof();
        let links = f.link_poses.len();
        let mut poses = Vec::with_capacity(16 * links);
        for p in &f.link_poses {
            poses.extend_from_slice(&homogeneous(p));
        }
        let jac = f.tool_jacobian();
        let jac: Vec<f64> =
            (0..6).flat_map(|r| (0..n).map(move |c| (r, c))).map(|(r, c)| jac[(r, c)]).collect();
        Ok(PyFrames {
            q: array1(py, q),
            axis_points: array2(
                py,
                f.axes.iter().flat_map(|a| [a.point.x, a.point.y, a.point.z]).collect(),
                n,
                3,
            )?,
            axis_directions: array2(
                py,
                f.axes.iter().flat_map(|a| [a.direction.x, a.direction.y, a.direction.z]).collect(),
                n,
                3,
            )?,
            link_poses: array3(py, poses, links, 4, 4)?,
            tool_pose: array2(py, homogeneous(&f.tool_pose).to_vec(), 4, 4)?,
            jacobian: array2(py, jac, 6, n)?,
        })
    }

    /// Each link's interest object's moments m, h, I in its own link frame (base at [0]):
    /// `weighting` `geometry` (objects, else collision, else visual shapes; ρ = their density
    /// or 1) or `inertial` (ρ = mass density: m kg, h kg·m, I kg·m²).
    #[pyo3(signature = (weighting="geometry", *, mesh_policy="hull"))]
    fn moments(&self, py: Python<'_>, weighting: &str, mesh_policy: &str) -> PyResult<PyMoments> {
        let (w, p) = (convert::weighting(weighting)?, convert::mesh_policy(mesh_policy)?);
        let m = py.detach(|| self.link_moments(w, p))?;
        let count = m.0.len();
        Ok(PyMoments {
            mass: array1(py, m.0.iter().map(|x| x.m).collect()),
            first: array2(py, m.0.iter().flat_map(|x| [x.h.x, x.h.y, x.h.z]).collect(), count, 3)?,
            inertia: array3(
                py,
                m.0.iter()
                    .flat_map(|x| (0..3).flat_map(move |r| (0..3).map(move |c| x.inertia[(r, c)])))
                    .collect(),
                count,
                3,
                3,
            )?,
            weighting: w.as_str(),
            notes: m.1.clone(),
        })
    }

    /// The failure model's joint errors at q: (q̃ (n,), ∇q̃ (n×n, row i = ∂q̃_{i+1}/∂q),
    /// statuses). q̃ is the calibration bound, the locked offset or the free-swinging rest
    /// angle (Sec. IV); rad or m.
    fn joint_errors<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        failure: &str,
    ) -> PyResult<JointErrorsOut> {
        let q = configuration(&self.robot, q)?;
        let n = self.robot.chain.dof();
        let (errors, status) = py.detach(|| -> Result<_> {
            let model = parse_failure(failure, &self.robot)?;
            let frames = Frames::at(&self.robot.chain, &q)?;
            let mut ws = FailureScratch::new(n);
            let mut errors = JointErrors::zeros(n);
            model.evaluate(&frames, &mut ws, &mut errors)?;
            Ok((errors, ws.status.iter().map(|s| s.as_str()).collect::<Vec<_>>()))
        })?;
        Ok((array1(py, errors.value), array2(py, errors.gradient, n, n)?, status))
    }

    /// The failure measures at q and their gradients: `(values, gradient)`, values (n,) of
    /// δ̂_i (eq. 26, every link's object) or, with `link=K`, o_i(Ω_K) (eq. 21) for joints
    /// i = 1..n; gradient (n×n) with row i = ∂values[i]/∂q (eqs. 29–34). Units ρ-units × m².
    #[pyo3(signature = (q, *, failure, phi="euclidean", weighting="geometry", link=None, mesh_policy="hull"))]
    #[allow(clippy::too_many_arguments)]
    fn measure<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        failure: &str,
        phi: &str,
        weighting: &str,
        link: Option<usize>,
        mesh_policy: &str,
    ) -> PyResult<VectorAndMatrix> {
        let q = configuration(&self.robot, q)?;
        let chain = &self.robot.chain;
        let n = chain.dof();
        let (w, p, phi) =
            (convert::weighting(weighting)?, convert::mesh_policy(mesh_policy)?, convert::phi(phi)?);
        let out = py.detach(|| -> Result<Measures> {
            let moments = self.link_moments(w, p)?;
            let model = parse_failure(failure, &self.robot)?;
            let frames = Frames::at(chain, &q)?;
            let mut failure_ws = FailureScratch::new(n);
            let mut errors = JointErrors::zeros(n);
            model.evaluate(&frames, &mut failure_ws, &mut errors)?;
            let mut ws = MeasureScratch::new(n);
            let mut out = Measures::new(n);
            match link {
                None => multi_object_gradients(&frames, &moments.0, phi.phi(), &errors, &mut ws, &mut out)?,
                Some(k) if (1..=n).contains(&k) => {
                    object_gradients(&frames, k, &moments.0[k], phi.phi(), &errors, &mut ws, &mut out)?
                }
                Some(k) => return Err(Error::invalid(format!("link {k}: links are 1..={n}"))),
            }
            Ok(out)
        })?;
        Ok((array1(py, out.value), array2(py, out.gradient, n, n)?))
    }

    /// Where joint `joint` (1..n) comes to rest if it loses torque at q (free-swinging,
    /// Sec. IV-C): q̃_i, ∇q̃_i, the settled configuration, whether a stop was hit. O(n) memory.
    fn settle(&self, py: Python<'_>, q: &Bound<'_, PyAny>, joint: usize) -> PyResult<Settle> {
        let q = configuration(&self.robot, q)?;
        let chain = &self.robot.chain;
        let (joint_error, gradient, status) = py.detach(|| -> Result<_> {
            let index = joint_index(joint, chain.dof())?;
            let model = FreeSwinging::from_robot(&self.robot)?.only(index)?;
            let frames = Frames::at(chain, &q)?;
            let mut ws = FailureScratch::new(chain.dof());
            let mut gradient = vec![0.0; chain.dof()];
            let e = model.settle_one(&frames, &mut ws, index, &mut gradient)?;
            Ok((e, gradient, ws.status_of(index)?))
        })?;
        let mut settled = q;
        settled[joint - 1] += joint_error;
        Ok(Settle {
            joint,
            joint_error,
            gradient: array1(py, gradient),
            hit_stop: status.hit_stop(),
            neutral: status.is_neutral(),
            status: status.as_str(),
            settled_q: array1(py, settled),
        })
    }

    /// A configuration inside the limits that puts the tool at `xyz` (m, base frame) with
    /// orientation `rpy` or `rotation` (or any orientation with `position_only=True`):
    /// damped least squares from `start` (default `home`), then `restarts` seeded random starts.
    #[pyo3(signature = (xyz, *, rpy=None, rotation=None, position_only=false, start=None, restarts=100, seed=1))]
    #[allow(clippy::too_many_arguments)]
    fn ik(
        &self,
        py: Python<'_>,
        xyz: &Bound<'_, PyAny>,
        rpy: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        position_only: bool,
        start: Option<&Bound<'_, PyAny>>,
        restarts: usize,
        seed: u64,
    ) -> PyResult<IkSolution> {
        if !position_only && rpy.is_none() && rotation.is_none() {
            return Err(Error::invalid(
                "give the orientation with rpy or rotation, or pass position_only=True",
            )
            .into());
        }
        let target = convert::pose(xyz, rpy, rotation)?;
        let start = match start {
            Some(s) => configuration(&self.robot, s)?,
            None => self.robot.parse_q("home").map_err(Error::from)?,
        };
        let options = IkOptions { position_only, ..IkOptions::default() };
        let sol = py
            .detach(|| solve_ik_restarts(&self.robot.chain, &target, &start, &options, restarts, seed))
            .map_err(Error::from)?;
        Ok(IkSolution {
            q: array1(py, sol.q),
            position_residual: sol.position_residual,
            orientation_residual: sol.orientation_residual,
            iterations: sol.iterations,
        })
    }

    /// The best (or worst) configuration of a failure cost that self-motion reaches from q
    /// while the hand keeps its task (gradient projection, eq. 35; `method="extended-jacobian"`
    /// then polishes with Baillieul's extended Jacobian). The task is `pose`, `position` or
    /// `plane`, at `xyz` (+ `rpy`/`rotation`) or where q puts the tool.
    #[pyo3(signature = (q, *, failure, direction="best", phi="euclidean", weighting="geometry", link=None, joint=None,
                        task="pose", xyz=None, rpy=None, rotation=None, method="gradient-projection", mesh_policy="hull"))]
    #[allow(clippy::too_many_arguments)]
    fn optimize(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        failure: &str,
        direction: &str,
        phi: &str,
        weighting: &str,
        link: Option<usize>,
        joint: Option<usize>,
        task: &str,
        xyz: Option<&Bound<'_, PyAny>>,
        rpy: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        method: &str,
        mesh_policy: &str,
    ) -> PyResult<Optimum> {
        let start = configuration(&self.robot, q)?;
        let goal = target(xyz, rpy, rotation, task)?;
        let direction = match direction {
            "best" => Direction::Best,
            "worst" => Direction::Worst,
            other => {
                return Err(Error::invalid(format!("direction '{other}': expected best or worst")).into())
            }
        };
        let extended = match method {
            "gradient-projection" => false,
            "extended-jacobian" => true,
            other => {
                return Err(Error::invalid(format!(
                    "method '{other}': expected gradient-projection or extended-jacobian"
                ))
                .into())
            }
        };
        let spec = CostSpec { failure, phi, weighting, mesh_policy, link, joint };
        let chain = &self.robot.chain;
        let r = py.detach(|| -> Result<_> {
            let task = self.task(task, &start, goal)?;
            let cost = self.cost(&spec)?;
            let opt =
                optimize(chain, &task, &cost, &start, &GpOptions { direction, ..GpOptions::default() })?;
            let p = if extended {
                polish_extended(chain, &task, &cost, &opt, &NewtonOptions::default())?
            } else {
                Polished {
                    q: opt.q.clone(),
                    value: opt.value,
                    iterations: opt.iterations,
                    stop: opt.stop,
                    projected_gradient_norm: opt.projected_gradient_norm,
                    outcome: "",
                }
            };
            let frames = Frames::at(chain, &p.q)?;
            Ok((opt, p, task.error_norm(&frames), task.kind.as_str()))
        })?;
        let (opt, p, task_error, task_kind) = r;
        Ok(Optimum {
            direction: direction.as_str(),
            method: method.to_string(),
            task: task_kind,
            start_q: array1(py, opt.start_q),
            q: array1(py, p.q),
            start_cost: opt.start_value,
            cost: p.value,
            task_error,
            projected_gradient_norm: p.projected_gradient_norm,
            iterations: p.iterations,
            stop: p.stop.as_str(),
            active_limits: opt.active_limits.iter().map(|i| i + 1).collect(),
            extended_outcome: extended.then_some(p.outcome),
        })
    }

    /// The self-motion loop through q (or, with `all_loops=True`, every loop of its task value
    /// found by multi-start IK), the arcs inside the limits, and the global best and worst of
    /// the failure cost over them with every interior local extremum (one degree of redundancy).
    #[pyo3(signature = (q, *, failure, phi="euclidean", weighting="geometry", link=None, joint=None,
                        task="pose", xyz=None, rpy=None, rotation=None, all_loops=false, mesh_policy="hull"))]
    #[allow(clippy::too_many_arguments)]
    fn self_motion(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        failure: &str,
        phi: &str,
        weighting: &str,
        link: Option<usize>,
        joint: Option<usize>,
        task: &str,
        xyz: Option<&Bound<'_, PyAny>>,
        rpy: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        all_loops: bool,
        mesh_policy: &str,
    ) -> PyResult<SelfMotion> {
        let start = configuration(&self.robot, q)?;
        let goal = target(xyz, rpy, rotation, task)?;
        let spec = CostSpec { failure, phi, weighting, mesh_policy, link, joint };
        let chain = &self.robot.chain;
        let (extrema, start_cost) = py.detach(|| -> Result<_> {
            let task = self.task(task, &start, goal)?;
            let cost = self.cost(&spec)?;
            let trace = TraceOptions::default();
            let (projected, loops) =
                loops_from(chain, &task, &start, all_loops, &trace, &LoopSearchOptions::default())?;
            let start_cost = cost.checked_value(&Frames::at(chain, &projected)?)?;
            let options = ExtremaOptions { trace, ..ExtremaOptions::default() };
            let mut extrema = self_motion_extrema(chain, loops, &cost, &options)?;
            // START is on its loop and inside the limits: a candidate too (as the CLI)
            extrema.include(&RustLoopPoint::start(projected, start_cost));
            Ok((extrema, start_cost))
        })?;
        let analyses = &extrema.loops;
        let worst = extrema.worst.as_ref().map(|p| loop_point(py, p)).transpose()?;
        let best = extrema.best.as_ref().map(|p| loop_point(py, p)).transpose()?;
        let n = chain.dof();
        let mut loops = Vec::with_capacity(analyses.len());
        for a in analyses {
            let mut arcs: Vec<[f64; 2]> = a.arcs.iter().map(|r| [r.start, r.end]).collect();
            arcs.sort_by(|x, y| x[0].total_cmp(&y[0]));
            let count = a.trace.points.len();
            loops.push(Py::new(
                py,
                Loop {
                    closed: a.trace.closed,
                    length: a.trace.length,
                    feasible_fraction: a.feasible_fraction,
                    points: array2(py, a.trace.points.concat(), count, n)?,
                    arc_positions: array1(py, a.trace.arc.clone()),
                    arcs: array2(py, arcs.concat(), arcs.len(), 2)?,
                    winding: a.trace.winding.clone(),
                },
            )?);
        }
        Ok(SelfMotion {
            loops,
            worst,
            best,
            local_minima: analyses
                .iter()
                .flat_map(|a| a.local_minima.iter().map(|p| loop_point(py, p)))
                .collect::<PyResult<_>>()?,
            local_maxima: analyses
                .iter()
                .flat_map(|a| a.local_maxima.iter().map(|p| loop_point(py, p)))
                .collect::<PyResult<_>>()?,
            start_cost,
        })
    }

    /// The workspace map over `grid` (`"X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ"`, m, base frame, x
    /// fastest) with the tool orientation `rpy` or `rotation` (identity if neither), for
    /// a failure cost (as in `optimize`). `shard="k/N"` computes the k-th of N contiguous
    /// blocks of grid points (a job of a job array; `merge_maps` joins them). `starts`
    /// random IK starts per point, seeded per point from `seed`: any split gives the same
    /// rows. `threads` limits the rayon threads (default: all cores).
    #[pyo3(signature = (grid, *, failure, rpy=None, rotation=None, phi="euclidean", weighting="geometry", link=None,
                        joint=None, task="pose", shard="1/1", starts=16, ik_restarts=4, seed=1, threads=None,
                        mesh_policy="hull"))]
    #[allow(clippy::too_many_arguments)]
    fn map(
        &self,
        py: Python<'_>,
        grid: &str,
        failure: &str,
        rpy: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        phi: &str,
        weighting: &str,
        link: Option<usize>,
        joint: Option<usize>,
        task: &str,
        shard: &str,
        starts: usize,
        ik_restarts: usize,
        seed: u64,
        threads: Option<usize>,
        mesh_policy: &str,
    ) -> PyResult<Map> {
        let grid = Grid::parse(grid).map_err(Error::from)?;
        let shard = Shard::parse(shard).map_err(Error::from)?;
        let rotation = orientation(rpy, rotation)?;
        let kind = task_kind(task)?;
        let spec = CostSpec { failure, phi, weighting, mesh_policy, link, joint };
        let description = cost_text(&spec)?;
        let options = MapOptions { starts, ik_restarts, seed, ..MapOptions::default() };
        let chain = &self.robot.chain;
        let table = py.detach(|| -> Result<MapTable> {
            // A cost that cannot be built is the caller's error (its own class), not a map's.
            self.cost(&spec)?;
            // One cost per rayon job; the moments are computed once (cached on the robot).
            let make_cost = || self.cost(&spec).map_err(|e| RustMapError::Cost { message: e.message });
            let indices = shard.indices(grid.len());
            let run =
                || map_points(chain, &grid, &rotation, kind, make_cost, indices.clone(), &options, &|| {});
            let rows = match threads {
                None => run()?,
                Some(t) => rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .map_err(|e| Error::invalid(format!("threads = {t}: {e}")))?
                    .install(run)?,
            };
            let meta = MapMeta::new(chain, &grid, &rotation, kind, &description, &options, shard);
            Ok(MapTable { meta, rows })
        })?;
        Ok(Map { table })
    }

    fn __repr__(&self) -> String {
        let kinds: Vec<&str> = self
            .robot
            .chain
            .joints
            .iter()
            .map(|j| if j.kind == JointKind::Revolute { "R" } else { "P" })
            .collect();
        format!(
            "Robot('{}', dof={}, joints={}, source='{}')",
            self.robot.chain.name,
            self.robot.chain.dof(),
            kinds.concat(),
            self.robot.source.display()
        )
    }
}
