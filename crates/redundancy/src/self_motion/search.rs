//! Every loop of a task value: multi-start IK from seeded random starts, each solution
//! traced unless it lies on a loop already found.

use faultline_kinematics::rng::SeededRng;
use faultline_kinematics::{solve_ik_restarts, Chain, Frames, IkOptions, JointKind};
use nalgebra::{Isometry3, Translation3};

use super::limits::nearest_equivalent;
use super::loops::SelfMotionLoop;
use super::trace::{dist, dot, trace_loop, TraceOptions, Tracer};
use crate::error::{check_finite, RedundancyError, Result};
use crate::task::{Task, TaskKind};

/// Settings of [`find_loops`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopSearchOptions {
    /// Random IK starts tried (each with `ik_restarts` inner restarts).
    pub starts: usize,
    /// Inner restarts of each [`solve_ik_restarts`] call.
    pub ik_restarts: usize,
    /// Seed of the start generator (results repeat for a seed).
    pub seed: u64,
    /// Two configurations are on the same loop when, after sliding along the loop to the
    /// nearest point, they are closer than this (rad/m).
    pub same_loop_distance: f64,
}

impl Default for LoopSearchOptions {
    fn default() -> Self {
        LoopSearchOptions { starts: 32, ik_restarts: 4, seed: 1, same_loop_distance: 1e-6 }
    }
}

/// The distance from q (on the manifold) to a traced loop: from the nearest traced point,
/// three slides along the tangent and back onto the task, then the joint-space distance
/// (revolute joints compared modulo 2π).
pub fn distance_to_loop(
    chain: &Chain,
    lp: &SelfMotionLoop,
    q: &[f64],
    options: &TraceOptions,
) -> Result<f64> {
    let kinds: Vec<JointKind> = chain.joints.iter().map(|j| j.kind).collect();
    let mut tr = Tracer::new(chain, &lp.task, *options)?;
    let mut best = (f64::INFINITY, 0usize);
    for (k, p) in lp.points.iter().enumerate() {
        let (qw, _) = nearest_equivalent(&kinds, q, p);
        let d = dist(&qw, p);
        if d < best.0 {
            best = (d, k);
        }
    }
    let mut cur = lp.points[best.1].clone();
    let mut t = lp.tangents[best.1].clone();
    let mut tn = vec![0.0; q.len()];
    for _ in 0..4 {
        let (qw, _) = nearest_equivalent(&kinds, q, &cur);
        let delta = dot(&t, &qw.iter().zip(&cur).map(|(a, b)| a - b).collect::<Vec<_>>());
        let mut next: Vec<f64> = cur.iter().zip(&t).map(|(a, b)| a + delta * b).collect();
        if tr.correct(&mut next)?.is_err() {
            break;
        }
        tr.tangent(&next, Some(&t), &mut tn)?;
        t.copy_from_slice(&tn);
        cur = next;
    }
    let (qw, _) = nearest_equivalent(&kinds, q, &cur);
    Ok(dist(&qw, &cur))
}

/// Every loop of the task value of `task` that multi-start IK finds: `starts` seeded
/// random starts (inside the limits; ±π where unlimited), each solved by
/// [`solve_ik_restarts`] (position-only for position and plane tasks — for a plane task the
/// IK also meets the target's z, which a planar arm keeps anyway), polished onto the task
/// and traced unless it lies on a loop already found ([`distance_to_loop`] below
/// `same_loop_distance`). `first` (if any) is traced first. Starts that fail, and loops
/// through a singular configuration that cannot be traced, are skipped.
pub fn find_loops(
    chain: &Chain,
    task: &Task,
    first: Option<&[f64]>,
    trace: &TraceOptions,
    search: &LoopSearchOptions,
) -> Result<Vec<SelfMotionLoop>> {
    let n = chain.dof();
    Tracer::new(chain, task, *trace)?;
    let mut loops: Vec<SelfMotionLoop> = Vec::new();
    let consider = |q: &[f64], loops: &mut Vec<SelfMotionLoop>| -> Result<()> {
        let mut tr = Tracer::new(chain, task, *trace)?;
        let mut qc = q.to_vec();
        if tr.correct(&mut qc)?.is_err() {
            return Ok(());
        }
        for lp in loops.iter() {
            if distance_to_loop(chain, lp, &qc, trace)? < search.same_loop_distance {
                return Ok(());
            }
        }
        match trace_loop(chain, task, &qc, trace) {
            Ok(lp) => loops.push(lp),
            Err(RedundancyError::Singular { .. }) | Err(RedundancyError::TraceFailed { .. }) => {}
            Err(e) => return Err(e),
        }
        Ok(())
    };
    if let Some(q) = first {
        check_finite("start q", q, n)?;
        consider(q, &mut loops)?;
    }
    let target = match task.kind {
        TaskKind::Pose => task.target,
        TaskKind::Position | TaskKind::Plane => {
            Isometry3::from_parts(Translation3::from(task.target.translation.vector), Default::default())
        }
    };
    let ik = IkOptions {
        position_only: task.kind != TaskKind::Pose,
        position_tolerance: 1e-10,
        orientation_tolerance: 1e-10,
        ..IkOptions::default()
    };
    let mut rng = SeededRng::xorshift(search.seed.wrapping_mul(0x2545_f491_4f6c_dd1d) | 1);
    for s in 0..search.starts {
        let q = rng.q_inside(chain);
        if let Ok(sol) =
            solve_ik_restarts(chain, &target, &q, &ik, search.ik_restarts, search.seed.wrapping_add(s as u64))
        {
            consider(&sol.q, &mut loops)?;
        }
    }
    Ok(loops)
}

/// The self-motion of START's task value: START projected onto the task (Newton
/// re-projection inside the limits) and the loop through it, or with `all_loops` every
/// loop of that task value that [`find_loops`] finds (the one through START first).
/// Returns the projected START with the loops; [`self_motion_extrema`](crate::self_motion_extrema) analyses them.
pub fn loops_from(
    chain: &Chain,
    task: &Task,
    start: &[f64],
    all_loops: bool,
    trace: &TraceOptions,
    search: &LoopSearchOptions,
) -> Result<(Vec<f64>, Vec<SelfMotionLoop>)> {
    let mut projected = start.to_vec();
    let mut frames = Frames::new(chain);
    let mut scratch = crate::projection::ProjectionScratch::new(chain.dof());
    crate::projection::project_onto_task(
        chain,
        task,
        &mut projected,
        &mut frames,
        &mut scratch,
        &crate::projection::ProjectionOptions::default(),
    )?;
    let loops = if all_loops {
        find_loops(chain, task, Some(&projected), trace, search)?
    } else {
        vec![trace_loop(chain, task, &projected, trace)?]
    };
    Ok((projected, loops))
}
