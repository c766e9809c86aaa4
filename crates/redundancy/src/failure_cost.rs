//! The failure costs as criteria: f(q) = Σ_i w_i m_i(q), with m_i the multi-object
//! measure δ̂_i (paper (22), every link's object) or the single-object measure o_i(Ω_K)
//! ((7), one object on link K), under any failure model's q̃(q) and any φ — Sec. V's
//! f = Σ δ̂_i, Sec. VI's o_i, one δ̂_I alone.
//!
//! The value is O(n) (one outboard pass), the gradient O(n²) with the failure model's
//! ∇q̃ included (free-swinging's q̃ depends on q), both from the measures crate's
//! analytic formulas (32)-(36); the Hessian is the trait's default, central differences
//! of that analytic gradient. Scratch memory is kept inside, so an evaluation does not
//! allocate.

use std::cell::RefCell;

use faultline_composite::{JointErrors, LinkMoments};
use faultline_failures::{FailureModel, FailureScratch};
use faultline_kinematics::Frames;
use faultline_measures::{
    multi_object_gradients, multi_object_measures, weighted_cost, MeasureScratch, Measures, Object, PhiKind,
};
use faultline_moments::Moments;

use crate::criterion::Criterion;
use crate::error::{RedundancyError, Result};

/// Which measure the cost sums over the joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CostMeasure {
    /// δ̂_i: every link's object (the moments given for links 1..n).
    AllLinks,
    /// o_i(Ω_K): only the object of link `link` (1..=n).
    Object {
        /// The link K.
        link: usize,
    },
}

/// f(q) = Σ_i w_i m_i(q) for a failure model, φ, link objects and per-joint weights
/// (dimensionless; `weights[i-1]` for joint i), in the measures' unit (ρ-units × m²).
pub struct FailureCost {
    name: String,
    model: Box<dyn FailureModel>,
    phi: PhiKind,
    /// Checked once here, not on every evaluation.
    moments: LinkMoments,
    measure: CostMeasure,
    weights: Vec<f64>,
    scratch: RefCell<Scratch>,
}

/// What one evaluation needs, refilled in place.
struct Scratch {
    failure: FailureScratch,
    errors: JointErrors,
    measures: MeasureScratch,
    out: Measures,
    /// The last evaluation's error, if any (the trait's methods return NaN then).
    error: Option<String>,
}

impl std::fmt::Debug for FailureCost {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FailureCost")
            .field("name", &self.name)
            .field("model", &self.model.name())
            .field("phi", &self.phi)
            .field("measure", &self.measure)
            .field("weights", &self.weights)
            .finish_non_exhaustive()
    }
}

impl FailureCost {
    /// The cost Σ_i w_i m_i for an n-joint chain: `moments` has n + 1 entries (link k's
    /// at `[k]` in link frame k, the base's at `[0]`), `weights` n finite entries not all
    /// zero. The model's n must match.
    ///
    /// ```
    /// use faultline_failures::Calibration;
    /// use faultline_kinematics::{dh_chain, DhLink, Frames};
    /// use faultline_measures::PhiKind;
    /// use faultline_moments::Moments;
    /// use faultline_redundancy::{CostMeasure, Criterion, FailureCost};
    /// use nalgebra::{Matrix3, Vector3};
    /// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    /// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
    /// let cost = FailureCost::new(
    ///     Box::new(Calibration::uniform(2, 1.0).unwrap()),
    ///     PhiKind::PathLength,
    ///     vec![Moments::default(), bob, bob],
    ///     CostMeasure::AllLinks,
    ///     vec![1.0, 1.0],
    /// )
    /// .unwrap();
    /// let q = [0.0, 0.0];
    /// // δ̂_1 = 1² + 2², δ̂_2 = 1²: the bobs sit at the link ends, 1 m apart
    /// assert!((cost.value(&Frames::at(&chain, &q).unwrap(), &q) - 6.0).abs() < 1e-12);
    /// ```
    pub fn new(
        model: Box<dyn FailureModel>,
        phi: PhiKind,
        moments: Vec<Moments>,
        measure: CostMeasure,
        weights: Vec<f64>,
    ) -> Result<Self> {
        let n = model.dof();
        if weights.len() != n {
            return Err(RedundancyError::WrongLength {
                what: "cost weights",
                expected: n,
                got: weights.len(),
            });
        }
        if moments.len() != n + 1 {
            return Err(RedundancyError::WrongLength {
                what: "link moments",
                expected: n + 1,
                got: moments.len(),
            });
        }
        if let Some(i) = weights.iter().position(|w| !w.is_finite()) {
            return Err(RedundancyError::NonFinite { what: "cost weights", index: i + 1, value: weights[i] });
        }
        if weights.iter().all(|w| *w == 0.0) {
            return Err(RedundancyError::ConstantCriterion {
                name: "failure cost".into(),
                reason: "every weight is zero".into(),
            });
        }
        if let CostMeasure::Object { link } = measure {
            if link == 0 || link > n {
                return Err(RedundancyError::ConstantCriterion {
                    name: "failure cost".into(),
                    reason: format!("link {link} is not one of the moved links 1..={n}"),
                });
            }
        }
        let what = match measure {
            CostMeasure::AllLinks => "δ̂".to_string(),
            CostMeasure::Object { link } => format!("o(Ω_{link})"),
        };
        let name = format!("Σ w·{what} ({}, {})", model.name(), phi.as_str());
        let moments = LinkMoments::new(moments)?;
        let mut measures = MeasureScratch::new(n);
        // the distance φ's trigonometry is kept while the errors do not change (a calibration
        // model's constant bounds); path length's q̃² costs less than the memo's comparison
        if phi == PhiKind::Euclidean {
            measures.memoize(phi.phi());
        }
        let scratch = Scratch {
            failure: model.new_scratch(),
            errors: JointErrors::zeros(n),
            measures,
            out: Measures::new(n),
            error: None,
        };
        Ok(FailureCost { name, model, phi, moments, measure, weights, scratch: RefCell::new(scratch) })
    }

    /// Σ_i δ̂_i (or Σ_i o_i(Ω_K)) with every weight 1: Sec. V's f.
    pub fn sum(
        model: Box<dyn FailureModel>,
        phi: PhiKind,
        moments: Vec<Moments>,
        measure: CostMeasure,
    ) -> Result<Self> {
        let n = model.dof();
        FailureCost::new(model, phi, moments, measure, vec![1.0; n])
    }

    /// The measure of the joint at `index` (0..n, joint index+1) alone: δ̂_I or o_I(Ω_K).
    pub fn single(
        model: Box<dyn FailureModel>,
        phi: PhiKind,
        moments: Vec<Moments>,
        measure: CostMeasure,
        index: usize,
    ) -> Result<Self> {
        let n = model.dof();
        faultline_composite::check::joint_index(index, n)?;
        let mut weights = vec![0.0; n];
        weights[index] = 1.0;
        FailureCost::new(model, phi, moments, measure, weights)
    }

    /// The weights, `[i-1]` for joint i.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Each joint's measure m_i at `frames` (δ̂_i or o_i(Ω_K)), `[i-1]` for joint i, with
    /// each joint's failure status name; a typed error if the failure model or the
    /// measures refuse the configuration.
    pub fn measures(&self, frames: &Frames) -> Result<(Vec<f64>, Vec<&'static str>)> {
        self.evaluate(frames, false)?;
        let s = self.scratch.borrow();
        Ok((s.out.value.clone(), s.failure.status.iter().map(|st| st.as_str()).collect()))
    }

    /// f at `frames`, or the failure model's / measures' error as a typed error (the
    /// trait's [`Criterion::value`] returns NaN instead).
    pub fn checked_value(&self, frames: &Frames) -> Result<f64> {
        self.evaluate(frames, false)?;
        let s = self.scratch.borrow();
        Ok(self.weights.iter().zip(&s.out.value).map(|(w, m)| w * m).sum())
    }

    /// The last evaluation's error message, if the last evaluation failed.
    pub fn last_error(&self) -> Option<String> {
        self.scratch.borrow().error.clone()
    }

    fn evaluate(&self, frames: &Frames, with_gradients: bool) -> Result<()> {
        let mut guard = self.scratch.borrow_mut();
        let s = &mut *guard;
        let result: Result<()> = (|| {
            self.model.evaluate(frames, &mut s.failure, &mut s.errors)?;
            let (phi, errors, ws, out) = (self.phi.phi(), &s.errors, &mut s.measures, &mut s.out);
            match (self.measure, with_gradients) {
                (CostMeasure::AllLinks, false) => {
                    multi_object_measures(frames, &self.moments, phi, errors, ws, out)?
                }
                (CostMeasure::AllLinks, true) => {
                    multi_object_gradients(frames, &self.moments, phi, errors, ws, out)?
                }
                (CostMeasure::Object { link }, with_gradients) => {
                    let object = Object { link, moments: &self.moments[link] };
                    if with_gradients {
                        multi_object_gradients(frames, &object, phi, errors, ws, out)?
                    } else {
                        multi_object_measures(frames, &object, phi, errors, ws, out)?
                    }
                }
            }
            Ok(())
        })();
        s.error = result.as_ref().err().map(ToString::to_string);
        result
    }
}

impl Criterion for FailureCost {
    fn name(&self) -> &str {
        &self.name
    }

    /// f(q) (NaN, with [`FailureCost::last_error`] set, if the model or measures refuse).
    fn value(&self, frames: &Frames, _q: &[f64]) -> f64 {
        self.checked_value(frames).unwrap_or(f64::NAN)
    }

    /// f(q) and ∇f = Σ_i w_i ∇m_i into `grad` (NaN on a refused configuration).
    fn gradient(&self, frames: &Frames, _q: &[f64], grad: &mut [f64]) -> f64 {
        if self.evaluate(frames, true).is_err() {
            grad.fill(f64::NAN);
            return f64::NAN;
        }
        let s = self.scratch.borrow();
        match weighted_cost(&self.weights, &s.out, grad) {
            Ok(f) => f,
            Err(_) => {
                grad.fill(f64::NAN);
                f64::NAN
            }
        }
    }
}
