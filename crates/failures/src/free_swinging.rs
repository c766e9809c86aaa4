//! Free-swinging failures (Sec. VI-B): the failed joint loses actuator torque, the links
//! outboard of it turn (or slide) rigidly under gravity with the healthy joints held, and
//! come to rest with their centre of mass at its lowest point — unless a joint stop comes
//! first.
//!
//! # The model
//!
//! For joint i with axis point p_i and unit axis z (world), let U_i, h*_i be the outboard
//! mass and first moment about p_i of links i..n (physical moments; from the layer below,
//! [`faultline_composite::outboard_mass_moments`]) and g the gravity vector (world, m/s²). The
//! outboard centre of mass is p_i + c with c = h*_i/U_i.
//!
//! - **Revolute i**: turning the outboard set by θ about z changes its potential energy by
//!   −U_i g·(R(z,θ)c − c), lowest when R c_⊥ points along g_⊥ (⊥: the component normal
//!   to z). The rest angle, the shorter way down from q_i, is
//!   `q̃ = atan2(z·(h* × g), h*_⊥·g_⊥)` in (−π, π] (exactly upside down gives +π).
//!   If q_i + q̃ lies beyond a limit, the joint stops there on the way: q̃ = limit − q_i.
//! - **Prismatic i**: the outboard set slides along z in the sense of g·z, to the stop on
//!   that side (q̃ = limit − q_i); no stop there is [`FailuresError::Unbounded`].
//!
//! Values take one O(n) outboard pass and O(1) per joint.
//!
//! # The gradient (O(n²) for all joints)
//!
//! With s = z·(h × g) and k = h·g − (h·z)(g·z), q̃ = atan2(s, k) and
//! dq̃ = (k ds − s dk)/(s² + k²). What changes with q_j, revolute i:
//! - j > i: only the outboard set S_j of joint j moves, so only h = h*_i changes:
//!   dh/dq_j = z_j × h*_j for revolute j (each point x of S_j moves by z_j × (x − p_j);
//!   summed, Σ m z_j × (x − p_j) = z_j × h*_j — p_i plays no part), and U_j z_j for
//!   prismatic j.
//! - j = i: the outboard set turns about z itself, so q̃ falls one for one: −1.
//! - j < i: joint j carries z, p_i and the whole outboard set rigidly; s and k are
//!   rotation invariants of (z, h, g), so turning the chain by +dq_j about z_j is the same
//!   as turning gravity by −dq_j: dg/dq_j = −z_j × g = g × z_j (h, z fixed); a prismatic
//!   j < i translates everything and changes nothing: 0.
//!
//! At a stop q̃ = limit − q_i, so ∂q̃_i/∂q_j = −δ_ij; a prismatic joint's q̃ is always a
//! stop (or neutral). Every formula is checked against central finite differences in
//! the tests.
//!
//! # Neutral, near-neutral and edge cases
//!
//! - **Neutral** ([`Neutral`]): no gravity; U_i = 0; axis parallel to gravity
//!   (|g_⊥| ≤ tol·|g|); outboard centre of mass on the axis
//!   (|h*_⊥| ≤ tol·√(U_i·tr(I*_i)/2), i.e. |c_⊥| ≤ tol × the outboard links' RMS distance
//!   from p_i); prismatic axis horizontal (|g·z| ≤ tol·|g|). Then q̃_i = 0 and ∇q̃_i = 0
//!   ([`Status::Neutral`]): every value is an equilibrium and the rest value is not a
//!   function of q there, so no gradient exists; "it stays" invents no direction.
//!   `tol` is [`FreeSwinging::tolerance`], default [`DEFAULT_TOLERANCE`].
//! - **Near-neutral** (just above the tolerance): q̃_i is the exact rest angle, which
//!   jumps as the configuration passes through neutral, and ∇q̃_i is exact but grows like
//!   1/(|h*_⊥||g_⊥|). [`FailureScratch::gravity_load`] reports U_i|c_⊥||g_⊥| (N·m) so callers
//!   can see it.
//! - **Already at rest** (centre of mass straight below the axis): q̃_i = 0 with the
//!   finite gradient above.
//! - **Upside down** (centre of mass straight above): q̃_i = +π (an unstable
//!   equilibrium; the model assumes the arm falls, positive sense), with the one-sided
//!   gradient of atan2 (finite; q̃ jumps to −π on one side).
//! - **At or beyond a stop already** (q_i at the limit it would swing toward, or past
//!   it): q̃_i = limit − q_i, gradient −δ_ij, while q_i ≤ upper (or ≥ lower); strictly
//!   past the limit q̃_i = 0 with zero gradient (the joint is pressed against the stop).

use faultline_composite::check::{self, Input};
use faultline_composite::{outboard_mass_moments, JointErrors, LinkMoments, OutboardMass};
use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Axis, Chain, Frames, JointKind, Limits, Robot};
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use nalgebra::Vector3;

use crate::error::{FailuresError, Result};
use crate::model::{check_frames, check_joint_errors, FailureModel, FailureScratch, Neutral, Status, Stop};

/// The default relative tolerance of the neutral tests (see the module docs).
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// The free-swinging failure model for an n-joint chain: physical link moments, joint
/// limits and gravity (world axes), and which joints it fails.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeSwinging {
    moments: LinkMoments,
    limits: Vec<Option<Limits>>,
    gravity: Vector3<f64>,
    /// ĝ = g/|g| (zero when g is), computed without squaring g: the rest angle, the neutral
    /// tests and ∇q̃ use the direction only, so no finite |g| over- or underflows them.
    gravity_unit: Vector3<f64>,
    /// |g| (m/s²), for the gravity loads.
    gravity_norm: f64,
    failed: Vec<bool>,
    tolerance: f64,
}

/// Joint i's inputs to [`FreeSwinging::swing`]: whether it fails, links i..n's mass
/// moments about its axis point, its axis, value, kind and limits (world axes).
#[derive(Debug, Clone, Copy)]
struct JointInputs {
    failed: bool,
    limits: Option<Limits>,
    outboard: OutboardMass,
    z: Vector3<f64>,
    q: f64,
    kind: JointKind,
}

impl JointInputs {
    #[inline(always)]
    fn new(
        failed: bool,
        limits: Option<Limits>,
        outboard: &OutboardMass,
        axis: &Axis,
        q: f64,
        kind: JointKind,
    ) -> Self {
        JointInputs { failed, limits, outboard: *outboard, z: axis.direction.into_inner(), q, kind }
    }
}

/// The outcome for one joint before the gradient: value, status, drive, and the
/// quantities the gradient needs.
struct Swing {
    value: f64,
    status: Status,
    load: f64,
    /// `Some(-1.0)` or `Some(0.0)` at a stop: ∂q̃_i/∂q_i, the rest of the row zero.
    stop_slope: Option<f64>,
    /// s, k of the atan2 when settled.
    sk: (f64, f64),
}

impl FreeSwinging {
    /// A model from the chain's limits, the links' physical [`Moments`] (n + 1 entries,
    /// link k's at `[k]` in link frame k, the base's at `[0]`; kg, kg·m, kg·m²) and gravity
    /// in the frames' world axes (m/s²); every joint fails.
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
    /// let model = FreeSwinging::new(&chain, vec![Moments::default(), bob], Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// assert_eq!(model.tolerance(), faultline_failures::DEFAULT_TOLERANCE);
    /// ```
    pub fn new(chain: &Chain, moments: Vec<Moments>, gravity: Vector3<f64>) -> Result<Self> {
        let n = chain.dof();
        check::length(Input::LinkMoments, n + 1, moments.len())?;
        for (k, m) in moments.iter().enumerate() {
            let finite = m.m.is_finite()
                && m.h.iter().all(|v| v.is_finite())
                && m.inertia.iter().all(|v| v.is_finite());
            // a massless link has no first moment: m = 0 with h ≠ 0 would pull with gravity
            // and still be taken for an empty link (Neutral::NoMass)
            if !finite || m.m < 0.0 || (m.m == 0.0 && m.h != Vector3::zeros()) {
                return Err(FailuresError::BadMoments { link: k });
            }
        }
        let bad_gravity = FailuresError::BadGravity { gravity: [gravity.x, gravity.y, gravity.z] };
        if !gravity.iter().all(|v| v.is_finite()) {
            return Err(bad_gravity);
        }
        let (gravity_unit, gravity_norm) = direction_and_norm(&gravity);
        if !gravity_norm.is_finite() {
            return Err(bad_gravity);
        }
        Ok(FreeSwinging {
            moments: LinkMoments::new(moments)?,
            limits: chain.joints.iter().map(|j| j.limits).collect(),
            gravity,
            gravity_unit,
            gravity_norm,
            failed: vec![true; n],
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// A model from the chain's own physical inertials (URDF `<inertial>`, D-H
    /// `[link.inertial]`) through the moments crate's inertial weighting, with `gravity`
    /// in world axes (m/s²); every joint fails.
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("massless", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let model = FreeSwinging::from_chain(&chain, nalgebra::Vector3::new(0.0, 0.0, -9.81)).unwrap();
    /// assert_eq!(model.moments()[1].m, 0.0);
    /// ```
    pub fn from_chain(chain: &Chain, gravity: Vector3<f64>) -> Result<Self> {
        let (moments, _notices) = link_moments(chain, Weighting::Inertial, MeshPolicy::default())?;
        FreeSwinging::new(chain, moments, gravity)
    }

    /// A model from a loaded robot: its chain's inertials and its file's gravity. The file
    /// gives gravity in the base frame (frame 0, [`Robot::gravity`]) while the frames are
    /// in world axes, so the model's gravity is R_base·g with R_base the rotation of the
    /// chain's base pose (a D-H file's `[base]`): re-placing frame 0 moves gravity with it
    /// and changes no q̃_i.
    ///
    /// ```
    /// use faultline_failures::{FailureModel, FreeSwinging};
    /// use faultline_kinematics::{LoadOptions, Robot};
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
    /// let robot = Robot::load(path.as_ref(), &LoadOptions::default()).unwrap();
    /// let model = FreeSwinging::from_robot(&robot).unwrap();
    /// assert_eq!(model.dof(), 3);
    /// ```
    pub fn from_robot(robot: &Robot) -> Result<Self> {
        FreeSwinging::from_chain(&robot.chain, robot.chain.base.rotation * robot.gravity)
    }

    /// The same model failing only the joint at `index` (0..n, joint index+1); the others report
    /// [`Status::Healthy`] with q̃ = 0 and ∇q̃ = 0.
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    /// let model = FreeSwinging::from_chain(&chain, nalgebra::Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// assert_eq!(model.only(1).unwrap().failed_joints(), vec![1]);
    /// ```
    pub fn only(mut self, index: usize) -> Result<Self> {
        check::joint_index(index, self.failed.len())?;
        self.failed.fill(false);
        self.failed[index] = true;
        Ok(self)
    }

    /// The same model with another neutral tolerance (finite, ≥ 0; see the module docs).
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("one", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let model = FreeSwinging::from_chain(&chain, nalgebra::Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// assert_eq!(model.with_tolerance(1e-6).unwrap().tolerance(), 1e-6);
    /// ```
    pub fn with_tolerance(mut self, tolerance: f64) -> Result<Self> {
        if !tolerance.is_finite() || tolerance < 0.0 {
            return Err(FailuresError::BadTolerance { value: tolerance });
        }
        self.tolerance = tolerance;
        Ok(self)
    }

    /// The relative tolerance of the neutral tests (dimensionless).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// Gravity, world axes, m/s².
    pub fn gravity(&self) -> &Vector3<f64> {
        &self.gravity
    }

    /// The physical moments of frames 0..=n, link k's at `[k]` in link frame k (kg, kg·m, kg·m²).
    pub fn moments(&self) -> &[Moments] {
        self.moments.as_slice()
    }

    /// The indices (0..n, joint index+1) of the joints this model fails, ascending.
    pub fn failed_joints(&self) -> Vec<usize> {
        self.failed.iter().enumerate().filter(|(_, &f)| f).map(|(i, _)| i).collect()
    }

    /// Only the values q̃_i (rad or m) for every joint, in O(n), into `value` (n
    /// entries), with each joint's status and gravity load in `ws`; no gradient.
    pub fn values(&self, frames: &Frames, ws: &mut FailureScratch, value: &mut [f64]) -> Result<()> {
        let n = self.dof();
        self.prepare(frames, ws)?;
        check::length(Input::JointErrors, n, value.len())?;
        for (i, v) in value.iter_mut().enumerate() {
            let swing = self.swing(&self.joint(frames, ws, i), i)?;
            *v = swing.value;
            ws.status[i] = swing.status;
            ws.gravity_load[i] = swing.load;
        }
        Ok(())
    }

    /// One joint alone, in O(n) time and memory: q̃_i of the joint at `index` (0..n, joint
    /// index+1; rad or m) returned, ∇q̃_i into `row` (n entries), its status and gravity
    /// load in `ws` — what [`FailureModel::evaluate`] gives for that joint without its
    /// n × n gradient (a `settle` of one joint on a long chain).
    ///
    /// ```
    /// use faultline_failures::{FailureModel, FreeSwinging, FailureScratch};
    /// use faultline_kinematics::{dh_chain, DhLink, Frames};
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let bob = Moments::from_inertial(1.0, Vector3::new(-0.5, 0.0, 0.0), Matrix3::zeros());
    /// let model = FreeSwinging::new(&chain, vec![Moments::default(), bob], Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// let frames = Frames::at(&chain, &[0.0]).unwrap();
    /// let (mut ws, mut row) = (FailureScratch::new(1), vec![0.0]);
    /// let value = model.settle_one(&frames, &mut ws, 0, &mut row).unwrap();
    /// let (all, _) = model.joint_errors(&frames).unwrap();
    /// assert_eq!((value, row[0]), (all.value[0], all.gradient[0]));
    /// ```
    pub fn settle_one(
        &self,
        frames: &Frames,
        ws: &mut FailureScratch,
        index: usize,
        row: &mut [f64],
    ) -> Result<f64> {
        let n = self.dof();
        check::joint_index(index, n)?;
        check::length(Input::JointErrorGradient, n, row.len())?;
        self.prepare(frames, ws)?;
        row.fill(0.0);
        let swing = self.swing(&self.joint(frames, ws, index), index)?;
        ws.status[index] = swing.status;
        ws.gravity_load[index] = swing.load;
        if let Some(slope) = swing.stop_slope {
            row[index] = slope;
        } else if swing.status == Status::Settled {
            self.settled_row(frames, &ws.outboard, index, swing.sk, row);
        }
        if let Some(&v) = row.iter().find(|v| !v.is_finite()) {
            return Err(FailuresError::NonFiniteResult { joint: index + 1, gradient: true, value: v });
        }
        Ok(swing.value)
    }

    /// Checks the inputs' shapes and fills the outboard pass.
    fn prepare(&self, frames: &Frames, ws: &mut FailureScratch) -> Result<()> {
        check_frames(self.dof(), frames, ws)?;
        ws.reset();
        // the moments were checked once, by `new` (every constructor's way in)
        outboard_mass_moments(frames, &self.moments, &mut ws.outboard)?;
        Ok(())
    }

    /// What [`FreeSwinging::swing`] reads of joint i (0-based), by indexing: for the
    /// one-joint callers (the all-joint loop zips the same inputs instead).
    fn joint(&self, frames: &Frames, ws: &FailureScratch, i: usize) -> JointInputs {
        JointInputs::new(
            self.failed[i],
            self.limits[i],
            &ws.outboard[i],
            &frames.axes()[i],
            frames.q()[i],
            frames.kinds()[i],
        )
    }

    /// Joint i (0-based): its value, status and drive.
    #[inline(always)]
    fn swing(&self, j: &JointInputs, i: usize) -> Result<Swing> {
        let healthy =
            Swing { value: 0.0, status: Status::Healthy, load: 0.0, stop_slope: None, sk: (0.0, 0.0) };
        if !j.failed {
            return Ok(healthy);
        }
        let neutral = |why| Swing { status: Status::Neutral(why), ..healthy };
        // Unit gravity: every test below is relative to |g| = 1; loads are scaled back.
        let g = self.gravity_unit;
        let g_norm = self.gravity_norm;
        let ob = &j.outboard;
        let z = j.z;
        let q = j.q;
        let tol = self.tolerance;
        if g_norm == 0.0 {
            return Ok(neutral(Neutral::NoGravity));
        }
        if ob.mass <= 0.0 {
            return Ok(neutral(Neutral::NoMass));
        }
        let swing = match j.kind {
            JointKind::Prismatic => {
                let gz = g.dot(&z);
                if gz.abs() <= tol {
                    return Ok(neutral(Neutral::AxisHorizontal));
                }
                let load = ob.mass * gz.abs() * g_norm;
                let limits = j.limits;
                if gz > 0.0 {
                    let upper = limits
                        .map(|l| l.upper)
                        .ok_or(FailuresError::Unbounded { joint: i + 1, upward: true })?;
                    stop(q, upper, Stop::Upper, load)
                } else {
                    let lower = limits
                        .map(|l| l.lower)
                        .ok_or(FailuresError::Unbounded { joint: i + 1, upward: false })?;
                    stop(q, lower, Stop::Lower, load)
                }
            }
            JointKind::Revolute => {
                let g_perp = g - z * g.dot(&z);
                if g_perp.norm() <= tol {
                    return Ok(neutral(Neutral::AxisAlongGravity));
                }
                let h = ob.first_moment;
                let h_perp = h - z * h.dot(&z);
                let spread = (ob.mass * ob.polar).max(0.0).sqrt();
                if h_perp.norm() <= tol * spread {
                    return Ok(neutral(Neutral::CentreOnAxis));
                }
                let s = z.dot(&h.cross(&g));
                let k = h_perp.dot(&g_perp);
                let load = h_perp.norm() * g_perp.norm() * g_norm;
                // libm's atan2: a third faster than glibc's on the bench machine, both < 1 ulp
                let mut rest = libm::atan2(s, k);
                if rest <= -std::f64::consts::PI {
                    rest += 2.0 * std::f64::consts::PI;
                }
                match j.limits {
                    Some(l) if rest > 0.0 && q + rest > l.upper => stop(q, l.upper, Stop::Upper, load),
                    Some(l) if rest < 0.0 && q + rest < l.lower => stop(q, l.lower, Stop::Lower, load),
                    _ => Swing { value: rest, status: Status::Settled, load, stop_slope: None, sk: (s, k) },
                }
            }
        };
        if !swing.value.is_finite() || !swing.load.is_finite() {
            return Err(FailuresError::NonFiniteResult { joint: i + 1, gradient: false, value: swing.value });
        }
        Ok(swing)
    }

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
    fn settled_row(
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

/// The joint count from which [`FailureModel::evaluate`] computes every joint's part of the
/// settled rows once ([`SettledColumns`]) rather than per entry. On the Panda (n = 7) the
/// columns cost more than they save: 13 159 against 12 943 instructions per control tick
/// (`benches/peers/callgrind.sh free_swinging_tick`); on the 100-joint bench chain the tick
/// went from 41.7 to 25.6 µs with them (medians, `faultline bench --quick`).
const SETTLED_COLUMNS_FROM: usize = 12;

/// Every joint's [`turns_g`] and [`moves_h`] at the last evaluation of a chain of
/// [`SETTLED_COLUMNS_FROM`] joints or more (left as they were below that), as six columns (x, y,
/// z of each vector, joint j's at `[j]`).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SettledColumns {
    turns_g: [Vec<f64>; 3],
    moves_h: [Vec<f64>; 3],
}

impl SettledColumns {
    /// Zeroed columns for n joints.
    pub(crate) fn new(n: usize) -> SettledColumns {
        SettledColumns {
            turns_g: std::array::from_fn(|_| vec![0.0; n]),
            moves_h: std::array::from_fn(|_| vec![0.0; n]),
        }
    }

    /// The joint count the columns hold.
    pub(crate) fn len(&self) -> usize {
        self.turns_g[0].len()
    }

    /// Joint j's entries.
    fn set(&mut self, j: usize, u: Vector3<f64>, v: Vector3<f64>) {
        for (col, x) in self.turns_g.iter_mut().zip([u.x, u.y, u.z]) {
            col[j] = x;
        }
        for (col, x) in self.moves_h.iter_mut().zip([v.x, v.y, v.z]) {
            col[j] = x;
        }
    }
}

/// `v`'s unit direction and length without squaring `v` (no overflow or underflow for
/// any finite `v` whose length is representable); zero for the zero vector.
fn direction_and_norm(v: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let scale = v.amax();
    if scale == 0.0 {
        return (Vector3::zeros(), 0.0);
    }
    let w = v / scale;
    let len = w.norm();
    (w / len, scale * len)
}

/// The swing that stops at `limit` from q: q̃ = limit − q and slope −1, unless q is
/// strictly past the limit already (q̃ = 0, slope 0).
fn stop(q: f64, limit: f64, which: Stop, load: f64) -> Swing {
    let past = match which {
        Stop::Upper => q > limit,
        Stop::Lower => q < limit,
    };
    let (value, slope) = if past { (0.0, 0.0) } else { (limit - q, -1.0) };
    Swing { value, status: Status::Stop(which), load, stop_slope: Some(slope), sk: (0.0, 0.0) }
}

impl FailureModel for FreeSwinging {
    fn name(&self) -> &str {
        "free-swinging"
    }

    fn dof(&self) -> usize {
        self.failed.len()
    }

    fn evaluate(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()> {
        let n = self.dof();
        self.prepare(frames, ws)?; // checks the frames and the scratch
        check_joint_errors(n, out)?;
        out.gradient.fill(0.0);
        // compiled for the CPU's widest vector instructions, the swings and rows with it
        vectorized(
            #[inline(always)]
            || self.errors_and_rows(frames, ws, out),
        )?;
        if faultline_composite::check::all_finite(&out.gradient) {
            return Ok(());
        }
        if let Some(idx) = faultline_composite::check::first_non_finite(&out.gradient) {
            return Err(FailuresError::NonFiniteResult {
                joint: idx / n.max(1) + 1,
                gradient: true,
                value: out.gradient[idx],
            });
        }
        Ok(())
    }
}

impl FreeSwinging {
    /// [`FailureModel::evaluate`]'s loop over the joints, for a prepared scratch and
    /// checked lengths: each joint's q̃_i, status and gravity load, and its gradient row.
    #[inline(always)]
    fn errors_and_rows(&self, frames: &Frames, ws: &mut FailureScratch, out: &mut JointErrors) -> Result<()> {
        let n = self.dof();
        // long chains: each joint's part of the settled rows once, for all rows
        let columns = n >= SETTLED_COLUMNS_FROM;
        if columns {
            let g = self.gravity_unit;
            let joints = frames.axes().iter().zip(frames.kinds()).zip(&ws.outboard).enumerate();
            for (j, ((axis, kind), ob)) in joints {
                let z = axis.direction.into_inner();
                ws.settled.set(j, turns_g(&g, &z, *kind), moves_h(&z, *kind, ob));
            }
        }
        // every per-joint input and output zipped (lengths checked above): no bounds checks
        let inputs = self
            .failed
            .iter()
            .zip(&self.limits)
            .zip(ws.outboard.iter().zip(frames.axes().iter().zip(frames.q().iter().zip(frames.kinds()))));
        let outputs = out
            .value
            .iter_mut()
            .zip(ws.status.iter_mut().zip(ws.gravity_load.iter_mut()))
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
                    self.settled_row_from(frames, &ws.outboard, &ws.settled, i, swing.sk, row);
                } else {
                    self.settled_row(frames, &ws.outboard, i, swing.sk, row);
                }
            }
        }
        Ok(())
    }
}
