//! The gradient rows of settled revolute joints: each entry one dot product of a per-row
//! vector with joint j's part ([`turns_g`] before the joint, [`moves_h`] after it), either
//! per entry or, on long chains, from columns computed once for all rows.

use faultline_composite::{JointErrors, OutboardMass};
use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Frames, JointKind};
use nalgebra::Vector3;

use super::model::FreeSwinging;
use super::scratch::{FreeSwingingScratch, SettledColumns};
use super::swing::JointInputs;
use crate::error::Result;
use crate::status::Status;

impl FreeSwinging {
    /// The per-row vectors of a settled row i (0-based), world frame, with (s, k) at unit
    /// gravity: entry j < i is (g × ẑ_j)·`before`, entry j > i is (how joint j moves h*_i)·`after`.
    ///
    /// q̃_i = atan2(s, k), so ∂q̃_i = (k ∂s − s ∂k)/(s² + k²). A joint j < i turns g by
    /// dg = g × z_j (in joint i's view): ∂s = z·(h × dg) = dg·(z × h), ∂k = dg·h_⊥; a joint
    /// j > i moves h by dh: ∂s = z·(dh × g) = dh·(g × z), ∂k = dh·g_⊥. Either way the entry
    /// is one dot product with a per-row vector.
    #[inline(always)]
    fn settled_row_vectors(
        &self,
        frames: &Frames,
        outboard: &[OutboardMass],
        i: usize,
        (s, k): (f64, f64),
    ) -> (Vector3<f64>, Vector3<f64>) {
        let g = self.gravity_unit;
        let z: Vector3<f64> = frames.axes()[i].direction.into_inner();
        let h = outboard[i].first_moment;
        let inv_r2 = 1.0 / (s * s + k * k);
        let before = (z.cross(&h) * k - (h - z * h.dot(&z)) * s) * inv_r2;
        let after = (g.cross(&z) * k - (g - z * g.dot(&z)) * s) * inv_r2;
        (before, after)
    }

    /// Row i (0-based) of the gradient for a settled revolute joint; (s, k) with unit
    /// gravity, as the row (homogeneous of degree 0 in g) also uses. Inlined into the
    /// joints' loop, so that it is compiled for its vector instructions.
    #[inline(always)]
    pub(super) fn settled_row(
        &self,
        frames: &Frames,
        outboard: &[OutboardMass],
        i: usize,
        (s, k): (f64, f64),
        row: &mut [f64],
    ) {
        let g = self.gravity_unit;
        let (before, after) = self.settled_row_vectors(frames, outboard, i, (s, k));
        let joints = frames.axes().iter().zip(frames.kinds()).zip(outboard);
        for (j, (d, ((axis, kind), ob))) in row.iter_mut().zip(joints).enumerate() {
            let zj: Vector3<f64> = axis.direction.into_inner();
            *d = if j < i {
                dot(&turns_g(&g, &zj, *kind), &before)
            } else if j == i {
                -1.0
            } else {
                dot(&moves_h(&zj, *kind, ob), &after)
            };
        }
    }

    /// [`FreeSwinging::settled_row`] from every joint's [`turns_g`] and [`moves_h`], computed once
    /// for all rows into `columns`: the same numbers, bit for bit, each entry one dot product
    /// over contiguous columns (two joints per SSE2 instruction, four with AVX2: compiled for
    /// the CPU's widest vector instructions).
    #[inline(never)]
    fn settled_row_from(
        &self,
        frames: &Frames,
        outboard: &[OutboardMass],
        columns: &SettledColumns,
        i: usize,
        (s, k): (f64, f64),
        row: &mut [f64],
    ) {
        let (before, after) = self.settled_row_vectors(frames, outboard, i, (s, k));
        let [ux, uy, uz] = &columns.turns_g;
        let [vx, vy, vz] = &columns.moves_h;
        let n = row.len().min(ux.len());
        let (head, tail) = row[..n].split_at_mut(i.min(n));
        // compiled for the CPU's widest vector instructions
        vectorized(
            #[inline(always)]
            || {
                let columns = ux[..head.len()].iter().zip(&uy[..head.len()]).zip(&uz[..head.len()]);
                for (d, ((x, y), z)) in head.iter_mut().zip(columns) {
                    *d = dot(&Vector3::new(*x, *y, *z), &before);
                }
                if let Some((own, later)) = tail.split_first_mut() {
                    *own = -1.0;
                    let from = i + 1;
                    let columns = vx[from..n].iter().zip(&vy[from..n]).zip(&vz[from..n]);
                    for (d, ((x, y), z)) in later.iter_mut().zip(columns) {
                        *d = dot(&Vector3::new(*x, *y, *z), &after);
                    }
                }
            },
        )
    }
}

/// Joint j's part of the settled rows i > j (world frame, unit gravity `g`, axis direction
/// `z`): g × ẑ_j, how a revolute joint j turns g per rad (0 for a prismatic one).
#[inline(always)]
fn turns_g(g: &Vector3<f64>, z: &Vector3<f64>, kind: JointKind) -> Vector3<f64> {
    match kind {
        JointKind::Revolute => g.cross(z),
        JointKind::Prismatic => Vector3::zeros(),
    }
}

/// Joint j's part of the settled rows i < j (world frame, axis direction `z`, outboard set
/// `ob`): how joint j moves row i's outboard first moment, ẑ_j × h*_j per rad (revolute)
/// or U_j ẑ_j per m (prismatic).
#[inline(always)]
fn moves_h(z: &Vector3<f64>, kind: JointKind, ob: &OutboardMass) -> Vector3<f64> {
    match kind {
        JointKind::Revolute => z.cross(&ob.first_moment),
        JointKind::Prismatic => z * ob.mass,
    }
}

/// a · b summed x, y, z in order (one order for both row forms: they agree bit for bit).
#[inline(always)]
fn dot(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// The joint count from which [`crate::FailureModel::evaluate`] computes every joint's part
/// of the settled rows once ([`SettledColumns`]) rather than per entry. The columns cost an
/// extra pass over the joints and n entries of memory, and save a cross product per
/// gradient entry: on a short chain (the Panda's seven joints) the pass costs more than the
/// few rows save, on a long one the O(n²) saving dominates (docs/performance.md gives the
/// measurements).
const SETTLED_COLUMNS_FROM: usize = 12;

impl FreeSwinging {
    /// [`crate::FailureModel::evaluate`]'s loop over the joints, for a prepared workspace and
    /// checked lengths: each joint's q̃_i, status and gravity load, and its gradient row.
    #[inline(always)]
    pub(super) fn errors_and_rows(
        &self,
        frames: &Frames,
        status: &mut [Status],
        scratch: &mut FreeSwingingScratch,
        out: &mut JointErrors,
    ) -> Result<()> {
        let n = self.failed.len();
        // long chains: each joint's part of the settled rows once, for all rows
        let columns = n >= SETTLED_COLUMNS_FROM;
        if columns {
            let g = self.gravity_unit;
            let joints = frames.axes().iter().zip(frames.kinds()).zip(&scratch.outboard).enumerate();
            for (j, ((axis, kind), ob)) in joints {
                let z = axis.direction.into_inner();
                scratch.settled.set(j, turns_g(&g, &z, *kind), moves_h(&z, *kind, ob));
            }
        }
        // every per-joint input and output zipped (lengths checked above): no bounds checks
        let inputs = self.failed.iter().zip(&self.limits).zip(
            scratch.outboard.iter().zip(frames.axes().iter().zip(frames.q().iter().zip(frames.kinds()))),
        );
        let outputs = out
            .value
            .iter_mut()
            .zip(status.iter_mut().zip(scratch.gravity_load.iter_mut()))
            .zip(out.gradient.chunks_exact_mut(n.max(1)));
        for (i, (((&failed, &limits), (ob, (axis, (&q, &kind)))), ((value, (status, load)), row))) in
            inputs.zip(outputs).enumerate()
        {
            let swing = self.swing(&JointInputs::new(failed, limits, ob, axis, q, kind), i)?;
            *value = swing.value;
            *status = swing.status;
            *load = swing.load;
            if let Some(slope) = swing.stop_slope {
                row[i] = slope;
            } else if swing.status == Status::Settled {
                if columns {
                    self.settled_row_from(frames, &scratch.outboard, &scratch.settled, i, swing.sk, row);
                } else {
                    self.settled_row(frames, &scratch.outboard, i, swing.sk, row);
                }
            }
        }
        Ok(())
    }
}
