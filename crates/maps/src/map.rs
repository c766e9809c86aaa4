//! The map itself: at each grid point, whether the hand pose is reachable inside the
//! joint limits, and the best (smallest) and worst (largest) cost over every
//! configuration that reaches it — over the self-motion loops for one degree of
//! redundancy, over multi-start IK solutions otherwise.

use std::ops::Range;

use faultline_kinematics::rng::{mix64, SeededRng, GOLDEN};
use faultline_kinematics::{solve_ik_restarts, Chain, Frames, IkOptions, KinematicsError};
use faultline_redundancy::{
    find_loops, optimize, self_motion_extrema, Criterion, Direction, ExtremaOptions, GpOptions,
    LoopSearchOptions, Task, TaskKind, TraceOptions,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use crate::error::{MapError, Result};
use crate::grid::Grid;

/// How a point's best and worst were found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// One degree of redundancy: the global extrema over every self-motion loop's arcs
    /// inside the limits (`find_loops` + `self_motion_extrema`).
    SelfMotion,
    /// Any other redundancy (none, or more than one): the extrema over the distinct
    /// multi-start IK solutions.
    Ik,
}

impl Method {
    /// The name in files and output: `self-motion` or `ik`.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::SelfMotion => "self-motion",
            Method::Ik => "ik",
        }
    }

    /// The method of a name written by [`Method::as_str`].
    pub fn parse(text: &str) -> Option<Method> {
        match text {
            "self-motion" => Some(Method::SelfMotion),
            "ik" => Some(Method::Ik),
            _ => None,
        }
    }

    /// The method a chain of `dof` joints uses for a task of `kind`: self-motion when
    /// n = m + 1, IK otherwise.
    pub fn for_task(dof: usize, kind: TaskKind) -> Method {
        if dof == kind.rows() + 1 {
            Method::SelfMotion
        } else {
            Method::Ik
        }
    }
}

/// Settings of [`map_points`]. Every point's random starts come from a seed that depends
/// only on `seed` and the point's grid index ([`point_seed`]), so a map is the same for
/// any shard split, thread count or order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapOptions {
    /// Random IK starts per point: the loop search's starts (self-motion), the IK
    /// solutions tried (IK method), and the reachability check's budget.
    pub starts: usize,
    /// Inner restarts of each IK solve.
    pub ik_restarts: usize,
    /// The map's seed.
    pub seed: u64,
    /// The self-motion trace's settings.
    pub trace: TraceOptions,
    /// Root-finding iterations per extremum or limit crossing along a loop.
    pub max_refine_iterations: usize,
    /// Two configurations are on one loop (or are one IK solution) when closer than this (rad/m).
    pub same_loop_distance: f64,
}

impl Default for MapOptions {
    /// 16 starts (on the Panda, 8 missed a loop at 1 of 24 poses that 16 and 32 agree on),
    /// 4 IK restarts, seed 1, the default trace.
    fn default() -> Self {
        MapOptions {
            starts: 16,
            ik_restarts: 4,
            seed: 1,
            trace: TraceOptions::default(),
            max_refine_iterations: ExtremaOptions::default().max_refine_iterations,
            same_loop_distance: LoopSearchOptions::default().same_loop_distance,
        }
    }
}

/// One grid point of a map.
#[derive(Debug, Clone, PartialEq)]
pub struct MapRow {
    /// Grid index (x fastest).
    pub index: usize,
    /// Grid cell `[ix, iy, iz]`.
    pub cell: [usize; 3],
    /// Target tool position, m, base frame.
    pub position: [f64; 3],
    /// Whether some configuration inside the joint limits reaches the target.
    pub reachable: bool,
    /// How best and worst were found.
    pub method: Method,
    /// Self-motion loops traced (self-motion) or distinct IK solutions evaluated (IK).
    pub loops: usize,
    /// The smallest cost over the reaching configurations (the cost's unit, ρ-units × m²).
    pub best: Option<f64>,
    /// The largest cost.
    pub worst: Option<f64>,
    /// The configuration of `best` (rad or m, inside the limits).
    pub best_q: Option<Vec<f64>>,
    /// The configuration of `worst`.
    pub worst_q: Option<Vec<f64>>,
    /// Why a reachable point has no extrema (a trace failure, a cost refused), if it has none.
    pub error: Option<String>,
}

/// The random-start seed of grid point `index` in a map seeded `seed` (splitmix64 of both):
/// independent of shard, thread and order.
pub fn point_seed(seed: u64, index: usize) -> u64 {
    mix64(seed ^ (index as u64).wrapping_add(1).wrapping_mul(GOLDEN))
}

/// The target tool pose of grid index `index`: the grid position with `rotation`.
pub fn target_pose(grid: &Grid, rotation: &UnitQuaternion<f64>, index: usize) -> Isometry3<f64> {
    let p = grid.position(index);
    Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), *rotation)
}

/// Checks options and inputs once, before any point.
fn check_inputs(
    chain: &Chain,
    grid: &Grid,
    rotation: &UnitQuaternion<f64>,
    indices: &Range<usize>,
    options: &MapOptions,
) -> Result<()> {
    let q = rotation.coords;
    if let Some(&value) = q.iter().find(|v| !v.is_finite()) {
        return Err(MapError::NotFinite { what: "the tool rotation (quaternion)", value });
    }
    Grid::new(grid.x, grid.y, grid.z)?;
    if indices.start > indices.end || indices.end > grid.len() {
        return Err(MapError::IndicesOutOfRange { start: indices.start, end: indices.end, len: grid.len() });
    }
    if options.starts == 0 {
        return Err(MapError::InvalidOption {
            name: "starts",
            value: "0".into(),
            reason: "at least one IK start per point",
        });
    }
    if !(options.same_loop_distance.is_finite() && options.same_loop_distance > 0.0) {
        return Err(MapError::InvalidOption {
            name: "same_loop_distance",
            value: options.same_loop_distance.to_string(),
            reason: "a positive distance",
        });
    }
    if chain.dof() == 0 {
        return Err(MapError::InvalidOption {
            name: "chain",
            value: chain.name.clone(),
            reason: "has no joint",
        });
    }
    Ok(())
}

/// Computes the map rows of grid indices `indices` (in order). The target of index i is
/// the tool pose at [`Grid::position`] with orientation `rotation` (base frame); the task
/// holds the rows of `task_kind`. `make_cost` builds one cost per worker (a
/// [`faultline_redundancy::FailureCost`] is not `Sync`); `progress` is called once per
/// finished point, from any thread. Per-point failures (a trace that fails, a cost that
/// refuses a configuration) become a row with `error` set, never an `Err`; bad input
/// (non-finite rotation, indices outside the grid, zero starts, a cost that cannot be
/// built) is an `Err` before any point.
///
/// ```
/// use faultline_kinematics::{dh_chain, DhLink};
/// use faultline_maps::{map_points, Grid, MapOptions, Method};
/// use faultline_redundancy::{Criterion, Manipulability, TaskKind};
/// use nalgebra::UnitQuaternion;
/// let chain = dh_chain("planar3", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
/// let grid = Grid::parse("0.5:4:2,0.5:0.5:1,0:0:1").unwrap();
/// let rows = map_points(
///     &chain, &grid, &UnitQuaternion::identity(), TaskKind::Plane,
///     || Ok(Manipulability::new(TaskKind::Plane)), 0..grid.len(),
///     &MapOptions::default(), &|| {},
/// ).unwrap();
/// assert!(rows[0].reachable && rows[0].method == Method::SelfMotion);
/// assert!(rows[0].best.unwrap() <= rows[0].worst.unwrap());
/// assert!(!rows[1].reachable); // (4, 0.5) lies beyond the 3 m reach
/// ```
#[allow(clippy::too_many_arguments)]
pub fn map_points<C, F>(
    chain: &Chain,
    grid: &Grid,
    rotation: &UnitQuaternion<f64>,
    task_kind: TaskKind,
    make_cost: F,
    indices: Range<usize>,
    options: &MapOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<MapRow>>
where
    C: Criterion,
    F: Fn() -> Result<C> + Sync,
{
    check_inputs(chain, grid, rotation, &indices, options)?;
    // Build one cost here so that a cost that cannot be built is an error, not a row.
    let first = make_cost()?;
    drop(first);
    let point = |cost: &mut Option<C>, index: usize| -> MapRow {
        if cost.is_none() {
            *cost = make_cost().ok();
        }
        let row = match cost.as_ref() {
            Some(c) => map_point(chain, grid, rotation, task_kind, c, index, options),
            None => {
                let mut row = empty_row(chain, grid, task_kind, index);
                row.error = Some("the cost could not be built on this worker".into());
                row
            }
        };
        progress();
        row
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        Ok(indices.into_par_iter().map_init(|| None, point).collect())
    }
    #[cfg(not(feature = "parallel"))]
    {
        let mut cost = None;
        Ok(indices.map(|i| point(&mut cost, i)).collect())
    }
}

fn empty_row(chain: &Chain, grid: &Grid, task_kind: TaskKind, index: usize) -> MapRow {
    MapRow {
        index,
        cell: grid.cell(index),
        position: grid.position(index),
        reachable: false,
        method: Method::for_task(chain.dof(), task_kind),
        loops: 0,
        best: None,
        worst: None,
        best_q: None,
        worst_q: None,
        error: None,
    }
}

/// The IK target and options of a task: the full pose, or the position alone.
fn ik_problem(task: &Task) -> (Isometry3<f64>, IkOptions) {
    let target = match task.kind {
        TaskKind::Pose => task.target,
        TaskKind::Position | TaskKind::Plane => Isometry3::from_parts(
            Translation3::from(task.target.translation.vector),
            UnitQuaternion::identity(),
        ),
    };
    let ik = IkOptions {
        position_only: task.kind != TaskKind::Pose,
        position_tolerance: 1e-10,
        orientation_tolerance: 1e-10,
        ..IkOptions::default()
    };
    (target, ik)
}

/// Whether two configurations are the same (revolute joints modulo 2π) within `tol`.
fn same_configuration(chain: &Chain, a: &[f64], b: &[f64], tol: f64) -> bool {
    let d2: f64 = chain
        .joints
        .iter()
        .zip(a.iter().zip(b))
        .map(|(j, (x, y))| {
            let mut d = x - y;
            if j.kind == faultline_kinematics::JointKind::Revolute {
                d -= std::f64::consts::TAU * (d / std::f64::consts::TAU).round();
            }
            d * d
        })
        .sum();
    d2.sqrt() < tol
}

/// An extremum found on the traced loops, improved by gradient projection from it (the
/// loop analysis locates extrema between trace points to its refinement budget; on the
/// Panda this gains up to 3e-4 relative). Kept only if strictly better, on the task and
/// inside the limits; otherwise the extremum stands.
fn polish(
    chain: &Chain,
    task: &Task,
    cost: &dyn Criterion,
    direction: Direction,
    value: f64,
    q: Vec<f64>,
) -> (f64, Vec<f64>) {
    let options = GpOptions { direction, ..GpOptions::default() };
    match optimize(chain, task, cost, &q, &options) {
        Ok(opt)
            if opt.value.is_finite()
                && direction.sign() * (opt.value - value) < 0.0
                && opt.task_error <= options.task_tolerance.max(chain.position_resolution())
                && chain.within_limits(&opt.q) =>
        {
            (opt.value, opt.q)
        }
        _ => (value, q),
    }
}

/// One grid point (what [`map_points`] computes for each index).
pub fn map_point(
    chain: &Chain,
    grid: &Grid,
    rotation: &UnitQuaternion<f64>,
    task_kind: TaskKind,
    cost: &dyn Criterion,
    index: usize,
    options: &MapOptions,
) -> MapRow {
    let mut row = empty_row(chain, grid, task_kind, index);
    let task = Task::new(task_kind, target_pose(grid, rotation, index));
    let (target, ik) = ik_problem(&task);
    let seed = point_seed(options.seed, index);
    let mut rng = SeededRng::xorshift(seed | 1);
    let mut solve = |s: usize| -> std::result::Result<Option<Vec<f64>>, KinematicsError> {
        let start = rng.q_inside(chain);
        match solve_ik_restarts(chain, &target, &start, &ik, options.ik_restarts, seed.wrapping_add(s as u64))
        {
            Ok(sol) => Ok(Some(sol.q)),
            Err(KinematicsError::Unreachable { .. }) => Ok(None),
            Err(e) => Err(e),
        }
    };
    match row.method {
        Method::SelfMotion => {
            // Reachability: the first IK start that succeeds (its q is inside the limits).
            let mut first = None;
            for s in 0..options.starts {
                match solve(s) {
                    Ok(Some(q)) => {
                        first = Some(q);
                        break;
                    }
                    Ok(None) => {}
                    Err(e) => {
                        row.error = Some(e.to_string());
                        return row;
                    }
                }
            }
            let Some(first) = first else { return row };
            row.reachable = true;
            let search = LoopSearchOptions {
                starts: options.starts,
                ik_restarts: options.ik_restarts,
                seed,
                same_loop_distance: options.same_loop_distance,
            };
            let extrema =
                ExtremaOptions { trace: options.trace, max_refine_iterations: options.max_refine_iterations };
            let result = find_loops(chain, &task, Some(&first), &options.trace, &search).and_then(|loops| {
                row.loops = loops.len();
                self_motion_extrema(chain, loops, cost, &extrema)
            });
            match result {
                Ok(ex) => {
                    if let (Some(b), Some(w)) = (ex.best, ex.worst) {
                        let (best, best_q) = polish(chain, &task, cost, Direction::Best, b.value, b.q);
                        let (worst, worst_q) = polish(chain, &task, cost, Direction::Worst, w.value, w.q);
                        row.best = Some(best);
                        row.worst = Some(worst);
                        row.best_q = Some(best_q);
                        row.worst_q = Some(worst_q);
                    } else if row.loops == 0 {
                        row.error =
                            Some("no self-motion loop could be traced (a singular configuration?)".into());
                    } else {
                        row.error = Some("no traced loop has a configuration inside the limits".into());
                    }
                }
                Err(e) => row.error = Some(e.to_string()),
            }
        }
        Method::Ik => {
            let mut solutions: Vec<Vec<f64>> = Vec::new();
            for s in 0..options.starts {
                match solve(s) {
                    Ok(Some(q)) => {
                        if !solutions
                            .iter()
                            .any(|p| same_configuration(chain, p, &q, options.same_loop_distance))
                        {
                            solutions.push(q);
                        }
                    }
                    Ok(None) => {}
                    Err(e) => {
                        row.error = Some(e.to_string());
                        break;
                    }
                }
            }
            row.reachable = !solutions.is_empty();
            row.loops = solutions.len();
            let mut frames = Frames::new(chain);
            let mut best: Option<(f64, &Vec<f64>)> = None;
            let mut worst: Option<(f64, &Vec<f64>)> = None;
            for q in &solutions {
                if let Err(e) = frames.update(chain, q) {
                    row.error = Some(e.to_string());
                    continue;
                }
                let f = cost.value(&frames, q);
                if !f.is_finite() {
                    row.error = Some(format!("criterion '{}' is {f} at an IK solution", cost.name()));
                    continue;
                }
                if best.is_none_or(|(b, _)| f < b) {
                    best = Some((f, q));
                }
                if worst.is_none_or(|(w, _)| f > w) {
                    worst = Some((f, q));
                }
            }
            if let (Some((b, bq)), Some((w, wq))) = (best, worst) {
                // With two or more degrees of redundancy gradient projection improves the
                // best and worst IK solution; with none it has nothing to move (and refuses).
                let (b, bq) = polish(chain, &task, cost, Direction::Best, b, bq.clone());
                let (w, wq) = polish(chain, &task, cost, Direction::Worst, w, wq.clone());
                row.best = Some(b);
                row.worst = Some(w);
                row.best_q = Some(bq);
                row.worst_q = Some(wq);
            }
        }
    }
    row
}
