//! The outboard moments about each joint's own axis, straight from q: the backward pass of
//! `outboard` run in the joints' own frames (Pinocchio's `crba`: each
//! child's composite moments carried into its parent's frame by the constant joint
//! placement and the joint's motion), with no forward kinematics at all.
//!
//! What the values of the multi-object measure (26), (31) read of links i..n is U_i and
//! ẑ_i·I*_i ẑ_i, and neither depends on where joint i sits in the world. In a frame whose z
//! is joint i's axis and whose origin is on it, ẑ·I*ẑ is one entry, a revolute joint's
//! motion is a turn about z (≈ 20 flops on the six entries of a symmetric tensor, against
//! ≈ 75 for a world rotation R I Rᵀ), and a URDF's constant joint placements, whose `rpy`
//! are nearly always multiples of 90°, are signed permutations: no arithmetic at all.

use faultline_kinematics::vector::vectorized;
use faultline_kinematics::{Chain, JointKind};
use faultline_moments::Moments;
use nalgebra::{Isometry3, Matrix3, Quaternion, UnitQuaternion, Vector3};

use crate::check::{self, Input, Quantity, Result};
use crate::links::Links;
use crate::quantities::AxialMoments;
use crate::sym::Sym;

/// A chain's constant joint placements, each in the previous joint's own frame: the
/// constant model of [`outboard_axial_moments`](crate::outboard_axial_moments), made once per chain (Pinocchio's
/// `Model::jointPlacements`). Made from a [`Chain`] and not updated with it: remake it if
/// the chain is edited.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalChain {
    joints: Vec<LocalJoint>,
    kinds: Vec<JointKind>,
}

/// Joint i's constant data. Its frame G_i is the joint frame after the joint's motion,
/// turned so that z is the axis; J_i is the same frame before the motion; F_i is link i's
/// frame. Each set of moments is carried F_i → G_i → J_i → F_{i-1}: one placement on each
/// side of the motion, one of which is the identity for a z axis (a URDF's `after`, a
/// D-H joint's `before`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct LocalJoint {
    /// F_i into G_i (the turned `after`⁻¹ side): links i..n, link i's moments added in F_i.
    to_joint: Rigid,
    /// J_i into F_{i-1} (the `before` side; the identity for joint 1, never read).
    to_link: Rigid,
}

/// Entries within this of 0 or ±1 make a rotation a signed permutation: URDF's `rpy` of
/// ±π/2 gives cos = 6.1·10⁻¹⁷, not 0, and a product of a few such rotations ~10⁻¹⁶.
const SNAP: f64 = 16.0 * f64::EPSILON;

/// A constant rotation R, as the pass applies it to a set of moments.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Turn {
    /// R = E.
    Identity,
    /// Row a of R is s_a e_π(a): (R I Rᵀ)_ab = s_a s_b I_π(a)π(b) and (R h)_a = s_a h_π(a);
    /// the signed permutation numbered [`signed_permutation`]'s way (0..48).
    Permutation(u8),
    /// Any other rotation.
    General(Matrix3<f64>),
}

/// The six orderings π of (0, 1, 2), in the order of [`signed_permutation`]'s numbers.
const ORDERS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// Which of the six entries (xx, yy, zz, xy, xz, yz) holds (a, b) of a symmetric matrix.
const ENTRY: [[usize; 3]; 3] = [[0, 3, 4], [3, 1, 5], [4, 5, 2]];

/// Signed permutation number `code` (0..48): π = `ORDERS[code / 8]` and s_a = −1 where
/// bit a of `code % 8` is set.
const fn signed_permutation(code: usize) -> ([usize; 3], [f64; 3]) {
    const fn sign(code: usize, bit: usize) -> f64 {
        if (code >> bit) & 1 == 1 {
            -1.0
        } else {
            1.0
        }
    }
    (ORDERS[code / 8], [sign(code, 0), sign(code, 1), sign(code, 2)])
}

/// Signed permutation `CODE` as compile-time constants, so that its application is a fixed
/// shuffle of registers with a few sign flips (LLVM folds the products by ±1): a gather
/// through memory with run-time indices costs several times as much per placement.
struct Shuffle<const CODE: usize>;

impl<const CODE: usize> Shuffle<CODE> {
    const ORDER: [usize; 3] = signed_permutation(CODE).0;
    const SIGN: [f64; 3] = signed_permutation(CODE).1;

    #[inline(always)]
    fn apply(s: &mut Sym) {
        let (p, g) = (Self::ORDER, Self::SIGN);
        let (i, h) = (s.i, s.h);
        let e = |a: usize, b: usize| (g[a] * g[b]) * i[ENTRY[p[a]][p[b]]];
        s.i = [e(0, 0), e(1, 1), e(2, 2), e(0, 1), e(0, 2), e(1, 2)];
        s.h = Vector3::new(g[0] * h[p[0]], g[1] * h[p[1]], g[2] * h[p[2]]);
    }
}

/// Applies signed permutation `code` (0..48) to `s`: h → R h, I → R I Rᵀ.
#[inline(always)]
fn permute(code: u8, s: &mut Sym) {
    macro_rules! arms {
        ($($k:literal)*) => {
            match code {
                $($k => Shuffle::<$k>::apply(s),)*
                _ => Shuffle::<47>::apply(s),
            }
        };
    }
    arms!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23
          24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46)
}

impl Turn {
    /// `r` as a signed permutation if every entry is within [`SNAP`] of 0 or ±1 (and taken
    /// as exactly that), else as it is.
    fn of(r: &Matrix3<f64>) -> Turn {
        let mut column = [0usize; 3];
        let mut sign = [1.0f64; 3];
        for a in 0..3 {
            let ones: Vec<usize> = (0..3).filter(|&b| (r[(a, b)].abs() - 1.0).abs() <= SNAP).collect();
            let zeros = (0..3).filter(|&b| r[(a, b)].abs() <= SNAP).count();
            if ones.len() != 1 || zeros != 2 {
                return Turn::General(*r);
            }
            column[a] = ones[0];
            sign[a] = r[(a, ones[0])].signum();
        }
        if column == [0, 1, 2] && sign == [1.0; 3] {
            return Turn::Identity;
        }
        // (a rotation's rows have their ones in different columns; anything else stays general)
        let Some(order) = ORDERS.iter().position(|o| *o == column) else {
            return Turn::General(*r);
        };
        let negated = (0..3).filter(|&a| sign[a] < 0.0).map(|a| 1 << a).sum::<usize>();
        Turn::Permutation((8 * order + negated) as u8)
    }

    /// `s` turned: h → R h, I → R I Rᵀ.
    #[inline(always)]
    fn apply(&self, s: &mut Sym) {
        match self {
            Turn::Identity => {}
            Turn::Permutation(code) => permute(*code, s),
            Turn::General(r) => *s = Sym::rotated(r, s.mass, &s.h, &s.inertia()),
        }
    }
}

/// A constant rigid placement x ↦ R x + t of one frame in another.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Rigid {
    turn: Turn,
    /// t, m: the placed frame's origin in the other frame (`None` for the origin itself).
    offset: Option<Vector3<f64>>,
}

impl Rigid {
    fn of(iso: &Isometry3<f64>) -> Rigid {
        let t = iso.translation.vector;
        Rigid {
            turn: Turn::of(iso.rotation.to_rotation_matrix().matrix()),
            offset: (t != Vector3::zeros()).then_some(t),
        }
    }

    /// `s`, given in the placed frame about its origin, in the other frame about that
    /// frame's origin.
    #[inline(always)]
    fn apply(&self, s: &mut Sym) {
        self.turn.apply(s);
        if let Some(t) = &self.offset {
            s.shift(t);
        }
    }
}

/// A rotation taking z to unit `a` (the joint frame turned so that z is the axis), accurate
/// for every direction: the half-way quaternion (1 + z·a, z × a), normalised, for a_z ≥ 0,
/// and for a_z < 0 the one from −z, after a half turn about x. (nalgebra's
/// `rotation_between` goes through acos(z·a), which returns the identity for an axis within
/// ~10⁻⁸ rad of z — off by that angle.)
fn z_to(a: &Vector3<f64>) -> UnitQuaternion<f64> {
    if a.z >= 0.0 {
        UnitQuaternion::from_quaternion(Quaternion::new(1.0 + a.z, -a.y, a.x, 0.0))
    } else {
        let from_minus_z = UnitQuaternion::from_quaternion(Quaternion::new(1.0 - a.z, a.y, -a.x, 0.0));
        from_minus_z * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    }
}

/// `acc` (about the origin, in G) in J, where G = J turned by q about z, given as
/// `(s, c)` = (sin q, cos q): x_J = R_z(q) x_G. With a = (xx + yy)/2, b = (xx − yy)/2 and the double angle
/// (c₂, s₂): xx' = a + b c₂ − xy s₂, yy' = a − b c₂ + xy s₂, xy' = b s₂ + xy c₂.
#[inline(always)]
fn turn_z(acc: &mut Sym, (s, c): (f64, f64)) {
    let [xx, yy, zz, xy, xz, yz] = acc.i;
    let (c2, s2) = (c * c - s * s, 2.0 * s * c);
    let (a, b) = (0.5 * (xx + yy), 0.5 * (xx - yy));
    let (bc, xs) = (b * c2, xy * s2);
    acc.i = [a + bc - xs, a - bc + xs, zz, b * s2 + xy * c2, c * xz - s * yz, s * xz + c * yz];
    let h = acc.h;
    acc.h = Vector3::new(c * h.x - s * h.y, s * h.x + c * h.y, h.z);
}

impl LocalChain {
    /// The constant placements of `chain`'s joints, each in the previous joint's frame.
    ///
    /// ```
    /// use faultline_composite::LocalChain;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    /// assert_eq!(LocalChain::new(&chain).dof(), 2);
    /// ```
    pub fn new(chain: &Chain) -> LocalChain {
        let turned: Vec<Isometry3<f64>> = chain
            .joints
            .iter()
            .map(|j| Isometry3::from_parts(Default::default(), z_to(&j.axis.into_inner())))
            .collect();
        let joints = chain
            .joints
            .iter()
            .zip(&turned)
            .enumerate()
            .map(|(i, (j, w))| LocalJoint {
                to_joint: Rigid::of(&(w.inverse() * j.after)),
                to_link: Rigid::of(&if i == 0 { Isometry3::identity() } else { j.before * w }),
            })
            .collect();
        LocalChain { joints, kinds: chain.joints.iter().map(|j| j.kind).collect() }
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The joint kinds, joint i's at `[i-1]`.
    pub fn kinds(&self) -> &[JointKind] {
        &self.kinds
    }

    /// How many of the constant placements (each link frame in its joint's frame, each
    /// joint frame after the first in the previous link's: 2n − 1 for n ≥ 1) are signed
    /// permutations or the identity, the cases that cost no rotation arithmetic.
    pub fn permutations(&self) -> usize {
        let cheap = |r: &Rigid| !matches!(r.turn, Turn::General(_));
        self.joints.iter().map(|j| cheap(&j.to_joint) as usize).sum::<usize>()
            + self.joints.iter().skip(1).map(|j| cheap(&j.to_link) as usize).sum::<usize>()
    }
}

/// Fills `out[i-1]` with U_i and ẑ_i·I*_i ẑ_i of links i..n (27), (26) for every joint i at
/// configuration `q` (rad or m per joint), in O(n) and without forward kinematics: the
/// backward pass of [`outboard_moments`](crate::outboard_moments) in the joints' own frames,
/// the same numbers as [`outboard_axial_moments`](crate::outboard_axial_moments) at
/// `Frames::at(chain, q)` to rounding. `links` holds link k's moments in link frame k (n + 1
/// entries for a slice, the base's at `[0]` checked but not read): a slice is checked here,
/// a [`LinkMoments`](crate::LinkMoments) was checked once when made. Checks q (n finite
/// values of at most 10⁶ rad or m), the moments and `out`'s length.
///
/// ```
/// use faultline_composite::{outboard_axial_moments_from_q, AxialMoments, LocalChain};
/// use faultline_kinematics::{dh_chain, DhLink};
/// use faultline_moments::Moments;
/// use nalgebra::{Matrix3, Vector3};
/// let chain = LocalChain::new(&dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap());
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let mut out = [AxialMoments::ZERO; 2];
/// outboard_axial_moments_from_q(&chain, &[0.3, 0.0], &[Moments::default(), bob, bob], &mut out).unwrap();
/// assert_eq!(out[0].mass, 2.0);
/// assert!((out[0].about_axis - 5.0).abs() < 1e-12); // 1² + 2²: the bobs 1 m and 2 m out
/// assert!((out[1].about_axis - 1.0).abs() < 1e-12);
/// ```
pub fn outboard_axial_moments_from_q<L: Links + ?Sized>(
    chain: &LocalChain,
    q: &[f64],
    links: &L,
    out: &mut [AxialMoments],
) -> Result<()> {
    let n = chain.dof();
    check::length(Input::Configuration, n, q.len())?;
    // finite and within ±10⁶ (rad or m), as forward kinematics requires of q
    check::bounded(Quantity::JointValue, q)?;
    links.check(n)?;
    check::length(Input::Outboard, n, out.len())?;
    // compiled for the CPU's widest vector instructions, `link` with it
    vectorized(
        #[inline(always)]
        || local_pass(chain, q, |k| links.link(k), out),
    );
    Ok(())
}

/// [`outboard_axial_moments_from_q`]'s loop, for lengths checked.
#[inline(always)]
fn local_pass<'a>(
    chain: &LocalChain,
    q: &[f64],
    link: impl Fn(usize) -> Option<&'a Moments>,
    out: &mut [AxialMoments],
) {
    // at the top of each step (joint i + 1, 0-based i): the links after it, in its link's
    // frame F_{i+1}, about that frame's origin
    let mut acc = Sym::ZERO;
    let joints = chain.joints.iter().zip(&chain.kinds);
    for (i, ((joint, kind), (&qi, slot))) in joints.zip(q.iter().zip(out.iter_mut())).enumerate().rev() {
        if let Some(m) = link(i + 1) {
            acc.add(&Sym::of_moments(m));
        }
        // with its own link: in the joint's turned frame G_{i+1}, about its origin (on the axis)
        joint.to_joint.apply(&mut acc);
        *slot = AxialMoments { mass: acc.mass, about_axis: acc.i[2] };
        if i > 0 {
            // into J_{i+1} by the joint's motion, then into F_i by its constant placement
            match kind {
                JointKind::Revolute => {
                    // from the half angle, which needs no argument reduction for |q| < π/2
                    let (s, c) = libm::sincos(0.5 * qi);
                    turn_z(&mut acc, (2.0 * s * c, (c - s) * (c + s)))
                }
                JointKind::Prismatic => acc.shift(&Vector3::new(0.0, 0.0, qi)),
            }
            joint.to_link.apply(&mut acc);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every one of the 48 signed permutations is recognised as itself, and its compiled
    /// shuffle gives exactly what the general rotation R h, R I Rᵀ gives for that matrix
    /// (products by 0 and ±1 are exact, so the two agree bit for bit).
    #[test]
    fn each_signed_permutation_shuffles_as_its_matrix_rotates() {
        let s = Sym { mass: 2.5, h: Vector3::new(0.3, -1.7, 0.9), i: [1.1, 2.3, 3.7, 0.13, -0.29, 0.41] };
        for code in 0..48 {
            let (order, sign) = signed_permutation(code);
            let r = Matrix3::from_fn(|a, b| if b == order[a] { sign[a] } else { 0.0 });
            let turn = Turn::of(&r);
            let expected = if code == 0 { Turn::Identity } else { Turn::Permutation(code as u8) };
            assert_eq!(turn, expected, "code {code}, R = {r}");
            let mut shuffled = s;
            turn.apply(&mut shuffled);
            let rotated = Sym::rotated(&r, s.mass, &s.h, &s.inertia());
            assert_eq!(shuffled.h, rotated.h, "code {code}");
            assert_eq!(shuffled.i, rotated.i, "code {code}");
        }
    }
}
