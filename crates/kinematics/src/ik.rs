//! Damped least-squares inverse kinematics to a tool pose, respecting joint limits.

use nalgebra::{Isometry3, Matrix6, Matrix6xX, Vector6};

use crate::chain::Chain;
use crate::error::{IkProblem, KinematicsError, Result};
use crate::frames::Frames;
use crate::rng::{SeededRng, GOLDEN};

/// Settings of [`solve_ik`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkOptions {
    /// Largest accepted position error, m (raised to [`crate::Chain::position_resolution`]
    /// for arms so large that f64 cannot resolve it).
    pub position_tolerance: f64,
    /// Largest accepted orientation error (rotation angle), rad.
    pub orientation_tolerance: f64,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Initial damping λ (adapted Levenberg–Marquardt style).
    pub damping: f64,
    /// Largest joint step per iteration (rad or m).
    pub max_step: f64,
    /// Reach only the tool position, leaving its orientation free.
    pub position_only: bool,
}

impl Default for IkOptions {
    fn default() -> Self {
        IkOptions {
            position_tolerance: 1e-9,
            orientation_tolerance: 1e-9,
            max_iterations: 1000,
            damping: 1e-2,
            max_step: 0.2,
            position_only: false,
        }
    }
}

/// A configuration that reaches the pose, with its residuals.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// The joint values (rad or m), within limits.
    pub q: Vec<f64>,
    /// Remaining position error, m.
    pub position_residual: f64,
    /// Remaining orientation error, rad (0 when `position_only`).
    pub orientation_residual: f64,
    /// Iterations used.
    pub iterations: usize,
}

/// The 6-vector pose error (position first, then rotation vector, world frame) from the
/// current tool pose to the target.
pub fn pose_error(current: &Isometry3<f64>, target: &Isometry3<f64>) -> Vector6<f64> {
    let dp = target.translation.vector - current.translation.vector;
    let dr = (target.rotation * current.rotation.inverse()).scaled_axis();
    Vector6::new(dp.x, dp.y, dp.z, dr.x, dr.y, dr.z)
}

/// Rejects a non-finite target and settings the iteration cannot use.
fn check_request(target: &Isometry3<f64>, o: &IkOptions) -> Result<()> {
    let bad = |problem: IkProblem| Err(KinematicsError::InvalidIkRequest { problem });
    let t = target.translation.vector;
    let r = target.rotation.coords;
    if !t.iter().chain(r.iter()).all(|v| v.is_finite()) {
        return bad(IkProblem::TargetNotFinite { translation: t.into(), rotation: r.into() });
    }
    for (option, value) in
        [("position_tolerance", o.position_tolerance), ("orientation_tolerance", o.orientation_tolerance)]
    {
        if value.is_nan() || value < 0.0 {
            return bad(IkProblem::Tolerance { option, value });
        }
    }
    if !(o.damping.is_finite() && o.damping >= 0.0) {
        return bad(IkProblem::Damping { value: o.damping });
    }
    if !(o.max_step.is_finite() && o.max_step > 0.0) {
        return bad(IkProblem::MaxStep { value: o.max_step });
    }
    Ok(())
}

/// Solves for q with the tool frame at `target` (world frame), starting from `start`,
/// by damped least squares `Δq = Jᵀ(JJᵀ + λ²E)⁻¹e` with adaptive λ, clamping every
/// iterate into the joint limits. Returns [`KinematicsError::Unreachable`] with the
/// residuals and the best configuration when the tolerance is not met, and
/// [`KinematicsError::InvalidIkRequest`] for a non-finite target or unusable options.
///
/// ```
/// use faultline_kinematics::{dh_chain, solve_ik, DhLink, Frames, IkOptions};
/// let chain = dh_chain("planar", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
/// let goal = *Frames::at(&chain, &[0.3, 0.4, -0.5]).unwrap().tool_pose();
/// let sol = solve_ik(&chain, &goal, &[0.1, 0.1, 0.1], &IkOptions::default()).unwrap();
/// assert!(sol.position_residual < 1e-9);
/// ```
pub fn solve_ik(
    chain: &Chain,
    target: &Isometry3<f64>,
    start: &[f64],
    options: &IkOptions,
) -> Result<IkSolution> {
    chain.check_q(start)?;
    check_request(target, options)?;
    let n = chain.dof();
    let mut q = start.to_vec();
    chain.clamp_to_limits(&mut q);
    let mut frames = Frames::new(chain);
    let mut jac = Matrix6xX::zeros(n);
    let mut trial = q.clone();
    let weights =
        if options.position_only { Vector6::new(1.0, 1.0, 1.0, 0.0, 0.0, 0.0) } else { Vector6::repeat(1.0) };
    let residual = |e: &Vector6<f64>| e.component_mul(&weights).norm_squared();
    frames.update(chain, &q)?;
    let mut err = pose_error(frames.tool_pose(), target);
    let mut cost = residual(&err);
    let mut lambda = options.damping;
    let mut iterations = 0;
    // never below what f64 resolves at this arm's size (Chain::position_resolution)
    let position_tolerance = options.position_tolerance.max(chain.position_resolution());
    let done = |e: &Vector6<f64>| {
        e.fixed_rows::<3>(0).norm() <= position_tolerance
            && (options.position_only || e.fixed_rows::<3>(3).norm() <= options.orientation_tolerance)
    };
    while !done(&err) && iterations < options.max_iterations {
        iterations += 1;
        let p = frames.tool_pose().translation.vector.into();
        frames.jacobian_into(n, &p, &mut jac)?;
        for r in 0..6 {
            jac.row_mut(r).scale_mut(weights[r]);
        }
        let e = err.component_mul(&weights);
        let jjt: Matrix6<f64> = &jac * jac.transpose() + Matrix6::identity() * (lambda * lambda);
        let Some(chol) = jjt.cholesky() else {
            lambda *= 10.0;
            continue;
        };
        let y = chol.solve(&e);
        let dq = jac.transpose() * y;
        let scale = (options.max_step / dq.amax().max(f64::MIN_POSITIVE)).min(1.0);
        for (t, (&qi, &d)) in trial.iter_mut().zip(q.iter().zip(dq.iter())) {
            *t = qi + scale * d;
        }
        chain.clamp_to_limits(&mut trial);
        frames.update(chain, &trial)?;
        let trial_err = pose_error(frames.tool_pose(), target);
        let trial_cost = residual(&trial_err);
        if trial_cost < cost {
            q.copy_from_slice(&trial);
            err = trial_err;
            cost = trial_cost;
            lambda = (lambda * 0.5).max(1e-9);
        } else {
            frames.update(chain, &q)?;
            lambda *= 4.0;
            if lambda > 1e6 {
                break;
            }
        }
    }
    let position_residual = err.fixed_rows::<3>(0).norm();
    let orientation_residual = if options.position_only { 0.0 } else { err.fixed_rows::<3>(3).norm() };
    if done(&err) {
        Ok(IkSolution { q, position_residual, orientation_residual, iterations })
    } else {
        Err(KinematicsError::Unreachable { iterations, position_residual, orientation_residual, best_q: q })
    }
}

/// [`solve_ik`] from `start`, then, while it fails, from up to `restarts` further starts
/// drawn uniformly inside the joint limits ([-π, π] rad or [-1, 1] m for unlimited joints)
/// by a generator seeded with `seed` (so results repeat). Returns the first solution, or
/// the attempt with the smallest residual as [`KinematicsError::Unreachable`].
///
/// ```
/// use faultline_kinematics::{dh_chain, solve_ik_restarts, DhLink, IkOptions, Limits};
/// let mut chain = dh_chain("planar", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
/// for j in &mut chain.joints { j.limits = Some(Limits { lower: -2.0, upper: 2.0 }); }
/// let goal = nalgebra::Isometry3::translation(0.61, -1.92, 0.0);
/// let opts = IkOptions { position_only: true, ..IkOptions::default() };
/// let sol = solve_ik_restarts(&chain, &goal, &[0.0; 3], &opts, 50, 1).unwrap();
/// assert!(sol.position_residual < 1e-9);
/// ```
pub fn solve_ik_restarts(
    chain: &Chain,
    target: &Isometry3<f64>,
    start: &[f64],
    options: &IkOptions,
    restarts: usize,
    seed: u64,
) -> Result<IkSolution> {
    let mut best = match solve_ik(chain, target, start, options) {
        Ok(sol) => return Ok(sol),
        Err(e @ KinematicsError::Unreachable { .. }) => e,
        Err(e) => return Err(e),
    };
    let mut rng = SeededRng::splitmix(seed ^ GOLDEN);
    let score = |e: &KinematicsError| match e {
        KinematicsError::Unreachable { position_residual, orientation_residual, .. } => {
            position_residual + orientation_residual
        }
        _ => f64::INFINITY,
    };
    for _ in 0..restarts {
        let q: Vec<f64> = chain
            .joints
            .iter()
            .map(|j| {
                let (lo, hi) = match (j.limits, j.kind) {
                    (Some(l), _) => (l.lower, l.upper),
                    (None, crate::chain::JointKind::Revolute) => {
                        (-std::f64::consts::PI, std::f64::consts::PI)
                    }
                    (None, crate::chain::JointKind::Prismatic) => (-1.0, 1.0),
                };
                lo + rng.uniform() * (hi - lo)
            })
            .collect();
        match solve_ik(chain, target, &q, options) {
            Ok(sol) => return Ok(sol),
            Err(e @ KinematicsError::Unreachable { .. }) => {
                if score(&e) < score(&best) {
                    best = e;
                }
            }
            Err(e) => return Err(e),
        }
    }
    Err(best)
}
