//! `faultline.Robot`: a robot file loaded once, and every analysis at a configuration.
//!
//! Each method parses its arguments while holding the GIL, then releases it for the
//! application layer's work (`Python::detach`), so Python threads (and Dask's threaded
//! workers) run in parallel. The result objects are made in `results`, the `Map` class is `map`'s.

use std::collections::HashMap;
use std::path::PathBuf;

use faultline::mapping::MapSpec;
use faultline::resolve::{self, OptimizeMethod};
use faultline::{analysis, Model};
use faultline_kinematics::{solve_ik_restarts, Frames, IkOptions, JointKind, LoadOptions};
use faultline_maps::{Grid, MapOptions, Shard};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::convert::{self, array1, array2, configuration, cost_spec, measure_spec, orientation, task_spec};
use crate::errors::{Error, Result};
use crate::map::Map;
use crate::results::{Frames as PyFrames, IkSolution, Moments as PyMoments, Optimum, SelfMotion, Settle};
use crate::view::{self, View, ViewRequest};

/// A vector and a row-major n×n matrix, as numpy arrays.
type VectorAndMatrix = (Py<PyArray1<f64>>, Py<PyArray2<f64>>);

/// q̃ (n,), ∇q̃ (n×n) and each joint's status, as `Robot.joint_errors` returns them.
type JointErrorsOut = (Py<PyArray1<f64>>, Py<PyArray2<f64>>, Vec<&'static str>);

/// A serial chain from a URDF or D-H robot file, with gravity and named configurations.
///
/// Joints are numbered 1..n in messages and 0..n-1 in arrays; link k's entries sit at
/// `[k]` with the base at `[0]`. Units SI (m, rad, kg); every vector in the base frame.
///
/// ```python
/// The examples run from the repository root (the vendored robots under `fixtures/`):
/// >>> import faultline
/// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
/// >>> robot
/// Robot('planar3', dof=3, joints=RRR, source='fixtures/robots/planar3.toml')
/// >>> robot.joint_names, robot.link_names
/// (['joint1', 'joint2', 'joint3'], ['link1', 'link2', 'link3'])
/// >>> robot.gravity.tolist(), robot.lower.tolist()
/// ([0.0, -9.81, 0.0], [-inf, -inf, -inf])
///
/// ```
#[pyclass(module = "faultline", frozen)]
pub struct Robot {
    /// The loaded robot and the link objects computed for it so far.
    pub model: Model,
}

#[pymethods]
impl Robot {
    /// Loads a robot file: `.urdf` (meshes from `package://` through `package_paths` and the
    /// ROS environment), an MJCF `.xml` (root `<mujoco>`), a `.xacro` (expanded by the
    /// `xacro` command with `xacro_args`, each `"NAME=VALUE"`) or a D-H `.toml`. `tip` and
    /// `base` name the chain's end links or MJCF bodies (default: the one leaf, the root).
    ///
    /// ```python
    /// >>> import faultline
    /// >>> robot = faultline.Robot.load(
    /// ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    /// ...     tip="panda_hand")
    /// >>> robot.name, robot.dof, robot.joint_kinds[0]
    /// ('panda', 7, 'revolute')
    /// >>> robot.link_names[-1], sorted(robot.configurations)    # the hand is merged into link 7
    /// ('panda_link7', ['home'])
    /// >>> faultline.Robot.load("fixtures/robots/planar3.toml").dof
    /// 3
    ///
    /// ```
    #[staticmethod]
    #[pyo3(signature = (path, *, tip=None, base=None, package_paths=Vec::new(), xacro_args=Vec::new()))]
    fn load(
        py: Python<'_>,
        path: PathBuf,
        tip: Option<String>,
        base: Option<String>,
        package_paths: Vec<PathBuf>,
        xacro_args: Vec<String>,
    ) -> PyResult<Robot> {
        let options = LoadOptions { base, tip, package_paths, xacro_args };
        let model = py.detach(|| Model::load(&path, &options)).map_err(Error::from)?;
        Ok(Robot { model })
    }

    /// The chain's name.
    #[getter]
    fn name(&self) -> String {
        self.model.chain().name.clone()
    }

    /// Degrees of freedom n.
    #[getter]
    fn dof(&self) -> usize {
        self.model.chain().dof()
    }

    /// The joints' names, 1..n.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model.chain().joints.iter().map(|j| j.name.clone()).collect()
    }

    /// `revolute` or `prismatic` per joint.
    #[getter]
    fn joint_kinds(&self) -> Vec<&'static str> {
        self.model.chain().joints.iter().map(|j| j.kind.as_str()).collect()
    }

    /// The moving links' names, 1..n (link k is moved by joint k; the base is not listed).
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.model.chain().link_names().map(str::to_string).collect()
    }

    /// Lower joint limits (rad or m; −inf where unlimited).
    #[getter]
    fn lower<'py>(&self, py: Python<'py>) -> Py<PyArray1<f64>> {
        let joints = &self.model.chain().joints;
        array1(py, joints.iter().map(|j| j.limits.map_or(f64::NEG_INFINITY, |l| l.lower)).collect())
    }

    /// Upper joint limits (rad or m; +inf where unlimited).
    #[getter]
    fn upper<'py>(&self, py: Python<'py>) -> Py<PyArray1<f64>> {
        let joints = &self.model.chain().joints;
        array1(py, joints.iter().map(|j| j.limits.map_or(f64::INFINITY, |l| l.upper)).collect())
    }

    /// Gravity in the base frame, m/s².
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> Py<PyArray1<f64>> {
        let g = self.model.robot.gravity;
        array1(py, vec![g.x, g.y, g.z])
    }

    /// The named configurations of the robot file (always `home`).
    #[getter]
    fn configurations<'py>(&self, py: Python<'py>) -> HashMap<String, Py<PyArray1<f64>>> {
        self.model.robot.configurations.iter().map(|(k, v)| (k.clone(), array1(py, v.clone()))).collect()
    }

    /// The file it was read from.
    #[getter]
    fn source(&self) -> PathBuf {
        self.model.robot.source.clone()
    }

    /// What loading decided (typed notices as sentences: fixed joints merged, defaults used).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.model.chain().notices.iter().map(ToString::to_string).collect()
    }

    /// A configuration as an array: a name (`home`, `zeros`, one of `configurations`) or values.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> robot.configuration("home").tolist(), robot.configuration("zeros").tolist()
    /// ([-1.0, 0.5, 0.5], [0.0, 0.0, 0.0])
    ///
    /// ```
    fn configuration<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Py<PyArray1<f64>>> {
        Ok(array1(py, configuration(&self.model.robot, q)?))
    }

    /// Forward kinematics at q: joint axes, link poses and the tool Jacobian (base frame).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> f = robot.frames([0.0, 0.0, 0.0])
    /// >>> f.tool_pose[:3, 3].tolist()
    /// [3.0, 0.0, 0.0]
    /// >>> f.link_poses.shape, f.jacobian.shape, f.axis_directions[0].tolist()
    /// ((4, 4, 4), (6, 3), [0.0, 0.0, 1.0])
    ///
    /// ```
    fn frames(&self, py: Python<'_>, q: &Bound<'_, PyAny>) -> PyResult<PyFrames> {
        let q = configuration(&self.model.robot, q)?;
        let f = py.detach(|| Frames::at(self.model.chain(), &q)).map_err(Error::from)?;
        PyFrames::new(py, q, &f)
    }

    /// Each link's interest object's moments m, h, I in its own link frame (base at [0]):
    /// `weighting` `geometry` (objects, else collision, else visual shapes; ρ = their density
    /// or 1) or `inertial` (ρ = mass density: m kg, h kg·m, I kg·m²).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> m = robot.moments()
    /// >>> m.weighting, m.mass.tolist()
    /// ('geometry', [0.0, 1.0, 1.0, 1.0])
    /// >>> m.first.shape, m.inertia.shape
    /// ((4, 3), (4, 3, 3))
    /// >>> robot.moments("inertial").mass.tolist()
    /// [0.0, 1.0, 1.0, 1.0]
    ///
    /// ```
    #[pyo3(signature = (weighting="geometry", *, mesh_policy="hull"))]
    fn moments(&self, py: Python<'_>, weighting: &str, mesh_policy: &str) -> PyResult<PyMoments> {
        let (w, p) = (convert::weighting(weighting)?, convert::mesh_policy(mesh_policy)?);
        let objects = py.detach(|| self.model.link_objects(w, p)).map_err(Error::from)?;
        PyMoments::new(py, &objects, w.as_str())
    }

    /// The failure model's joint errors at q: (q̃ (n,), ∇q̃ (n×n, row i = ∂q̃_{i+1}/∂q),
    /// statuses). q̃ is the calibration bound, the locked offset or the free-swinging rest
    /// angle (Sec. IV); rad or m.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> errors, gradient, statuses = robot.joint_errors("home", "calibration:0.01")
    /// >>> errors.tolist(), gradient.shape, statuses
    /// ([0.01, 0.01, 0.01], (3, 3), ['bounded', 'bounded', 'bounded'])
    /// >>> robot.joint_errors("home", "free-swinging")[2]
    /// ['settled', 'settled', 'settled']
    ///
    /// ```
    fn joint_errors<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        failure: &str,
    ) -> PyResult<JointErrorsOut> {
        let q = configuration(&self.model.robot, q)?;
        let n = self.model.chain().dof();
        let outcome =
            py.detach(|| analysis::joint_errors(&self.model.robot, &q, failure)).map_err(Error::from)?;
        let status = outcome.statuses.iter().map(|s| s.as_str()).collect();
        Ok((array1(py, outcome.errors.value), array2(py, outcome.errors.gradient, n, n)?, status))
    }

    /// The failure measures at q and their gradients: `(values, gradient)`, values (n,) of
    /// δ̂_i (eq. 26, every link's object) or, with `link=K`, o_i(Ω_K) (eq. 21) for joints
    /// i = 1..n; gradient (n×n) with row i = ∂values[i]/∂q (eqs. 29–34). Units ρ-units × m².
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load(
    /// ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    /// ...     tip="panda_hand")
    /// >>> q = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    /// >>> values, gradient = robot.measure(q, failure="free-swinging")
    /// >>> values.shape, gradient.shape
    /// ((7,), (7, 7))
    /// >>> round(float(values.sum()), 6)             # Σ_i δ̂_i, m² for unit density
    /// 0.009858
    /// >>> bool(values[0] == 0.0)                    # joint 1's axis is vertical: it does not swing
    /// True
    /// >>> link7 = robot.measure(q, failure="free-swinging", link=7)[0]   # o_i(Ω_7), eq. 21
    /// >>> bool((link7 <= values + 1e-15).all())
    /// True
    ///
    /// ```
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
        let q = configuration(&self.model.robot, q)?;
        let n = self.model.chain().dof();
        let spec = measure_spec(failure, phi, weighting, mesh_policy, link)?;
        let out = py.detach(|| analysis::measure(&self.model, &q, &spec)).map_err(Error::from)?.measures;
        Ok((array1(py, out.value), array2(py, out.gradient, n, n)?))
    }

    /// The clearance of each joint's failure motion q_i + t·q̃_i (t ∈ [0, 1], healthy joints
    /// held) at q against the obstacles of the TOML `scene` file (None: the robot file's own
    /// surroundings, an MJCF worldbody's geoms off the chain): a list of dicts, one per joint
    /// (or `joint`'s), with `faultline clearance --json`'s names — `start_clearance`,
    /// `min_clearance` (m), `at_fraction`, `contact`, `first_contact_fraction`, `link`,
    /// `obstacle`, `outcome`, `direction` (a calibration bound is taken both ways, the worse
    /// reported). `hull=True` takes meshes as their convex hulls.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load(
    /// ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    /// ...     tip="panda_hand")
    /// >>> hit = robot.clearance("home", failure="calibration:0.5", scene="fixtures/scenes/panda-cell.toml", joint=2)
    /// >>> hit[0]["contact"], hit[0]["link"], hit[0]["obstacle"]
    /// (True, 'panda_link5', 'wall')
    ///
    /// ```
    #[pyo3(signature = (q, *, failure, scene=None, joint=None, hull=false))]
    fn clearance<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        failure: &str,
        scene: Option<PathBuf>,
        joint: Option<usize>,
        hull: bool,
    ) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
        let q = configuration(&self.model.robot, q)?;
        crate::clearance::clearance(py, &self.model.robot, &q, failure, scene, joint, hull)
    }

    /// Where joint `joint` (1..n) comes to rest if it loses torque at q (free-swinging,
    /// Sec. IV-C): q̃_i, ∇q̃_i, the settled configuration, whether a stop was hit. O(n) memory.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> s = robot.settle("home", 2)
    /// >>> s.status, s.hit_stop, round(s.joint_error, 6)
    /// ('settled', False, -1.193812)
    /// >>> s.settled_q.shape, s.gradient.shape
    /// ((3,), (3,))
    ///
    /// ```
    fn settle(&self, py: Python<'_>, q: &Bound<'_, PyAny>, joint: usize) -> PyResult<Settle> {
        let q = configuration(&self.model.robot, q)?;
        let s = py.detach(|| analysis::settle(&self.model.robot, &q, joint)).map_err(Error::from)?;
        Ok(Settle {
            joint,
            joint_error: s.joint_error,
            gradient: array1(py, s.gradient),
            hit_stop: s.status.hit_stop(),
            neutral: s.status.is_neutral(),
            status: s.status.as_str(),
            settled_q: array1(py, s.settled_q),
        })
    }

    /// A configuration inside the limits that puts the tool at `xyz` (m, base frame) with
    /// orientation `rpy` or `rotation` (or any orientation with `position_only=True`):
    /// damped least squares from `start` (default `home`), then `restarts` seeded random starts.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> sol = robot.ik([1.5, 0.5, 0.0], position_only=True)
    /// >>> sol.position_residual < 1e-9
    /// True
    /// >>> robot.frames(sol.q).tool_pose[:3, 3].round(6).tolist()
    /// [1.5, 0.5, 0.0]
    ///
    /// ```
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
            Some(s) => configuration(&self.model.robot, s)?,
            None => self.model.robot.parse_q("home").map_err(Error::from)?,
        };
        let options = IkOptions { position_only, ..IkOptions::default() };
        let sol = py
            .detach(|| solve_ik_restarts(self.model.chain(), &target, &start, &options, restarts, seed))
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
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load(
    /// ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    /// ...     tip="panda_hand")
    /// >>> q = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    /// >>> best = robot.optimize(q, failure="free-swinging")     # keeps the hand's pose at q
    /// >>> best.stop, best.cost < best.start_cost
    /// ('converged', True)
    /// >>> import numpy as np
    /// >>> bool(np.allclose(robot.frames(best.q).tool_pose, robot.frames(q).tool_pose, atol=1e-6))
    /// True
    /// >>> planar = faultline.Robot.load("fixtures/robots/planar3.toml")   # x, y in its plane
    /// >>> round(planar.optimize("home", failure="free-swinging", task="plane").cost, 6)
    /// 8.788883
    ///
    /// ```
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
        let start = configuration(&self.model.robot, q)?;
        let task = task_spec(task, xyz, rpy, rotation)?;
        let direction = resolve::direction(direction).map_err(Error::from)?;
        let method: OptimizeMethod = method.parse().map_err(Error::from)?;
        let spec = cost_spec(failure, phi, weighting, mesh_policy, link, joint)?;
        let chain = self.model.chain();
        let (kind, result) = py
            .detach(|| -> faultline::Result<_> {
                let task = task.task(chain, &start)?;
                let cost = spec.build(&self.model)?;
                Ok((task.kind, resolve::optimize(chain, &task, &cost, &start, direction, method)?))
            })
            .map_err(Error::from)?;
        Ok(Optimum::new(py, direction.as_str(), method.as_str(), kind.as_str(), result))
    }

    /// The self-motion loop through q (or, with `all_loops=True`, every loop of its task value
    /// found by multi-start IK), the arcs inside the limits, and the global best and worst of
    /// the failure cost over them with every interior local extremum (one degree of redundancy).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load(
    /// ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    /// ...     tip="panda_hand")
    /// >>> q = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
    /// >>> motion = robot.self_motion(q, failure="free-swinging")
    /// >>> len(motion.loops), motion.loops[0].closed
    /// (1, True)
    /// >>> motion.best.cost <= motion.start_cost <= motion.worst.cost
    /// True
    /// >>> round(motion.worst.cost / motion.best.cost, 2)     # the same hand pose, 2.6x the motion
    /// 2.6
    /// >>> motion.best.q.shape, motion.loops[0].points.shape[1]
    /// ((7,), 7)
    ///
    /// ```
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
        let start = configuration(&self.model.robot, q)?;
        let task = task_spec(task, xyz, rpy, rotation)?;
        let spec = cost_spec(failure, phi, weighting, mesh_policy, link, joint)?;
        let chain = self.model.chain();
        let motion = py
            .detach(|| -> faultline::Result<_> {
                let task = task.task(chain, &start)?;
                let cost = spec.build(&self.model)?;
                resolve::self_motion(chain, &task, &cost, &start, all_loops)
            })
            .map_err(Error::from)?;
        SelfMotion::new(py, &motion, chain.dof())
    }

    /// A self-contained 3-D page (three.js embedded, no network) of the robot at `q`: the
    /// arm from its visual meshes (collision geometry and the link objects a toggle away),
    /// each joint's failure q_i + t·q̃_i as a ghost with a slider, the links coloured by
    /// their share of the selected joint's measure (as in `measure`) and, with
    /// `self_motion=True`, each self-motion loop of the task (as in `self_motion`) with the
    /// cost Σ_i of the measure (or joint `joint`'s alone) along it; with `scene` (a scene
    /// file, as in `clearance`; `hull` as there) the obstacles and each joint's clearance
    /// (as in `clearance`, at `q`). The page of `faultline view`; `View._repr_html_` shows it in Jupyter, `View.save(path)` writes it.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> v = robot.view("home", failure="calibration:0.1", phi="path-length")
    /// >>> import json; json.loads(v.scene_json)["joints"][0]["measure"] > 0
    /// True
    /// >>> v._repr_html_().startswith("<iframe srcdoc=")
    /// True
    ///
    /// ```
    #[pyo3(signature = (q, *, failure, phi="euclidean", weighting="geometry", link=None, mesh_policy="hull",
                        self_motion=false, all_loops=false, joint=None, task="pose", xyz=None, rpy=None, rotation=None,
                        scene=None, hull=false))]
    #[allow(clippy::too_many_arguments)]
    fn view(
        &self,
        py: Python<'_>,
        q: &Bound<'_, PyAny>,
        failure: &str,
        phi: &str,
        weighting: &str,
        link: Option<usize>,
        mesh_policy: &str,
        self_motion: bool,
        all_loops: bool,
        joint: Option<usize>,
        task: &str,
        xyz: Option<&Bound<'_, PyAny>>,
        rpy: Option<&Bound<'_, PyAny>>,
        rotation: Option<&Bound<'_, PyAny>>,
        scene: Option<PathBuf>,
        hull: bool,
    ) -> PyResult<View> {
        let start = configuration(&self.model.robot, q)?;
        let measure = measure_spec(failure, phi, weighting, mesh_policy, link)?;
        let self_motion =
            if self_motion { Some((task_spec(task, xyz, rpy, rotation)?, joint, all_loops)) } else { None };
        let request = ViewRequest { measure, self_motion, scene: scene.map(|s| (s, hull)) };
        Ok(py.detach(|| view::build(&self.model, &start, request)).map_err(Error::from)?)
    }

    /// The workspace map over `grid` (`"X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ"`, m, base frame, x
    /// fastest) with the tool orientation `rpy` or `rotation` (identity if neither), for
    /// a failure cost (as in `optimize`). `shard="k/N"` computes the k-th of N contiguous
    /// blocks of grid points (a job of a job array; `merge_maps` joins them). `starts`
    /// random IK starts per point, seeded per point from `seed`: any split gives the same
    /// rows. `threads` limits the rayon threads (default: all cores).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load(
    /// ...     "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
    /// ...     tip="panda_hand")
    /// >>> m = robot.map("0.3:0.5:2,-0.1:0.1:2,0.5:0.5:1", rpy=[3.14159, 0, 0],
    /// ...               failure="free-swinging")             # 2×2×1 points, the hand pointing down
    /// >>> m
    /// Map(robot='panda', grid='0.3:0.5:2,-0.1:0.1:2,0.5:0.5:1', shard=1/1, points=4, reachable=4)
    /// >>> c = m.columns
    /// >>> c["reachable"].tolist(), c["method"][0], c["best_q"].shape
    /// ([True, True, True, True], 'self-motion', (4, 7))
    /// >>> bool((c["best"] <= c["worst"]).all())
    /// True
    /// >>> first = robot.map("0.3:0.5:2,-0.1:0.1:2,0.5:0.5:1", rpy=[3.14159, 0, 0],
    /// ...                   failure="free-swinging", shard="1/2")     # points 1 and 2 of 4
    /// >>> len(first), first.columns["best"].tolist() == c["best"][:2].tolist()
    /// (2, True)
    ///
    /// ```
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
        let task = faultline::task::task_kind(task).map_err(Error::from)?;
        let cost = cost_spec(failure, phi, weighting, mesh_policy, link, joint)?;
        let options = MapOptions { starts, ik_restarts, seed, ..MapOptions::default() };
        let spec = MapSpec { grid, rotation, task, cost, shard, options };
        let table = py.detach(|| -> Result<_> {
            let run = || spec.compute(&self.model, &|| {});
            Ok(match threads {
                None => run()?,
                Some(t) => rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .map_err(|e| Error::invalid(format!("threads = {t}: {e}")))?
                    .install(run)?,
            })
        })?;
        Ok(Map { table })
    }

    fn __repr__(&self) -> String {
        let kinds: Vec<&str> = self
            .model
            .chain()
            .joints
            .iter()
            .map(|j| if j.kind == JointKind::Revolute { "R" } else { "P" })
            .collect();
        format!(
            "Robot('{}', dof={}, joints={}, source='{}')",
            self.model.chain().name,
            self.model.chain().dof(),
            kinds.concat(),
            self.model.robot.source.display()
        )
    }
}
