//! The free-swinging model's own scratch, kept in a [`FailureScratch`]'s model slot between
//! calls: the outboard sums of the last configuration, each joint's gravity load, and the
//! settled-row columns of long chains.

use faultline_composite::OutboardMass;
use nalgebra::Vector3;

use crate::scratch::{FailureScratch, ModelScratch};

/// Every joint's part of the settled rows (`turns_g`, `moves_h` in `rows`) at the last
/// evaluation of a chain long enough to use them (left as they were below that), as six columns (x, y,
/// z of each vector, joint j's at `[j]`).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct SettledColumns {
    pub(super) turns_g: [Vec<f64>; 3],
    pub(super) moves_h: [Vec<f64>; 3],
}

impl SettledColumns {
    /// Zeroed columns for n joints.
    pub(super) fn new(n: usize) -> SettledColumns {
        SettledColumns {
            turns_g: std::array::from_fn(|_| vec![0.0; n]),
            moves_h: std::array::from_fn(|_| vec![0.0; n]),
        }
    }

    /// Joint j's entries.
    pub(super) fn set(&mut self, j: usize, u: Vector3<f64>, v: Vector3<f64>) {
        for (col, x) in self.turns_g.iter_mut().zip([u.x, u.y, u.z]) {
            col[j] = x;
        }
        for (col, x) in self.moves_h.iter_mut().zip([v.x, v.y, v.z]) {
            col[j] = x;
        }
    }
}

/// The free-swinging model's scratch for one n-joint chain ([`crate::FailureModel::new_scratch`]
/// makes it; [`FailureScratch::model_scratch`] reads it after an evaluation).
#[derive(Debug, Clone, PartialEq)]
pub struct FreeSwingingScratch {
    /// Outboard mass, first moment and polar moment of the physical moments, `outboard[i-1]`
    /// about joint i's axis point (world axes; kg, kg·m, kg·m²), at the last configuration.
    pub outboard: Vec<OutboardMass>,
    /// The amplitude of gravity's drive on joint i — the largest gravity torque over a turn,
    /// U_i·|c_⊥|·|g_⊥| (N·m), for a revolute joint; the gravity force along the axis,
    /// U_i·|g·z| (N), for a prismatic one; 0 for a joint not failed or neutral. A small
    /// value beside [`crate::Status::Settled`] means near-neutral (large ∇q̃_i).
    pub gravity_load: Vec<f64>,
    /// What every settled row reads of each joint, on long chains.
    pub(super) settled: SettledColumns,
}

impl FreeSwingingScratch {
    /// Zeroed scratch for an n-joint chain.
    pub fn new(n: usize) -> Self {
        FreeSwingingScratch {
            outboard: vec![OutboardMass::ZERO; n],
            gravity_load: vec![0.0; n],
            settled: SettledColumns::new(n),
        }
    }

    /// The free-swinging scratch in `ws`, if a free-swinging model has evaluated with it.
    pub fn of(ws: &FailureScratch) -> Option<&Self> {
        ws.model_scratch::<Self>()
    }
}

impl ModelScratch for FreeSwingingScratch {
    fn dof(&self) -> usize {
        self.gravity_load.len()
    }
}
