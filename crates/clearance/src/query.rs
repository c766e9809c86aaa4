//! The clearance of one joint's failure motion: the distance at the start, the smallest
//! distance along the motion and where, and the first contact (to 1e-9 in t).
//!
//! The distance d(t) is the least over the moving links' shapes × the obstacles of parry's
//! distance. Each moving shape's points move at most w = |q̃|·(r_axis + radius) m per unit t
//! (prismatic: |q̃|), so d_p(t) is w-Lipschitz: **conservative advancement** t ← t + min_p
//! d_p(t)/w_p never steps past a contact. It stops when the step falls under 1e-10; the
//! contact is then bracketed by the contact test and bisected to 1e-11. Without contact, d
//! is sampled every 0.004 × the arm's length scale of motion of the fastest point (16 to
//! 256 samples) and the best sample's bracket refined by golden section to 1e-7 in t (the
//! value at an interior minimum is then exact to ~1e-13 m; at an end of the motion, exact).
//! Pairs whose bounding spheres (or plane distance) cannot beat the current best are
//! skipped.

use faultline_kinematics::{Frames, JointKind};
use nalgebra::{Isometry3, Point3};

use crate::error::{ClearanceError, Result};
use crate::model::ClearanceModel;
use crate::motion::FailureMotion;
use crate::outcome::{JointClearance, Outcome};
use crate::pair::{self, sphere_bound, PairScratch};

/// CA stops when its step (a fraction of the motion) falls below this.
const STALL: f64 = 1e-10;
/// After this many CA steps a step is at least [`FLOOR`] (the tunnelling it allows is
/// w·1e-7 m, under a micrometre for any arm of a few metres and q̃ of a few radians).
const SLOW_AFTER: usize = 200;
/// The least CA step after [`SLOW_AFTER`] steps.
const FLOOR: f64 = 1e-7;
/// The first contact's bisection stops at this width in t.
const CONTACT_TOL: f64 = 1e-11;
/// Golden-section refinement stops at this width in t.
const MIN_TOL: f64 = 1e-7;

/// One moving shape at t = 0: its link, its index on the link, its parry pose and bounding
/// sphere in the base frame, and its speed bound (m per unit t).
#[derive(Debug, Clone, Copy)]
struct Moving {
    link: usize,
    shape: usize,
    start: Isometry3<f64>,
    center: Point3<f64>,
    radius: f64,
    speed: f64,
}

/// Per-query working memory, made once per model and reused (no allocation per query once
/// it has grown to the largest joint's shape count).
#[derive(Debug, Clone, Default)]
pub struct ClearanceScratch {
    moving: Vec<Moving>,
    order: Vec<(f64, usize, usize)>,
    pair: PairScratch,
    /// Calls of the distance over all pairs (unweighted, weighted) and of one pair's distance
    /// since the scratch was made: what a query cost.
    pub evals: [usize; 3],
}

impl ClearanceScratch {
    /// Scratch sized for `model`.
    pub fn new(model: &ClearanceModel) -> ClearanceScratch {
        let shapes: usize = model.links.iter().map(Vec::len).sum();
        ClearanceScratch {
            moving: Vec::with_capacity(shapes),
            order: Vec::with_capacity(shapes * model.obstacles.len()),
            pair: PairScratch::default(),
            evals: [0; 3],
        }
    }
}

/// The closest (or contacting) pair: (moving shape index, obstacle index).
type Pair = Option<(usize, usize)>;

/// One direction's query over a filled scratch.
struct Query<'a> {
    model: &'a ClearanceModel,
    motion: FailureMotion,
}

impl Query<'_> {
    /// Least of d_p(t) / w_p (w_p = 1 unless `weighted`) under `cap`, and the pair; pairs whose
    /// bound is not under the best so far are skipped. `(cap, None)` when none is under it.
    fn eval(&self, s: &mut ClearanceScratch, t: f64, cap: f64, weighted: bool) -> Result<(f64, Pair)> {
        let map = self.motion.at(t);
        s.evals[usize::from(weighted)] += 1;
        s.order.clear();
        for (mi, m) in s.moving.iter().enumerate() {
            let c = map * m.center;
            let w = if weighted { m.speed.max(f64::MIN_POSITIVE) } else { 1.0 };
            for (oi, o) in self.model.obstacles.iter().enumerate() {
                let lb = sphere_bound(&c, m.radius, o) / w;
                if lb < cap {
                    s.order.push((lb, mi, oi));
                }
            }
        }
        s.order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let mut best = (cap, None);
        for &(lb, mi, oi) in &s.order {
            if lb >= best.0 {
                break;
            }
            let m = &s.moving[mi];
            let o = &self.model.obstacles[oi];
            let shape = &self.model.links[m.link][m.shape].shape;
            s.evals[2] += 1;
            let w = if weighted { m.speed.max(f64::MIN_POSITIVE) } else { 1.0 };
            let d = pair::distance(shape, &(map * m.start), o, best.0 * w, &mut s.pair)
                .map_err(|_| self.unsupported(m.link, oi))?;
            if d / w < best.0 {
                best = (d / w, Some((mi, oi)));
            }
        }
        Ok(best)
    }

    /// The first pair in contact at t, if any.
    fn contact(&self, s: &mut ClearanceScratch, t: f64) -> Result<Pair> {
        let map = self.motion.at(t);
        for (mi, m) in s.moving.iter().enumerate() {
            let c = map * m.center;
            for (oi, o) in self.model.obstacles.iter().enumerate() {
                if sphere_bound(&c, m.radius, o) > 0.0 {
                    continue;
                }
                let shape = &self.model.links[m.link][m.shape].shape;
                let d = pair::distance(shape, &(map * m.start), o, f64::MIN_POSITIVE, &mut s.pair)
                    .map_err(|_| self.unsupported(m.link, oi))?;
                if d <= 0.0 {
                    return Ok(Some((mi, oi)));
                }
            }
        }
        Ok(None)
    }

    fn unsupported(&self, link: usize, obstacle: usize) -> ClearanceError {
        ClearanceError::Unsupported {
            link: self.model.link_name(link).to_string(),
            obstacle: self.model.obstacle_name(obstacle).to_string(),
        }
    }

    /// The first contact after a CA stall at `lo` (safe), or None if the stall is a graze
    /// that never penetrates within the bracket search: (t, pair).
    fn first_contact(&self, s: &mut ClearanceScratch, prev: f64, lo: f64) -> Result<(f64, Pair)> {
        let (mut lo, mut hi, mut pair) = match self.contact(s, lo)? {
            Some(p) => (prev, lo, Some(p)),
            None => {
                let mut h = STALL;
                let mut found = None;
                let mut last = lo;
                while lo + h <= 1.0 && h <= 1e-4 {
                    if let Some(p) = self.contact(s, lo + h)? {
                        found = Some((last, lo + h, p));
                        break;
                    }
                    last = lo + h;
                    h *= 2.0;
                }
                match found {
                    Some((a, b, p)) => (a, b, Some(p)),
                    // touches within the stall distance without penetrating: contact at lo
                    None => return Ok((lo, self.eval(s, lo, f64::INFINITY, false)?.1)),
                }
            }
        };
        while hi - lo > CONTACT_TOL {
            let mid = 0.5 * (lo + hi);
            match self.contact(s, mid)? {
                Some(p) => {
                    hi = mid;
                    pair = Some(p);
                }
                None => lo = mid,
            }
        }
        Ok((hi, pair))
    }
}

impl ClearanceModel {
    /// The clearance of joint `index`'s failure motion (a slice position, 0..n: joint index + 1)
    /// by `q_error` (q̃_i, rad or m, signed) from the configuration `frames`.
    pub fn joint_clearance(
        &self,
        frames: &Frames,
        index: usize,
        q_error: f64,
        scratch: &mut ClearanceScratch,
    ) -> Result<JointClearance> {
        let n = self.dof();
        if frames.dof() != n {
            return Err(ClearanceError::WrongLength { what: "frames", expected: n, got: frames.dof() });
        }
        if index >= n {
            return Err(ClearanceError::JointIndexOutOfRange { index, n });
        }
        if !q_error.is_finite() {
            return Err(ClearanceError::NotFinite { joint: index + 1, value: q_error });
        }
        let motion = FailureMotion { kind: frames.kinds()[index], axis: frames.axes()[index], q_error };
        scratch.moving.clear();
        for k in index + 1..=n {
            let pose = frames.link_poses()[k];
            for (si, p) in self.links[k].iter().enumerate() {
                let center = pose * p.center;
                let reach = match motion.kind {
                    JointKind::Revolute => motion.distance_from_axis(&center) + p.radius,
                    JointKind::Prismatic => 1.0,
                };
                scratch.moving.push(Moving {
                    link: k,
                    shape: si,
                    start: pose * p.pose,
                    center,
                    radius: p.radius,
                    speed: motion.speed(reach),
                });
            }
        }
        let mut out = JointClearance {
            joint: index + 1,
            q_error,
            start_clearance: f64::NAN,
            outcome: Outcome::NothingMoves,
            link: None,
            obstacle: None,
        };
        if scratch.moving.is_empty() {
            return Ok(out);
        }
        let q = Query { model: self, motion };
        let name = |s: &ClearanceScratch, pair: Pair| pair.map(|(mi, oi)| (s.moving[mi].link, oi));
        let set = |out: &mut JointClearance, lo: Option<(usize, usize)>| {
            out.link = lo.map(|p| p.0);
            out.obstacle = lo.map(|p| p.1);
        };
        let (d0, pair0) = q.eval(scratch, 0.0, f64::INFINITY, false)?;
        out.start_clearance = d0;
        if d0 <= 0.0 {
            out.start_clearance = 0.0;
            out.outcome = Outcome::StartInContact;
            let p = name(scratch, pair0);
            set(&mut out, p);
            return Ok(out);
        }
        if q_error == 0.0 {
            out.outcome = Outcome::Clear { min_clearance: d0, at_fraction: 0.0 };
            let p = name(scratch, pair0);
            set(&mut out, p);
            return Ok(out);
        }
        // conservative advancement to the first contact
        let (mut t, mut prev, mut steps) = (0.0, 0.0, 0usize);
        let contact = loop {
            let (step, _) = q.eval(scratch, t, f64::INFINITY, true)?;
            if step <= STALL {
                break Some(q.first_contact(scratch, prev, t)?);
            }
            let step = if steps > SLOW_AFTER { step.max(FLOOR) } else { step };
            prev = t;
            t += step;
            steps += 1;
            if t >= 1.0 {
                // the end of the motion itself: a step may only be taken up to it
                let (d1, p1) = q.eval(scratch, 1.0, f64::INFINITY, false)?;
                if d1 <= 0.0 {
                    break Some(q.first_contact(scratch, prev, 1.0).map(|c| (c.0, c.1.or(p1)))?);
                }
                break None;
            }
        };
        if let Some((tc, pair)) = contact {
            out.outcome = Outcome::Contact { first_contact_fraction: tc.min(1.0) };
            let p = name(scratch, pair);
            set(&mut out, p);
            return Ok(out);
        }
        // the smallest clearance: samples, then golden section around the best
        let fastest = scratch.moving.iter().map(|m| m.speed).fold(0.0, f64::max);
        let samples = ((fastest / (0.004 * self.scale)).ceil() as usize).clamp(16, 256);
        let (mut best, mut best_t, mut best_pair, mut best_k) = (d0, 0.0, pair0, 0usize);
        for k in 1..=samples {
            let tk = k as f64 / samples as f64;
            let (d, pair) = q.eval(scratch, tk, best, false)?;
            if pair.is_some() && d < best {
                (best, best_t, best_pair, best_k) = (d, tk, pair, k);
            }
        }
        let h = 1.0 / samples as f64;
        let (mut a, mut b) = ((best_k as f64 - 1.0).max(0.0) * h, ((best_k + 1) as f64 * h).min(1.0));
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let mut c = b - g * (b - a);
        let mut d = a + g * (b - a);
        let mut fc = q.eval(scratch, c, f64::INFINITY, false)?;
        let mut fd = q.eval(scratch, d, f64::INFINITY, false)?;
        while b - a > MIN_TOL {
            if fc.0 < fd.0 {
                b = d;
                (d, fd) = (c, fc);
                c = b - g * (b - a);
                fc = q.eval(scratch, c, f64::INFINITY, false)?;
            } else {
                a = c;
                (c, fc) = (d, fd);
                d = a + g * (b - a);
                fd = q.eval(scratch, d, f64::INFINITY, false)?;
            }
            for (tt, f) in [(c, fc), (d, fd)] {
                if f.1.is_some() && f.0 < best {
                    (best, best_t, best_pair) = (f.0, tt, f.1);
                }
            }
        }
        out.outcome = Outcome::Clear { min_clearance: best, at_fraction: best_t };
        let p = name(scratch, best_pair);
        set(&mut out, p);
        Ok(out)
    }

    /// As [`ClearanceModel::joint_clearance`] for a bound both ways (a calibration error:
    /// q̃_i = ±`bound`): the worse of the two (start in contact, then the earlier contact, then
    /// the smaller clearance; `q_error` says which sign).
    pub fn joint_clearance_both(
        &self,
        frames: &Frames,
        index: usize,
        bound: f64,
        scratch: &mut ClearanceScratch,
    ) -> Result<JointClearance> {
        let plus = self.joint_clearance(frames, index, bound.abs(), scratch)?;
        if bound == 0.0 || matches!(plus.outcome, Outcome::StartInContact | Outcome::NothingMoves) {
            return Ok(plus);
        }
        let minus = self.joint_clearance(frames, index, -bound.abs(), scratch)?;
        Ok(if minus.severity() < plus.severity() { minus } else { plus })
    }

    /// Every joint's clearance at `frames` for the errors `q_errors` (n values, rad or m);
    /// `both_ways` takes each as a bound in both directions (a calibration model).
    pub fn clearances(
        &self,
        frames: &Frames,
        q_errors: &[f64],
        both_ways: bool,
        scratch: &mut ClearanceScratch,
    ) -> Result<Vec<JointClearance>> {
        if q_errors.len() != self.dof() {
            return Err(ClearanceError::WrongLength {
                what: "joint errors",
                expected: self.dof(),
                got: q_errors.len(),
            });
        }
        (0..self.dof())
            .map(|i| {
                if both_ways {
                    self.joint_clearance_both(frames, i, q_errors[i], scratch)
                } else {
                    self.joint_clearance(frames, i, q_errors[i], scratch)
                }
            })
            .collect()
    }
}
