//! The multi-object measure δ̂_i = Σ_{k≥i} o_i(Ω_k) (22) for every joint in O(n) (26), (31),
//! and every gradient ∇δ̂_i in O(n²) (32)-(36).

use faultline_composite::check::{self, first_non_finite, Input, InputError, Quantity};
use faultline_composite::{
    outboard_axial_moments, outboard_axial_moments_in_frames, outboard_axial_moments_split, outboard_moments,
    outboard_moments_each, outboard_moments_each_split, outboard_moments_of, outboard_moments_split,
    AxialMoments, JointErrors, LinkMoments, Links, LocalChain, Outboard, SplitMoments,
};
use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Frames, JointKind};
use faultline_moments::Moments;
use nalgebra::Vector3;

use crate::error::{MeasuresError, Result};
use crate::phi::Phi;

/// Reusable scratch memory for the measures of one chain: nothing allocates per call.
#[derive(Debug, Clone, PartialEq)]
pub struct Workspace {
    /// The outboard quantities of the last gradient call, `outboard[i-1]` for joint i
    /// (world axes); a one-thread call on an all-revolute chain leaves it as it was (its
    /// rows read each joint's set straight from the pass), as do the values alone.
    outboard: Vec<Outboard>,
    /// Per joint j, what every gradient row i < j reads of it (see `gradients_from_outboard`).
    terms: JointTerms,
    /// U_i and ẑ_i·I*_i ẑ_i of the last values-only call, joint i's at `[i-1]`.
    axial: Vec<AxialMoments>,
    /// φ(q̃_i) and φ′(q̃_i) of the last call, joint i's at `[i-1]`.
    phi: PhiValues,
}

/// φ and φ′ at every joint's error, from one [`Phi::values`] or
/// [`Phi::values_and_derivatives`] call (several joints per instruction), kept for the
/// next call: a φ with a [`Phi::memo_key`] is not evaluated again at the same errors.
#[derive(Debug, Clone, PartialEq)]
struct PhiValues {
    /// φ(q̃_i) at `[i-1]`.
    value: Vec<f64>,
    /// φ′(q̃_i) at `[i-1]`, per rad (left as it was by a values-only call).
    derivative: Vec<f64>,
    /// The errors φ was evaluated at, when some joint is prismatic (its entry 0).
    input: Vec<f64>,
    /// What `value` (and `derivative`) hold: φ's key and whether they came from
    /// [`Phi::values_and_derivatives`] (else [`Phi::values`]), at the errors `seen`; `None`
    /// when they are not to be reused. (So two workspaces holding the same numbers can
    /// compare unequal.)
    memo: Option<PhiMemo>,
    /// The errors (as φ took them) of the evaluation `memo` describes.
    seen: Vec<f64>,
}

/// Which φ a [`PhiValues`] holds and how much of it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PhiMemo {
    /// [`Phi::memo_key`] of the φ evaluated.
    key: u64,
    /// Whether they came from `values_and_derivatives` (a values-only call does not reuse
    /// those: a user's φ need not round its two methods' values alike).
    derivatives: bool,
}

/// The joint errors φ is evaluated at: `errors` as they are when every joint is revolute,
/// else a copy in `scratch` with each prismatic joint's entry (m, which φ does not take) 0.
fn revolute_errors<'a>(kinds: &[JointKind], errors: &'a [f64], scratch: &'a mut [f64]) -> &'a [f64] {
    if !kinds.contains(&JointKind::Prismatic) {
        return errors;
    }
    for ((s, e), kind) in scratch.iter_mut().zip(errors).zip(kinds) {
        *s = if *kind == JointKind::Revolute { *e } else { 0.0 };
    }
    scratch
}

impl PhiValues {
    /// n joints' worth, holding nothing.
    fn new(n: usize) -> PhiValues {
        let zeros = || vec![0.0; n];
        PhiValues { value: zeros(), derivative: zeros(), input: zeros(), memo: None, seen: zeros() }
    }

    /// φ(q̃_i) (and φ′(q̃_i) if `derivatives`) for every joint, q̃_i = `errors[i-1]` for a
    /// revolute joint and 0 for a prismatic one; the last call's numbers when φ has a memo
    /// key and the key, the method (values alone, or with φ′) and the errors' bits are the
    /// same (compared in integer registers, so a calibration model's constant errors cost
    /// no trigonometry after the first call).
    fn evaluate(&mut self, phi: &dyn Phi, kinds: &[JointKind], errors: &[f64], derivatives: bool) {
        let PhiValues { value, derivative, input, memo, seen } = self;
        let q = revolute_errors(kinds, errors, input);
        let key = phi.memo_key();
        if let (Some(key), Some(held)) = (key, *memo) {
            let same = q.iter().zip(seen.iter()).all(|(a, b)| a.to_bits() == b.to_bits());
            if held.key == key && held.derivatives == derivatives && same {
                return;
            }
        }
        // nothing is held while φ writes (a φ that panics part-way leaves no memo behind)
        *memo = None;
        if derivatives {
            phi.values_and_derivatives(q, value, derivative);
        } else {
            phi.values(q, value);
        }
        *memo = key.map(|key| PhiMemo { key, derivatives });
        if memo.is_some() {
            seen.copy_from_slice(q);
        }
    }

    /// Joint `i`'s (0-based) φ and φ′.
    #[inline(always)]
    fn at(&self, i: usize) -> (f64, f64) {
        (self.value[i], self.derivative[i])
    }
}

/// What ∂(ẑ_i·I*_i ẑ_i)/∂q_j (34) needs of each revolute joint j, computed once for all
/// i < j: S_j and w_j per joint (`records`, the factored form, read with the joint's kind)
/// for short or mixed chains, or the column half b_j of the pair product a_i · b_j (see
/// [`PAIR_TERMS`]) as columns (`cols`, one entry per joint) when every joint 2..=last is
/// revolute and there are [`COLUMNS_FROM`] of them or more (13 joints or more when every row
/// pairs with the chain's end), so that the pair loop runs over contiguous memory and the
/// compiler takes two joints per instruction (four with AVX2).
#[derive(Debug, Clone, PartialEq)]
struct JointTerms {
    /// Joint j's S_j and w_j at `[j]` (short or mixed chains).
    records: Vec<JointRecord>,
    /// Entry c of joint j's b_j at `[c * n + j]`.
    cols: Vec<f64>,
    /// The joint count n (each column's length).
    n: usize,
    /// Whether the last fill wrote `cols` (else `records`).
    columns: bool,
    /// The pair count from which `cols` is used, [`COLUMNS_FROM`] (a test sets it out of
    /// reach to compare the two layouts).
    columns_from: usize,
    /// The point r the pair product measures positions from (world frame, m): the axis
    /// point of the last joint any row pairs with, at the last fill.
    origin: Vector3<f64>,
}

/// The length of the two halves of a revolute pair term. For revolute i and j > i, with
/// d = p_j − p_i, A = E − ẑ_i ẑ_iᵀ, S_j the symmetric part of [ẑ_j]ₓ I*_j and
/// w_j = ẑ_j × h*_j (h*_j about p_j), half of (34) is
/// ẑ_iᵀ S_j ẑ_i + dᵀ A w_j. With positions p̄ = p − r from a common point r, it expands to
/// ẑ_iᵀ M_j ẑ_i + p̄_j·w_j − p̄_i⊥·w_j, M_j = S_j − sym(p̄_j w_jᵀ), p̄_i⊥ = p̄_i − ẑ_i (ẑ_i·p̄_i),
/// and as |ẑ_i| = 1, ẑ_iᵀ M ẑ_i = M_zz + (M_xx − M_zz) x² + (M_yy − M_zz) y² + 2M_xy xy +
/// 2M_xz xz + 2M_yz yz: one dot product a_i · b_j of
/// - a_i = (x², y², 2xy, 2xz, 2yz; 1; −p̄_i⊥) of ẑ_i = (x, y, z), per row, and
/// - b_j = (M_xx − M_zz, M_yy − M_zz, M_xy, M_xz, M_yz; p̄_j·w_j + M_zz; w_j), per joint,
///
/// nine products per pair instead of the ~33 operations of the factored form. The factored
/// form's d = p_j − p_i carries FK's rounding of p (≈ ε|p|) anyway; the expansion adds
/// errors ε|p̄||w_j|, which relative to a row's own entries (of order |d||w_j|) grow as
/// |p̄|/|d|. r is the axis point of the last joint paired with (the chain's far end): that
/// keeps |p̄| within the arm's reach wherever the robot stands in the world, and smallest for
/// the rows whose entries are smallest, so that per row the difference from the factored form
/// stays within what FK's rounding alone moves the row (tested on a stretched 400-joint arm;
/// with r at joint 1 it was 22× that).
const PAIR_TERMS: usize = 9;

/// The pair count (joints j after i, on the longest row) from which an all-revolute chain's
/// gradient rows read the column layout: below it the per-row setup of the two-wide loop
/// costs more than it saves. Instructions per all-joint ∇δ̂ call, records → columns
/// (`faultline-calls` on seeded chains): n = 9: 9 664 → 9 970, n = 11: 12 597 → 12 610,
/// n = 13: 15 527 → 15 094, n = 15: 19 016 → 17 990; the Panda (n = 7): 6 855 → 7 301.
const COLUMNS_FROM: usize = 12;

/// One revolute joint's S_j and w_j, for the factored form of the pair term.
#[derive(Debug, Clone, Copy, PartialEq)]
struct JointRecord {
    s: [f64; 6],
    w: Vector3<f64>,
}

impl JointRecord {
    const ZERO: JointRecord = JointRecord { s: [0.0; 6], w: Vector3::new(0.0, 0.0, 0.0) };

    #[inline(always)]
    fn of(z: &Vector3<f64>, ob: &Outboard) -> JointRecord {
        let (s, w) = symmetric_part(z, ob);
        JointRecord { s, w }
    }
}

/// S_j, the symmetric part of [ẑ]ₓ I* (xx, yy, zz, xy, xz, yz), and w_j = ẑ × h* of a
/// joint's outboard set (world frame, about its axis point).
#[inline(always)]
fn symmetric_part(z: &Vector3<f64>, ob: &Outboard) -> ([f64; 6], Vector3<f64>) {
    // B = [z]ₓ I computed entrywise; S = (B + Bᵀ)/2
    let i = &ob.inertia;
    let b = |r: usize, c: usize| {
        // ([z]ₓ I)_rc = Σ_k [z]ₓ_rk I_kc, [z]ₓ = [[0, −z3, z2], [z3, 0, −z1], [−z2, z1, 0]]
        match r {
            0 => -z.z * i[(1, c)] + z.y * i[(2, c)],
            1 => z.z * i[(0, c)] - z.x * i[(2, c)],
            _ => -z.y * i[(0, c)] + z.x * i[(1, c)],
        }
    };
    let s = [
        b(0, 0),
        b(1, 1),
        b(2, 2),
        0.5 * (b(0, 1) + b(1, 0)),
        0.5 * (b(0, 2) + b(2, 0)),
        0.5 * (b(1, 2) + b(2, 1)),
    ];
    (s, z.cross(&ob.first_moment))
}

/// Joint j's b_j ([`PAIR_TERMS`]) from its axis direction `z`, its axis point from the
/// origin `p` (m) and its outboard set.
#[inline(always)]
fn pair_column(z: &Vector3<f64>, p: &Vector3<f64>, ob: &Outboard) -> [f64; PAIR_TERMS] {
    let (s, w) = symmetric_part(z, ob);
    // M = S − sym(p wᵀ)
    let zz = s[2] - p.z * w.z;
    [
        (s[0] - p.x * w.x) - zz,
        (s[1] - p.y * w.y) - zz,
        s[3] - 0.5 * (p.x * w.y + p.y * w.x),
        s[4] - 0.5 * (p.x * w.z + p.z * w.x),
        s[5] - 0.5 * (p.y * w.z + p.z * w.y),
        p.dot(&w) + zz,
        w.x,
        w.y,
        w.z,
    ]
}

/// Row i's a_i ([`PAIR_TERMS`]) times 2φ(q̃_i) `two_phi`, from its axis direction `z` and
/// its axis point from the origin `p` (m).
#[inline(always)]
fn pair_row(z: &Vector3<f64>, p: &Vector3<f64>, two_phi: f64) -> [f64; PAIR_TERMS] {
    let perp = p - z * z.dot(p);
    let (x, y, zz) = (z.x, z.y, z.z);
    let t = two_phi;
    [
        t * (x * x),
        t * (y * y),
        t * (2.0 * x * y),
        t * (2.0 * x * zz),
        t * (2.0 * y * zz),
        t,
        -t * perp.x,
        -t * perp.y,
        -t * perp.z,
    ]
}

/// a · b, summed as a tree.
#[inline(always)]
fn pair_product(a: &[f64; PAIR_TERMS], b: [f64; PAIR_TERMS]) -> f64 {
    let m = |k: usize| a[k] * b[k];
    (((m(0) + m(1)) + (m(2) + m(3))) + ((m(4) + m(5)) + (m(6) + m(7)))) + m(8)
}

impl JointTerms {
    fn new(n: usize) -> JointTerms {
        JointTerms {
            records: vec![JointRecord::ZERO; n],
            cols: vec![0.0; PAIR_TERMS * n],
            n,
            columns: false,
            columns_from: COLUMNS_FROM,
            origin: Vector3::zeros(),
        }
    }

    fn n(&self) -> usize {
        self.n
    }

    /// The j-only parts of (34) for joints `from..last` (0-based), once for every row.
    fn fill(&mut self, frames: &Frames, outboard: &[Outboard], from: usize, last: usize) {
        self.choose_layout(frames, last);
        for j in from..last {
            self.fill_joint(frames, &outboard[j], j);
        }
    }

    /// Which layout the rows will read ([`JointTerms::columns`]) and the origin of the
    /// positions both halves of the pair product use, from the joints 2..=`last` that any
    /// row pairs with: one choice per chain, so that one row alone
    /// ([`multi_object_gradient_row`]) takes the layout the all-joint pass takes and gives
    /// its numbers bit for bit.
    fn choose_layout(&mut self, frames: &Frames, last: usize) {
        let later = 1..last.max(1);
        self.columns = later.len() >= self.columns_from
            && frames.kinds[later.clone()].iter().all(|k| *k == JointKind::Revolute);
        // the far end: its rows' entries are the smallest, and their |p̄| now too
        self.origin =
            frames.axes[..last.min(frames.axes.len())].last().map_or(Vector3::zeros(), |a| a.point.coords);
    }

    /// Joint j's (0-based) part of (34) from its outboard set, in the chosen layout.
    #[inline(always)]
    fn fill_joint(&mut self, frames: &Frames, outboard: &Outboard, j: usize) {
        if frames.kinds[j] != JointKind::Revolute {
            return;
        }
        let axis = &frames.axes[j];
        let z = axis.direction.into_inner();
        if self.columns {
            let b = pair_column(&z, &(axis.point.coords - self.origin), outboard);
            for (col, v) in self.cols.chunks_exact_mut(self.n).zip(b) {
                col[j] = v;
            }
        } else {
            self.records[j] = JointRecord::of(&z, outboard);
        }
    }
}

impl Workspace {
    /// Scratch memory for an n-joint chain.
    ///
    /// ```
    /// let ws = faultline_measures::Workspace::new(7);
    /// assert!(ws.check(7).is_ok() && ws.check(6).is_err());
    /// ```
    pub fn new(n: usize) -> Self {
        Workspace {
            outboard: vec![Outboard::ZERO; n],
            terms: JointTerms::new(n),
            axial: vec![AxialMoments::ZERO; n],
            phi: PhiValues::new(n),
        }
    }

    /// Checks that this workspace was made for an n-joint chain (Pinocchio's
    /// `checkData`): every measure calls it at the door.
    pub fn check(&self, n: usize) -> Result<()> {
        check::length(Input::Workspace, n, self.terms.n())?;
        check::length(Input::Workspace, n, self.axial.len())?;
        check::length(Input::Workspace, n, self.phi.value.len())?;
        check::length(Input::Workspace, n, self.phi.derivative.len())?;
        check::length(Input::Workspace, n, self.phi.input.len())?;
        check::length(Input::Workspace, n, self.phi.seen.len())?;
        Ok(check::length(Input::Workspace, n, self.outboard.len())?)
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

/// Which objects a measure is over: every link's (δ̂_i, (22)) or one object on one link
/// (o_i(Ω_K), (7)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Objects<'a> {
    /// One object per frame 0..=n (n + 1 entries, link k's at `[k]` in link frame k; the
    /// base's at `[0]` is checked but moves with no joint): the multi-object measure δ̂_i.
    AllLinks(&'a [Moments]),
    /// Every link's, as [`Objects::AllLinks`], checked once when the [`LinkMoments`] were
    /// made (so not scanned again per call).
    Checked(&'a LinkMoments),
    /// One object rigidly attached to link `link` (0..=n), its moments in that link's
    /// frame: the single-object measure o_i(Ω_K).
    One {
        /// The link K it is attached to (0 the base: it moves with no joint).
        link: usize,
        /// Its moments in link frame K.
        moments: &'a Moments,
    },
}

impl<'a> Objects<'a> {
    /// Checks the objects against an n-joint chain: lengths, link index, finiteness.
    pub fn check(&self, n: usize) -> Result<()> {
        match *self {
            Objects::AllLinks(moments) => check::link_moments(moments, n)?,
            Objects::Checked(links) => links.check(n)?,
            Objects::One { link, moments } => {
                check::link(link, n)?;
                if !moments.is_finite() {
                    return Err(InputError::NonFiniteMoments { link }.into());
                }
            }
        }
        Ok(())
    }

    /// Link k's object (k = 1..n), if it has one.
    fn of_link(&self, k: usize) -> Option<&'a Moments> {
        match *self {
            Objects::AllLinks(moments) => moments.get(k),
            Objects::Checked(links) => links.get(k),
            Objects::One { link, moments } => (k == link).then_some(moments),
        }
    }

    /// The same objects split for rotation, if kept: [`LinkMoments::split`] of
    /// [`Objects::Checked`].
    fn split(&self) -> Option<&'a [SplitMoments]> {
        match *self {
            Objects::Checked(links) => links.split(),
            Objects::AllLinks(_) | Objects::One { .. } => None,
        }
    }

    /// The last joint that moves any object: n for all links, K for one object on link K.
    fn last_moved(&self, n: usize) -> usize {
        match *self {
            Objects::AllLinks(_) | Objects::Checked(_) => n,
            Objects::One { link, .. } => link,
        }
    }
}

/// The one evaluation behind every measure, checked at the door: the outboard pass over
/// `objects` (25)-(30), the values (26), (31) for every joint and, `with_gradients`,
/// every gradient (32)-(36) (for one object on link K only the joints j ≤ K move it,
/// (18)). `out.value[i-1]`, row i−1 of `out.gradient` for joint i.
///
/// ```
/// use faultline_composite::JointErrors;
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_measures::{measure, Measures, Objects, PathLength, Workspace};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("one", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
/// let frames = Frames::at(&chain, &[0.0]).unwrap();
/// let bob = Moments::from_inertial(2.0, Vector3::zeros(), Matrix3::zeros()); // 1 m from the axis
/// let errors = JointErrors::new(vec![0.5], vec![0.0]).unwrap();
/// let (mut ws, mut out) = (Workspace::new(1), Measures::new(1));
/// measure(&frames, Objects::One { link: 1, moments: &bob }, &PathLength, &errors, &mut ws, &mut out, true).unwrap();
/// assert!((out.value[0] - 2.0 * 0.25).abs() < 1e-15); // m · q̃² · r²
/// ```
pub fn measure(
    frames: &Frames,
    objects: Objects<'_>,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
    with_gradients: bool,
) -> Result<()> {
    objects.check(frames.dof())?;
    evaluate(frames, objects, objects.split(), phi, errors, ws, out, with_gradients)
}

/// [`measure`] for objects already checked; every pass reads `split` (the same objects
/// split for rotation, [`LinkMoments::split`]) where there is one.
#[allow(clippy::too_many_arguments)]
fn evaluate(
    frames: &Frames,
    objects: Objects<'_>,
    split: Option<&[SplitMoments]>,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
    with_gradients: bool,
) -> Result<()> {
    // The frames are checked by the outboard pass below, before anything indexes them.
    let n = frames.dof();
    // O(n) here; ∇q̃'s n² entries are not scanned up front: a non-finite one makes its
    // output row non-finite, which the row check below catches while the row is in cache.
    errors.check_values(n)?;
    ws.check(n)?;
    out.check(n)?;
    let bad = if with_gradients {
        let last = objects.last_moved(n);
        ws.phi.evaluate(phi, &frames.kinds, &errors.value, true);
        if n >= PARALLEL_FROM && gradient_threads() > 1 {
            match split {
                Some(split) => outboard_moments_split(frames, split, &mut ws.outboard)?,
                None => outboard_moments_of(frames, |k| objects.of_link(k), &mut ws.outboard)?,
            }
            gradients_from_outboard(frames, &ws.phi, errors, &ws.outboard, &mut ws.terms, last, out)
        } else {
            gradients_in_the_pass(
                frames,
                &objects,
                split,
                &ws.phi,
                errors,
                &mut ws.outboard,
                &mut ws.terms,
                last,
                out,
            )?
        }
    } else {
        match split {
            Some(split) => outboard_axial_moments_split(frames, split, &mut ws.axial)?,
            None => outboard_axial_moments_in_frames(frames, |k| objects.of_link(k), &mut ws.axial)?,
        }
        ws.phi.evaluate(phi, &frames.kinds, &errors.value, false);
        values_from_axial(&frames.kinds, &ws.phi.value, errors, &ws.axial, &mut out.value);
        first_non_finite(&out.value)
    };
    match bad {
        None => Ok(()),
        Some(i) => {
            // the precise input error if there is one, else the frames are to blame
            errors.check(n)?;
            Err(MeasuresError::NonFiniteResult { joint: i + 1 })
        }
    }
}

/// δ̂_i for all joints i in O(n): φ(q̃_i)·ẑ·I*ẑ for revolute i (26), q̃_i²·U_i for
/// prismatic i (31). `moments` has n + 1 entries, link k's at `[k]` in link frame k (the
/// base's at `[0]` is checked but moves with no joint): a slice, checked on every call, or
/// a [`LinkMoments`], checked once when made and kept split for rotation (~⅔ of the
/// rotation arithmetic; the same values to rounding). Fills `out.value`.
pub fn multi_object_measures<L: Links + ?Sized>(
    frames: &Frames,
    moments: &L,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    moments.check(frames.dof())?;
    evaluate(frames, Objects::AllLinks(moments.moments()), moments.split(), phi, errors, ws, out, false)
}

/// δ̂_i for all joints i at configuration `q` (rad or m per joint) straight from the chain,
/// with no [`Frames`]: the same values as [`multi_object_measures`] at `Frames::at(chain,
/// q)` (to rounding), from one backward pass in the joints' own frames
/// ([`faultline_composite::outboard_axial_moments`]) — the forward kinematics fused away.
/// Fills `out.value`; `out.gradient` is not touched.
///
/// ```
/// use faultline_composite::{JointErrors, LocalChain};
/// use faultline_kinematics::{dh_chain, DhLink};
/// use faultline_measures::{multi_object_measures_at, Measures, PathLength, Workspace};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = LocalChain::new(&dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap());
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let errors = JointErrors::new(vec![0.5, 0.5], vec![0.0; 4]).unwrap();
/// let (mut ws, mut out) = (Workspace::new(2), Measures::new(2));
/// multi_object_measures_at(&chain, &[0.0, 0.0], &[Moments::default(), bob, bob], &PathLength, &errors, &mut ws, &mut out).unwrap();
/// assert!((out.value[0] - 0.25 * 5.0).abs() < 1e-12); // q̃² (1² + 2²)
/// ```
pub fn multi_object_measures_at<L: Links + ?Sized>(
    chain: &LocalChain,
    q: &[f64],
    moments: &L,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    let n = chain.dof();
    errors.check_values(n)?;
    ws.check(n)?;
    out.check(n)?;
    outboard_axial_moments(chain, q, moments, &mut ws.axial)?;
    ws.phi.evaluate(phi, chain.kinds(), &errors.value, false);
    values_from_axial(chain.kinds(), &ws.phi.value, errors, &ws.axial, &mut out.value);
    match first_non_finite(&out.value) {
        None => Ok(()),
        Some(i) => Err(MeasuresError::NonFiniteResult { joint: i + 1 }),
    }
}

/// δ̂_i and ∇δ̂_i for all joints in O(n²) (32)-(36); `out.value` is filled too. `moments`
/// as for [`multi_object_measures`].
pub fn multi_object_gradients<L: Links + ?Sized>(
    frames: &Frames,
    moments: &L,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut Workspace,
    out: &mut Measures,
) -> Result<()> {
    moments.check(frames.dof())?;
    evaluate(frames, Objects::AllLinks(moments.moments()), moments.split(), phi, errors, ws, out, true)
}

/// Values from each joint's U_i and ẑ_i·I*_i ẑ_i: (26) and (31).
fn values_from_axial(
    kinds: &[JointKind],
    phi: &[f64],
    errors: &JointErrors,
    axial: &[AxialMoments],
    value: &mut [f64],
) {
    let joints = axial.iter().zip(kinds).zip(errors.value.iter().zip(phi));
    for (v, ((a, kind), (e, phi_e))) in value.iter_mut().zip(joints) {
        *v = joint_value(*kind, *phi_e, *e, a.about_axis, a.mass);
    }
}

/// One joint's δ̂ from its error `e`, φ(e) and links i..n's moment about its axis
/// (revolute, (26): φ(q̃)·ẑ·I*ẑ) or their mass (prismatic, (31): q̃²·U).
#[inline(always)]
fn joint_value(kind: JointKind, phi_e: f64, e: f64, about_axis: f64, mass: f64) -> f64 {
    match kind {
        JointKind::Revolute => phi_e * about_axis,
        JointKind::Prismatic => e * e * mass,
    }
}

/// Gradients from outboard quantities, for the joints j ≤ `last` that move anything
/// (`last` = n for δ̂, K for o_i(Ω_K)): (33)-(36), with (35) corrected (see below); fills
/// the values too. Returns the first joint (0-based) whose value or row is not finite.
///
/// For revolute i and j > i, with d = p_j − p_i and A = E − ẑ_i ẑ_iᵀ:
/// - revolute j: ∂(ẑ_i·I*_i ẑ_i)/∂q_j = 2[(ẑ_i × ẑ_j)·(I*_j ẑ_i) + dᵀA(ẑ_j × h*_j)] (34),
///   the first term being ẑ_iᵀ sym([ẑ_j]ₓ I*_j) ẑ_i;
/// - prismatic j: 2(h*_j + U_j d)ᵀ A ẑ_j. The paper's (35) prints only the U_j d term;
///   the h*_j term is needed whenever the outboard centroid is off joint j's axis point
///   (checked against finite differences in the tests).
///
/// Rows are independent: above [`PARALLEL_FROM`] joints (feature `parallel`) they are
/// computed on rayon's threads.
fn gradients_from_outboard(
    frames: &Frames,
    phi: &PhiValues,
    errors: &JointErrors,
    outboard: &[Outboard],
    terms: &mut JointTerms,
    last: usize,
    out: &mut Measures,
) -> Option<usize> {
    let n = frames.dof();
    let last = last.min(n);
    terms.fill(frames, outboard, 1, last);
    let pass = RowPass { frames, outboard, terms, last };
    #[cfg(feature = "parallel")]
    if n >= PARALLEL_FROM {
        use rayon::prelude::*;
        return out
            .gradient
            .par_chunks_mut(n)
            .zip(out.value.par_iter_mut())
            .enumerate()
            .filter_map(|(i, (row, value))| {
                let (e, dq) = (errors.value[i], errors.gradient_row(i));
                // each row compiled for the CPU's widest vector instructions
                let ok = vectorized(
                    #[inline(always)]
                    || pass.row(i, &outboard[i], e, phi.at(i), dq, row, value),
                );
                (!ok).then_some(i)
            })
            .min();
    }
    let rows = out.gradient.chunks_mut(n.max(1)).zip(out.value.iter_mut()).enumerate();
    // compiled for the CPU's widest vector instructions
    vectorized(
        #[inline(always)]
        || {
            let mut bad = None;
            for (i, (row, value)) in rows {
                if !pass.row(i, &outboard[i], errors.value[i], phi.at(i), errors.gradient_row(i), row, value)
                    && bad.is_none()
                {
                    bad = Some(i);
                }
            }
            bad
        },
    )
}

/// [`gradients_from_outboard`] one thread, each row computed as soon as the backward pass
/// has reached its joint (joint n's row first): row i reads joint i's outboard set and the
/// per-joint terms of the joints after it, all written by then, so the rows' work overlaps
/// the pass's serial chain of shifts instead of waiting for its end. The same arithmetic,
/// bit for bit. Returns the first joint (0-based) whose value or row is not finite.
#[allow(clippy::too_many_arguments)]
fn gradients_in_the_pass(
    frames: &Frames,
    objects: &Objects<'_>,
    split: Option<&[SplitMoments]>,
    phi: &PhiValues,
    errors: &JointErrors,
    outboard: &mut [Outboard],
    terms: &mut JointTerms,
    last: usize,
    out: &mut Measures,
) -> Result<Option<usize>> {
    // the frames' shape before `choose_layout` and the closure index them (the pass would
    // check it too, but only once it starts)
    check::frames(frames)?;
    let n = frames.dof();
    let last = last.min(n);
    terms.choose_layout(frames, last);
    let mut bad = None;
    // every length is n (or n²), checked at the door: sliced once, not per row
    let (error, error_gradient) = (&errors.value[..n], &errors.gradient[..n * n]);
    let (phi_value, phi_derivative) = (&phi.value[..n], &phi.derivative[..n]);
    let (value, gradient) = (&mut out.value[..n], &mut out.gradient[..n * n]);
    let outboard = &mut outboard[..n];
    let prismatic = frames.kinds.contains(&JointKind::Prismatic);
    // inlined into the pass, and compiled for its vector instructions
    let visit = {
        #[inline(always)]
        |i: usize, ob: &Outboard| {
            // only a prismatic joint's pair term reads another joint's set
            if prismatic {
                outboard[i] = *ob;
            }
            if i >= 1 && i < last {
                terms.fill_joint(frames, ob, i);
            }
            let pass = RowPass { frames, outboard, terms, last };
            let (row, dq) = (&mut gradient[i * n..(i + 1) * n], &error_gradient[i * n..(i + 1) * n]);
            if !pass.row(i, ob, error[i], (phi_value[i], phi_derivative[i]), dq, row, &mut value[i]) {
                // joint n first: the last one found is the first joint
                bad = Some(i);
            }
        }
    };
    match split {
        Some(split) => outboard_moments_each_split(frames, split, visit)?,
        None => outboard_moments_each(frames, |k| objects.of_link(k), visit)?,
    }
    Ok(bad)
}

/// δ̂_i and ∇δ̂_i of one joint (`index` 0..n, joint index+1) in O(n) time and memory — no
/// n × n matrix anywhere, for chains where only one failure is anticipated: its error
/// `error` = q̃_i and gradient `error_gradient` = ∇q̃_i (n entries, e.g. from
/// `FreeSwinging::settle_one`), `moments` as for [`multi_object_gradients`]. Fills `row`
/// (n entries) and returns δ̂_i; equals row i of the all-joint pass (tested).
///
/// ```
/// use faultline_kinematics::{dh_chain, DhLink, Frames};
/// use faultline_measures::{multi_object_gradient_row, PathLength, Workspace};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
/// let frames = Frames::at(&chain, &[0.0, 0.0]).unwrap();
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let (mut ws, mut row) = (Workspace::new(2), [0.0; 2]);
/// let d1 = multi_object_gradient_row(&frames, &[Moments::default(), bob, bob], &PathLength, 0, 1.0, &[0.0; 2], &mut ws, &mut row).unwrap();
/// assert!((d1 - 5.0).abs() < 1e-12); // 1² + 2²
/// ```
#[allow(clippy::too_many_arguments)]
pub fn multi_object_gradient_row<L: Links + ?Sized>(
    frames: &Frames,
    moments: &L,
    phi: &dyn Phi,
    index: usize,
    error: f64,
    error_gradient: &[f64],
    ws: &mut Workspace,
    row: &mut [f64],
) -> Result<f64> {
    let n = frames.dof();
    check::joint_index(index, n)?;
    check::length(Input::JointErrorGradient, n, error_gradient.len())?;
    check::length(Input::MeasureGradients, n, row.len())?;
    check::finite(Quantity::JointError, &[error], None)?;
    ws.check(n)?;
    // checks the moments, and rotates a LinkMoments' split as the all-joint pass does
    outboard_moments(frames, moments, &mut ws.outboard)?;
    ws.terms.fill(frames, &ws.outboard, index + 1, n);
    let pass = RowPass { frames, outboard: &ws.outboard, terms: &ws.terms, last: n };
    let mut value = 0.0;
    let own = &ws.outboard[index];
    let phi_q = phi.value_and_derivative(error);
    // compiled for the CPU's widest vector instructions
    let ok = vectorized(
        #[inline(always)]
        || pass.row(index, own, error, phi_q, error_gradient, row, &mut value),
    );
    if !ok {
        check::finite(Quantity::JointErrorGradient, error_gradient, None)?;
        return Err(MeasuresError::NonFiniteResult { joint: index + 1 });
    }
    Ok(value)
}

/// The joint count from which the gradient rows run in parallel (feature `parallel`),
/// chosen on 2 cores with `benches/peers`' `parallel-rows`: since the rows got twice as
/// fast (session 11) two threads gain nothing below ~160 joints (docs/performance.md).
pub const PARALLEL_FROM: usize = 200;

/// Threads the gradient rows of a chain of [`PARALLEL_FROM`] joints or more run on: rayon's
/// global pool (`RAYON_NUM_THREADS`, else one per core), 1 without the feature `parallel`.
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

/// What every gradient row reads.
struct RowPass<'a> {
    frames: &'a Frames,
    outboard: &'a [Outboard],
    terms: &'a JointTerms,
    last: usize,
}

impl RowPass<'_> {
    /// δ̂_i into `value` and ∇δ̂_i into `row` (n entries) for joint error q = q̃_i, with
    /// φ(q) and φ′(q) `phi_q` and gradient `dq` = ∇q̃_i, and `own` joint i's outboard set;
    /// whether all are finite. Inlined into the pass that calls it, so that it is compiled
    /// for the pass's vector instructions.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn row(
        &self,
        i: usize,
        own: &Outboard,
        q: f64,
        phi_q: (f64, f64),
        dq: &[f64],
        row: &mut [f64],
        value: &mut f64,
    ) -> bool {
        let RowPass { frames, terms, last, .. } = *self;
        match frames.kinds[i] {
            JointKind::Prismatic => {
                *value = q * q * own.mass;
                let c = 2.0 * own.mass * q;
                for (g, d) in row.iter_mut().zip(dq) {
                    *g = c * d;
                }
            }
            JointKind::Revolute => {
                let zi: Vector3<f64> = frames.axes[i].direction.into_inner();
                let pi = frames.axes[i].point.coords;
                let g_i = own.about_axis(&zi);
                let (phi_i, dphi_i) = phi_q;
                *value = phi_i * g_i;
                let c = dphi_i * g_i;
                // the pair terms j > i, added to c·∂q̃_i/∂q_j in one pass over the row
                let pairs = phi_i != 0.0 && i + 1 < last;
                let own_part = if pairs { i + 1 } else { row.len() };
                for (g, d) in row[..own_part].iter_mut().zip(dq) {
                    *g = c * d;
                }
                if pairs {
                    if terms.columns {
                        let a = pair_row(&zi, &(pi - terms.origin), 2.0 * phi_i);
                        revolute_pairs(terms, i + 1, &a, c, &dq[i + 1..last], &mut row[i + 1..last]);
                    } else {
                        self.pairs(i, &zi, &pi, 2.0 * phi_i, c, dq, row);
                    }
                    for (g, d) in row[last..].iter_mut().zip(&dq[last..]) {
                        *g = c * d;
                    }
                }
            }
        }
        check::all_finite(row) & value.is_finite()
    }

    /// Row i's entries j > i, c·∂q̃_i/∂q_j plus the pair terms (34), from the per-joint
    /// records, each joint by its kind, in the factored form (`two_phi` = 2φ(q̃_i)).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn pairs(
        &self,
        i: usize,
        zi: &Vector3<f64>,
        pi: &Vector3<f64>,
        two_phi: f64,
        c: f64,
        dq: &[f64],
        row: &mut [f64],
    ) {
        let RowPass { frames, outboard, terms, last, .. } = *self;
        let (x, y, z) = (zi.x, zi.y, zi.z);
        let quad = [x * x, y * y, z * z, 2.0 * x * y, 2.0 * x * z, 2.0 * y * z];
        let later = (i + 1)..last;
        let joints = frames.axes[later.clone()].iter().zip(&frames.kinds[later.clone()]);
        let with = joints.zip(&terms.records[later.clone()]).zip(&outboard[later.clone()]);
        for ((g, d), (((axis, kind), t), ob)) in row[later.clone()].iter_mut().zip(&dq[later]).zip(with) {
            let pj = axis.point.coords;
            let dg = match kind {
                JointKind::Revolute => {
                    let s = &t.s;
                    let form = s[0] * quad[0]
                        + s[1] * quad[1]
                        + s[2] * quad[2]
                        + s[3] * quad[3]
                        + s[4] * quad[4]
                        + s[5] * quad[5];
                    // d = p_j − p_i first: p_j·w − p_i·w would cancel |p|/|d| digits
                    let d = pj - pi;
                    form + d.dot(&t.w) - d.dot(zi) * zi.dot(&t.w)
                }
                JointKind::Prismatic => {
                    // (h*_j + U_j d)ᵀ A ẑ_j
                    let zj: Vector3<f64> = axis.direction.into_inner();
                    let w = ob.first_moment + (pj - pi) * ob.mass;
                    w.dot(&zj) - w.dot(zi) * zi.dot(&zj)
                }
            };
            *g = c * d + two_phi * dg;
        }
    }
}

/// Row i's entries for revolute joints j = `from..` (as many as `row` holds, `row` and `dq`
/// starting at joint `from`): c·∂q̃_i/∂q_j + a·b_j from the columns of `terms`, a = 2φ·a_i
/// ([`PAIR_TERMS`]), over contiguous slices of one length (no bounds checks, two joints
/// per SSE2 instruction or four with AVX2, and the nine constants of a stay in registers).
#[inline(never)]
fn revolute_pairs(
    terms: &JointTerms,
    from: usize,
    a: &[f64; PAIR_TERMS],
    c: f64,
    dq: &[f64],
    row: &mut [f64],
) {
    let m = row.len().min(dq.len()).min(terms.n.saturating_sub(from));
    let (n, base) = (terms.n, &terms.cols[from..]);
    let col = |k: usize| &base[k * n..k * n + m];
    let (b0, b1, b2, b3, b4) = (col(0), col(1), col(2), col(3), col(4));
    let (b5, b6, b7, b8) = (col(5), col(6), col(7), col(8));
    let (row, dq) = (&mut row[..m], &dq[..m]);
    // compiled for the CPU's widest vector instructions (four joints per instruction with AVX2)
    vectorized(
        #[inline(always)]
        || {
            for k in 0..m {
                let pair = pair_product(a, [b0[k], b1[k], b2[k], b3[k], b4[k], b5[k], b6[k], b7[k], b8[k]]);
                row[k] = c * dq[k] + pair;
            }
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::EuclideanDistance;
    use faultline_kinematics::{dh_chain, DhLink};

    /// Regression (review of c899fe7): with positions from joint 1's axis point, the rows
    /// near the far end of a long stretched arm — the smallest entries — differed from the
    /// factored form by 1.2·10⁻¹¹ of their own largest entry, 22× what FK's rounding alone
    /// moves them (the base turned). From the far end's axis point they stay within it.
    #[test]
    fn the_column_layout_is_as_accurate_per_row_as_fk_allows() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        // 400 links of 5 cm, nearly straight: 20 m of reach, |p̄|/|d| up to 400
        let n = 400;
        let links: Vec<DhLink> = (0..n).map(|_| DhLink::revolute(0.05, 0.0, 0.2 * next())).collect();
        let q: Vec<f64> = (0..n).map(|_| 0.05 * next()).collect();
        let moments: Vec<Moments> = (0..=n)
            .map(|_| {
                let com = Vector3::new(next(), next(), next()) * 0.05;
                let inertia = nalgebra::Matrix3::from_diagonal(&Vector3::new(0.2, 0.3, 0.4)) * 0.0025;
                Moments::from_inertial(1.0 + next().abs(), com, inertia)
            })
            .collect();
        let errors = JointErrors::new(vec![0.3; n], vec![0.0; n * n]).unwrap();
        let gradients = |turn: Vector3<f64>, columns: bool| {
            let chain = dh_chain("stretched", &links)
                .unwrap()
                .with_base(nalgebra::Isometry3::new(Vector3::zeros(), turn));
            let frames = Frames::at(&chain, &q).unwrap();
            let (mut ws, mut out) = (Workspace::new(n), Measures::new(n));
            if !columns {
                ws.terms.columns_from = usize::MAX;
            }
            multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut out)
                .unwrap();
            assert_eq!(ws.terms.columns, columns);
            out
        };
        // the largest difference of two gradients relative to each row's own largest entry
        let per_row = |a: &Measures, b: &Measures| {
            (0..n).fold(0.0f64, |worst, i| {
                let (ra, rb) = (a.gradient_row(i), b.gradient_row(i));
                let scale = rb.iter().fold(0.0f64, |m, g| m.max(g.abs()));
                ra.iter()
                    .zip(rb)
                    .fold(worst, |w, (x, y)| if scale > 0.0 { w.max((x - y).abs() / scale) } else { w })
            })
        };
        let records = gradients(Vector3::zeros(), false);
        let fk_rounding = per_row(&gradients(Vector3::new(0.3, -0.2, 0.1), false), &records);
        let layouts = per_row(&gradients(Vector3::zeros(), true), &records);
        eprintln!("per row: FK's rounding (base turned) {fk_rounding:.2e}, columns vs records {layouts:.2e}");
        // 5.4e-13 and 1.8e-13 measured (1.2e-11 with r at joint 1)
        assert!(
            layouts <= fk_rounding,
            "columns differ by {layouts:e} per row, FK's rounding {fk_rounding:e}"
        );
    }

    /// The column layout (all-revolute chains from `COLUMNS_FROM` pairs, the expanded pair
    /// product) and the per-joint records (the factored form) give the same gradients to
    /// rounding (a few ε of the largest entry), with the robot standing near and far from
    /// the world origin: two ways of
    /// writing (34), each the other's oracle (both are also checked against finite
    /// differences in tests/multi.rs).
    #[test]
    fn the_two_term_layouts_agree_to_rounding() {
        let n = 3 * COLUMNS_FROM;
        let links: Vec<DhLink> = (0..n)
            .map(|i| DhLink::revolute(0.1 + 0.01 * (i % 5) as f64, 0.04 * (i % 3) as f64, 0.7 * i as f64))
            .collect();
        let q: Vec<f64> = (0..n).map(|i| (0.3 * i as f64).cos()).collect();
        let bob = Moments::from_inertial(
            1.5,
            Vector3::new(0.02, -0.01, 0.03),
            nalgebra::Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.03)),
        );
        let moments = vec![bob; n + 1];
        // ∇q̃ = 0: every entry is its pair terms alone
        let errors = JointErrors::new(vec![0.1; n], vec![0.0; n * n]).unwrap();
        let mut worst = 0.0f64;
        for offset in [Vector3::zeros(), Vector3::new(40.0, -25.0, 10.0)] {
            let base = nalgebra::Isometry3::new(offset, Vector3::new(0.3, -0.2, 0.1));
            let chain = dh_chain("long", &links).unwrap().with_base(base);
            let frames = Frames::at(&chain, &q).unwrap();
            let (mut ws, mut columns) = (Workspace::new(n), Measures::new(n));
            multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut columns)
                .unwrap();
            assert!(ws.terms.columns);
            let mut records = Measures::new(n);
            ws.terms.columns_from = usize::MAX;
            multi_object_gradients(&frames, &moments, &EuclideanDistance, &errors, &mut ws, &mut records)
                .unwrap();
            assert!(!ws.terms.columns);
            assert_eq!(columns.value, records.value);
            let scale = records.gradient.iter().fold(0.0f64, |m, g| m.max(g.abs()));
            let differ = columns.gradient.iter().zip(&records.gradient).filter(|(a, b)| a != b).count();
            for (a, b) in columns.gradient.iter().zip(&records.gradient) {
                worst = worst.max((a - b).abs() / scale);
            }
            eprintln!("offset {offset:?}: {differ} of {} entries differ, worst {worst:.1e}", n * n);
            // the pair terms' own rounding (not the c·∂q̃/∂q part) differs between the forms
            assert!(differ > 0, "the two layouts are meant to use different forms");
        }
        // 7.8e-16 measured (1.9e-15 with r at joint 1); 1.4e-14 at the 40 m offset with
        // positions from the world origin
        assert!(worst <= 4e-15, "the layouts differ by {worst:e} of the largest entry");
    }
}
