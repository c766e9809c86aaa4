//! The timed cases of `faultline bench` — forward kinematics, δ̂ values and gradients, the
//! finite-difference baseline, a free-swinging control tick and a gradient-projection step —
//! and how one case runs on one robot.

use std::hint::black_box;

use faultline_composite::{JointErrors, LinkMoments, LocalChain};
use faultline_failures::{Calibration, FailureModel, FailureScratch};
use faultline_kinematics::{Chain, Frames};
use faultline_measures::{
    multi_object_gradients, multi_object_measures, multi_object_measures_from_q, EuclideanDistance,
    MeasureScratch, Measures, PathLength, Phi, PhiKind,
};
use faultline_moments::Moments;
use faultline_redundancy::{
    gradient_projection_rate, CostMeasure, FailureCost, GpOptions, GpScratch, Task, TaskKind,
};
use nalgebra::{Matrix6xX, Point3, Vector6};

use super::super::common::CliResult;
use super::robots::BenchRobot;
use super::timing::{self, Plan, Timing};

/// The cases, in output order.
pub const CASES: [&str; 8] = [
    "fk",
    "fk_jacobian",
    "delta_values",
    "delta_values_at",
    "delta_gradients",
    "delta_gradients_fd",
    "free_swinging_tick",
    "gp_step",
];

/// The calibration bound of the δ̂ cases, rad (or m) on every joint.
pub const CALIBRATION_BOUND: f64 = 0.1;

/// Errors of `faultline bench` beyond the library's own.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BenchError {
    /// A case failed on a robot (the library's error is the source).
    #[error("bench {case} on {robot}: {source}")]
    Case {
        /// The case.
        case: &'static str,
        /// The robot.
        robot: String,
        /// What the library said.
        source: Box<dyn std::error::Error>,
    },
}

/// Scratch of [`fd_gradients`]: the perturbed q, frames and two value passes.
#[derive(Debug, Clone)]
pub struct FdScratch {
    q: Vec<f64>,
    frames: Frames,
    ws: MeasureScratch,
    plus: Measures,
    minus: Measures,
}

impl FdScratch {
    /// Buffers for `chain`.
    pub fn new(chain: &Chain) -> Self {
        let n = chain.dof();
        FdScratch {
            q: vec![0.0; n],
            frames: Frames::new(chain),
            ws: MeasureScratch::new(n),
            plus: Measures::new(n),
            minus: Measures::new(n),
        }
    }
}

/// ∂δ̂_i/∂q_j for all i, j by central differences of FK + δ̂ values (2n evaluations, step
/// h_j = ε^{1/3}·max(1, |q_j|)) into row-major n × n `gradient` (per rad or m): the
/// baseline the analytic O(n²) gradients replace. `errors` is held fixed (a calibration
/// failure's q̃ does not depend on q).
pub fn fd_gradients(
    chain: &Chain,
    q: &[f64],
    moments: &[Moments],
    phi: &dyn Phi,
    errors: &JointErrors,
    s: &mut FdScratch,
    gradient: &mut [f64],
) -> CliResult<()> {
    let n = chain.dof();
    // the errors are held fixed: φ's values are kept between the 2n passes (and calls)
    s.ws.memoize(phi);
    s.q.copy_from_slice(q);
    for j in 0..n {
        let h = f64::EPSILON.cbrt() * q[j].abs().max(1.0);
        s.q[j] = q[j] + h;
        s.frames.update(chain, &s.q)?;
        multi_object_measures(&s.frames, moments, phi, errors, &mut s.ws, &mut s.plus)?;
        s.q[j] = q[j] - h;
        s.frames.update(chain, &s.q)?;
        multi_object_measures(&s.frames, moments, phi, errors, &mut s.ws, &mut s.minus)?;
        s.q[j] = q[j];
        for i in 0..n {
            gradient[i * n + j] = (s.plus.value[i] - s.minus.value[i]) / (2.0 * h);
        }
    }
    Ok(())
}

/// The calibration failure of the δ̂ cases: q̃_i = [`CALIBRATION_BOUND`], ∇q̃ = 0.
pub fn calibration_errors(chain: &Chain, frames: &Frames) -> CliResult<JointErrors> {
    let n = chain.dof();
    let model = Calibration::uniform(n, CALIBRATION_BOUND)?;
    let mut errors = JointErrors::zeros(n);
    model.evaluate(frames, &mut FailureScratch::new(n), &mut errors)?;
    Ok(errors)
}

/// The analytic ∇δ̂ (calibration errors, Euclidean φ) at the robot's q, row-major n × n.
pub fn analytic_gradients(r: &BenchRobot) -> CliResult<Vec<f64>> {
    let n = r.chain.dof();
    let frames = Frames::at(&r.chain, &r.q)?;
    let errors = calibration_errors(&r.chain, &frames)?;
    let mut out = Measures::new(n);
    let mut ws = MeasureScratch::new(n);
    multi_object_gradients(&frames, &r.moments, &EuclideanDistance, &errors, &mut ws, &mut out)?;
    Ok(out.gradient)
}

/// max |fd − analytic| / max |analytic| over all entries; the absolute difference when
/// the analytic gradient is zero.
pub fn relative_difference(fd: &[f64], analytic: &[f64]) -> f64 {
    let scale = analytic.iter().fold(0.0f64, |m, g| m.max(g.abs()));
    let worst = fd.iter().zip(analytic).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    if scale > 0.0 {
        worst / scale
    } else {
        worst
    }
}

/// What happened to one case on one robot.
pub enum Outcome {
    /// Timed; for `delta_gradients_fd`, with the relative difference of its last output
    /// from the analytic gradients.
    Timed(Timing, Option<f64>),
    Skipped(String),
}

/// Times one case on one robot.
pub fn run_case(case: &'static str, r: &BenchRobot, plan: &Plan) -> CliResult<Outcome> {
    let chain = &r.chain;
    let q = r.q.as_slice();
    let n = chain.dof();
    let moments = r.moments.as_slice();
    // checked once, as a control loop that keeps its robot's moments does
    let links = LinkMoments::new(r.moments.clone())?;
    let mut frames = Frames::at(chain, q)?;
    let errors = calibration_errors(chain, &frames)?;
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let phi = &EuclideanDistance;
    // a calibration model's bounds do not change: the φ memo (opt-in) keeps φ(q̃) between
    // calls, as a control loop with such a model would ask it to
    ws.memoize(phi);
    let timing = match case {
        "fk" => timing::time(plan, || {
            frames.update(chain, black_box(q))?;
            black_box(&frames.tool_pose());
            Ok(())
        })?,
        "fk_jacobian" => {
            let mut jac = Matrix6xX::zeros(n);
            timing::time(plan, || {
                frames.update(chain, black_box(q))?;
                let tool = Point3::from(frames.tool_pose().translation.vector);
                frames.jacobian_into(n, &tool, &mut jac)?;
                black_box(&jac);
                Ok(())
            })?
        }
        "delta_values" => timing::time(plan, || {
            multi_object_measures(black_box(&frames), &links, phi, &errors, &mut ws, &mut out)?;
            black_box(&out.value);
            Ok(())
        })?,
        "delta_values_at" => {
            // the same values straight from q: no frames, the forward pass fused away
            let local = LocalChain::new(chain);
            timing::time(plan, || {
                multi_object_measures_from_q(&local, black_box(q), &links, phi, &errors, &mut ws, &mut out)?;
                black_box(&out.value);
                Ok(())
            })?
        }
        "delta_gradients" => timing::time(plan, || {
            multi_object_gradients(black_box(&frames), &links, phi, &errors, &mut ws, &mut out)?;
            black_box(&out.gradient);
            Ok(())
        })?,
        "delta_gradients_fd" => {
            let mut scratch = FdScratch::new(chain);
            let mut gradient = vec![0.0; n * n];
            let t = timing::time(plan, || {
                fd_gradients(chain, black_box(q), moments, phi, &errors, &mut scratch, &mut gradient)?;
                black_box(&gradient);
                Ok(())
            })?;
            // What was timed computes the analytic case's numbers (on its own last output).
            let agreement = relative_difference(&gradient, &analytic_gradients(r)?);
            return Ok(Outcome::Timed(t, Some(agreement)));
        }
        "free_swinging_tick" => {
            let model = match &r.free_swinging {
                Ok(m) => m,
                Err(reason) => return Ok(Outcome::Skipped(reason.clone())),
            };
            let mut fws = model.new_scratch();
            let mut swing = JointErrors::zeros(n);
            timing::time(plan, || {
                frames.update(chain, black_box(q))?;
                model.evaluate(&frames, &mut fws, &mut swing)?;
                multi_object_gradients(&frames, &links, &PathLength, &swing, &mut ws, &mut out)?;
                black_box(&out.gradient);
                Ok(())
            })?
        }
        "gp_step" => {
            let model = match &r.free_swinging {
                Ok(m) => m.clone(),
                Err(reason) => return Ok(Outcome::Skipped(reason.clone())),
            };
            if n <= TaskKind::Pose.rows() {
                return Ok(Outcome::Skipped(format!(
                    "n = {n} ≤ 6: the 6-D pose task leaves no redundancy to project into"
                )));
            }
            let cost = FailureCost::sum(
                Box::new(model),
                PhiKind::PathLength,
                moments.to_vec(),
                CostMeasure::AllLinks,
            )?;
            let task = Task::at(TaskKind::Pose, chain, q)?;
            let mut gws = GpScratch::new(chain);
            let mut rate = vec![0.0; n];
            let xdot = Vector6::new(0.01, 0.0, 0.0, 0.0, 0.0, 0.0);
            let options = GpOptions::default();
            timing::time(plan, || {
                let f = gradient_projection_rate(
                    chain,
                    &task,
                    &cost,
                    black_box(q),
                    &xdot,
                    1.0,
                    &options,
                    &mut gws,
                    &mut rate,
                )?;
                black_box((f, &rate));
                Ok(())
            })?
        }
        _ => unreachable!("no case {case}"),
    };
    Ok(Outcome::Timed(timing, None))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`relative_difference`] of a fresh [`fd_gradients`] against [`analytic_gradients`]
    /// at the robot's q (what the timed `delta_gradients_fd` case checks on its own output).
    fn fd_agreement(r: &BenchRobot) -> CliResult<f64> {
        let n = r.chain.dof();
        let frames = Frames::at(&r.chain, &r.q)?;
        let errors = calibration_errors(&r.chain, &frames)?;
        let mut fd = vec![0.0; n * n];
        let mut scratch = FdScratch::new(&r.chain);
        fd_gradients(&r.chain, &r.q, &r.moments, &EuclideanDistance, &errors, &mut scratch, &mut fd)?;
        Ok(relative_difference(&fd, &analytic_gradients(r)?))
    }

    #[test]
    fn the_baseline_computes_the_analytic_gradients_on_the_panda() {
        let (robots, missing) = super::super::robots::built_in().unwrap();
        assert!(missing.is_empty(), "{missing:?}");
        let panda = robots.iter().find(|r| r.name == "panda").unwrap();
        assert_eq!(panda.chain.dof(), 7);
        let e = fd_agreement(panda).unwrap();
        assert!(e < 1e-6, "finite differences disagree with the analytic ∇δ̂ by {e:e} relative");
        // and they do measure something: the gradients are not all zero
        let frames = Frames::at(&panda.chain, &panda.q).unwrap();
        let errors = calibration_errors(&panda.chain, &frames).unwrap();
        let mut out = Measures::new(7);
        multi_object_gradients(
            &frames,
            &panda.moments,
            &EuclideanDistance,
            &errors,
            &mut MeasureScratch::new(7),
            &mut out,
        )
        .unwrap();
        assert!(out.gradient.iter().any(|g| g.abs() > 1e-6));
    }

    #[test]
    fn the_random_chains_are_deterministic_and_inside_their_limits() {
        let a = super::super::robots::random(12).unwrap();
        let b = super::super::robots::random(12).unwrap();
        assert_eq!(a.q, b.q);
        assert_eq!(a.chain, b.chain);
        assert!(a.chain.within_limits(&a.q));
        assert!(a.free_swinging.is_ok());
        assert!(fd_agreement(&a).unwrap() < 1e-6);
    }
}
