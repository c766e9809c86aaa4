//! The measures' reusable scratch memory ([`MeasureScratch`], Pinocchio's `Data`) and their
//! output ([`Measures`]): made once per chain, refilled in place, nothing allocated per call.

use faultline_composite::check::{self, Input};
use faultline_composite::{AxialMoments, JointErrors, Outboard};

use crate::error::Result;
use crate::layout::JointTerms;
use crate::phi::Phi;
use crate::phi_memo::{PhiValues, Remembered};

/// Reusable scratch memory for the measures of one chain: nothing allocates per call.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasureScratch {
    /// The outboard quantities of the last gradient call, `outboard[i-1]` for joint i
    /// (world axes); a one-thread call on an all-revolute chain leaves it as it was (its
    /// rows read each joint's set straight from the pass), as do the values alone.
    pub(crate) outboard: Vec<Outboard>,
    /// Per joint j, what every gradient row i < j reads of it (see `gradients_from_outboard`).
    pub(crate) terms: JointTerms,
    /// U_i and ẑ_i·I*_i ẑ_i of the last values-only call, joint i's at `[i-1]`.
    pub(crate) axial: Vec<AxialMoments>,
    /// φ(q̃_i) and φ′(q̃_i) of the last call, joint i's at `[i-1]`.
    pub(crate) phi: PhiValues,
}

impl MeasureScratch {
    /// Scratch memory for an n-joint chain.
    ///
    /// ```
    /// let ws = faultline_measures::MeasureScratch::new(7);
    /// assert!(ws.check(7).is_ok() && ws.check(6).is_err());
    /// ```
    pub fn new(n: usize) -> Self {
        MeasureScratch {
            outboard: vec![Outboard::ZERO; n],
            terms: JointTerms::new(n),
            axial: vec![AxialMoments::ZERO; n],
            phi: PhiValues::new(n),
        }
    }

    /// Checks that this scratch was made for an n-joint chain (Pinocchio's
    /// `checkData`): every measure calls it at the door.
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::Scratch, n, self.terms.n())?;
        check::length(Input::Scratch, n, self.axial.len())?;
        check::length(Input::Scratch, n, self.phi.value.len())?;
        check::length(Input::Scratch, n, self.phi.derivative.len())?;
        check::length(Input::Scratch, n, self.phi.input.len())?;
        check::length(Input::Scratch, n, self.phi.seen.len())?;
        Ok(check::length(Input::Scratch, n, self.outboard.len())?)
    }

    /// The checks at the door of every all-joint measure: this scratch, the errors' values
    /// and the output made for an n-joint chain (∇q̃'s n² entries are not scanned here: a
    /// non-finite one makes its output row non-finite, which the row check catches).
    pub(crate) fn check_call(&self, n: usize, errors: &JointErrors, out: &Measures) -> Result<()> {
        errors.check_values(n)?;
        self.check(n)?;
        out.check(n)
    }

    /// Opt-in memo: from now on, a call with this very `phi` (the same object: its type and
    /// address) whose joint errors have the same bits as the last call's reuses the φ(q̃_i)
    /// and φ′(q̃_i) it computed then — a calibration model's constant bounds then cost no trigonometry after
    /// the first call. Only for a φ whose numbers are a function of q̃ alone (the built-in
    /// ones are: [`PhiKind::phi`](crate::PhiKind::phi)); any other φ passed is evaluated on
    /// every call as before. Replaces a φ remembered earlier; asking again for the φ already
    /// remembered keeps what is held.
    ///
    /// ```
    /// use faultline_measures::{PhiKind, MeasureScratch};
    /// let mut ws = MeasureScratch::new(7);
    /// ws.memoize(PhiKind::Euclidean.phi());
    /// ```
    pub fn memoize(&mut self, phi: &dyn Phi) {
        let id = Some(Remembered::of(phi));
        if self.phi.remembered != id {
            self.phi.remembered = id;
            self.phi.held = None;
        }
    }

    /// The joint count from which the gradient rows run in parallel on rayon's threads
    /// (feature `parallel`): below it two threads gain nothing on the rows' work
    /// (chosen with `benches/peers`' `parallel-rows`, docs/performance.md).
    pub const PARALLEL_FROM: usize = 200;

    /// Threads the gradient rows of a chain of [`MeasureScratch::PARALLEL_FROM`] joints or more
    /// run on: rayon's global pool (`RAYON_NUM_THREADS`, else one per core), 1 without the
    /// feature `parallel`.
    pub fn gradient_threads() -> usize {
        #[cfg(feature = "parallel")]
        {
            rayon::current_num_threads()
        }
        #[cfg(not(feature = "parallel"))]
        {
            1
        }
    }
}

/// The measures of every joint: `value[i-1]` = δ̂_i (or o_i) for joint i, and row-major
/// n × n `gradient[(i-1)*n + (j-1)]` = ∂δ̂_i/∂q_j (per rad or per m of q_j).
#[derive(Debug, Clone, PartialEq)]
pub struct Measures {
    /// One value per joint, in ρ-units × m² (m² for ρ = 1 m⁻³ on solids: ∫ρ dV is then a number).
    pub value: Vec<f64>,
    /// The gradients, row i-1 for joint i.
    pub gradient: Vec<f64>,
}

impl Measures {
    /// Zeroed output for n joints.
    pub fn new(n: usize) -> Self {
        Measures { value: vec![0.0; n], gradient: vec![0.0; n * n] }
    }
    /// ∇ of the measure of the joint at `index` (0..n, joint index+1): n values,
    /// ∂/∂q_j at `[j-1]`. Panics if `index` ≥ n, like slice indexing.
    pub fn gradient_row(&self, index: usize) -> &[f64] {
        let n = self.value.len();
        &self.gradient[index * n..(index + 1) * n]
    }

    /// Checks that this output was made for an n-joint chain.
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::MeasureValues, n, self.value.len())?;
        Ok(check::length(Input::MeasureGradients, n * n, self.gradient.len())?)
    }
}
