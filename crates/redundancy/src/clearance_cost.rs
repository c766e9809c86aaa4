//! The clearance criterion: the worst joint's clearance along its failure motion against a
//! scene (faultline-clearance), as a cost to minimise: f(q) = −min_i c_i(q), m, with c_i the
//! smallest distance along joint i's motion q_i + t·q̃_i(q) (a calibration bound both ways),
//! or, when it touches, −(1 − t_c) ∈ [−1, 0) with t_c the first contact's fraction — so any
//! contact ranks below any clearance. The best configuration is the one with the most room.
//!
//! f is not smooth (a min over joints, pairs and t; contacts switch). The self-motion's
//! global search needs only values; for gradient projection, [`ClearanceCost::smoothed`]
//! replaces the min over joints by the soft-min −τ log Σ_i exp(−c_i/τ) (within τ log n of
//! it) and the gradient is the central difference of that value (step 1e-6 rad or m).

use std::sync::Mutex;

use faultline_clearance::{ClearanceModel, ClearanceScratch, JointClearance};
use faultline_composite::JointErrors;
use faultline_failures::{FailureModel, FailureScratch};
use faultline_kinematics::{Chain, Frames};

use crate::criterion::Criterion;

/// Working memory of one evaluation.
#[derive(Debug)]
struct Work {
    failure: FailureScratch,
    errors: JointErrors,
    clearance: ClearanceScratch,
    frames: Frames,
    q: Vec<f64>,
}

/// The worst joint's clearance as a criterion (see the module docs).
#[derive(Debug)]
pub struct ClearanceCost {
    chain: Chain,
    failure: Box<dyn FailureModel>,
    model: ClearanceModel,
    both_ways: bool,
    smoothing: f64,
    work: Mutex<Work>,
}

impl ClearanceCost {
    /// The criterion of `chain` under `failure` in the scene of `model`; `both_ways` takes
    /// each q̃_i as a bound in both directions (a calibration model).
    pub fn new(
        chain: Chain,
        failure: Box<dyn FailureModel>,
        model: ClearanceModel,
        both_ways: bool,
    ) -> ClearanceCost {
        let n = chain.dof();
        let work = Work {
            failure: failure.new_scratch(),
            errors: JointErrors::zeros(n),
            clearance: ClearanceScratch::new(&model),
            frames: Frames::new(&chain),
            q: vec![0.0; n],
        };
        ClearanceCost { chain, failure, model, both_ways, smoothing: 0.0, work: Mutex::new(work) }
    }

    /// The same criterion with the min over joints replaced by a soft-min of width `tau` (m).
    pub fn smoothed(mut self, tau: f64) -> ClearanceCost {
        self.smoothing = tau.max(0.0);
        self
    }

    /// The clearance model (link and obstacle names).
    pub fn model(&self) -> &ClearanceModel {
        &self.model
    }

    /// Every joint's clearance at `frames`.
    pub fn joint_clearances(&self, frames: &Frames) -> faultline_clearance::Result<Vec<JointClearance>> {
        let mut guard = self.work.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let w = &mut *guard;
        self.clearances_into(frames, w)
    }

    fn clearances_into(
        &self,
        frames: &Frames,
        w: &mut Work,
    ) -> faultline_clearance::Result<Vec<JointClearance>> {
        if self.failure.evaluate(frames, &mut w.failure, &mut w.errors).is_err() {
            return Err(faultline_clearance::ClearanceError::WrongLength {
                what: "frames",
                expected: self.chain.dof(),
                got: frames.dof(),
            });
        }
        self.model.clearances(frames, &w.errors.value, self.both_ways, &mut w.clearance)
    }

    /// The worst joint's clearance, m (negative on contact, see the module docs), soft when smoothed.
    fn worst(&self, frames: &Frames, w: &mut Work) -> f64 {
        let Ok(all) = self.clearances_into(frames, w) else { return f64::NAN };
        let c: Vec<f64> = all.iter().map(JointClearance::severity).filter(|c| c.is_finite()).collect();
        let hard = c.iter().copied().fold(f64::INFINITY, f64::min);
        if self.smoothing <= 0.0 || !hard.is_finite() {
            return if hard.is_finite() { hard } else { 0.0 };
        }
        let tau = self.smoothing;
        hard - tau * c.iter().map(|x| (-(x - hard) / tau).exp()).sum::<f64>().ln()
    }
}

impl Criterion for ClearanceCost {
    fn name(&self) -> &str {
        "clearance"
    }

    fn value(&self, frames: &Frames, _q: &[f64]) -> f64 {
        let mut guard = self.work.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        -self.worst(frames, &mut guard)
    }

    fn gradient(&self, frames: &Frames, q: &[f64], grad: &mut [f64]) -> f64 {
        let mut guard = self.work.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let w = &mut *guard;
        let f = -self.worst(frames, w);
        let h = 1e-6 * q.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        w.q.copy_from_slice(q);
        for i in 0..q.len() {
            let mut side = [0.0; 2];
            for (k, s) in [h, -h].into_iter().enumerate() {
                w.q[i] = q[i] + s;
                let mut frames = std::mem::replace(&mut w.frames, Frames::new(&self.chain));
                side[k] =
                    if frames.update(&self.chain, &w.q).is_ok() { -self.worst(&frames, w) } else { f64::NAN };
                w.frames = frames;
            }
            w.q[i] = q[i];
            grad[i] = (side[0] - side[1]) / (2.0 * h);
        }
        f
    }
}
