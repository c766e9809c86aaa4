//! The input checks shared by every analysis crate: lengths, finiteness, bounds, joint and
//! link indices, and the consistency of a [`Frames`](faultline_kinematics::Frames) value — each once, each returning a
//! typed [`InputError`] that names the joint or link (numbered 1..n) and the input.

use faultline_kinematics::Frames;
use faultline_moments::Moments;

/// Which input a length check is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Input {
    /// The joint errors q̃ (n values).
    JointErrors,
    /// The joint-error gradient ∇q̃ (n × n values).
    JointErrorGradient,
    /// The link moments (n + 1: the base, then links 1..n).
    LinkMoments,
    /// An output array of outboard quantities (n).
    Outboard,
    /// A measures output's values (n).
    MeasureValues,
    /// A measures output's gradients (n × n).
    MeasureGradients,
    /// Scratch memory (a measure's or failure model's) made for another chain.
    Scratch,
    /// Weights over the joints (n).
    Weights,
    /// An output gradient over q (n).
    Gradient,
    /// The configuration q of a [`Frames`] value (n).
    FramesQ,
    /// The joint kinds of a [`Frames`] value (n).
    FramesKinds,
    /// The link poses of a [`Frames`] value (n + 1).
    FramesPoses,
    /// Per-joint values such as calibration bounds or locked values (n).
    JointValues,
    /// A configuration q (n).
    Configuration,
}

impl std::fmt::Display for Input {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Input::JointErrors => "joint errors",
            Input::JointErrorGradient => "joint-error gradient",
            Input::LinkMoments => "link moments (base and links 1..n)",
            Input::Outboard => "outboard output",
            Input::MeasureValues => "measures output",
            Input::MeasureGradients => "measures gradient output",
            Input::Scratch => "scratch memory",
            Input::Weights => "weights",
            Input::Gradient => "gradient output",
            Input::FramesQ => "frames (q)",
            Input::FramesKinds => "frames (kinds)",
            Input::FramesPoses => "frames (link poses)",
            Input::JointValues => "per-joint values",
            Input::Configuration => "configuration",
        })
    }
}

/// Which per-joint quantity a value check is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Quantity {
    /// A joint error q̃_i.
    JointError,
    /// An entry ∂q̃_i/∂q_j of the joint-error gradient.
    JointErrorGradient,
    /// A calibration bound (rad or m).
    CalibrationBound,
    /// A locked joint's value (rad or m).
    LockedValue,
    /// A cost weight.
    Weight,
    /// A joint value q_i (rad or m).
    JointValue,
}

impl std::fmt::Display for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Quantity::JointError => "joint error",
            Quantity::JointErrorGradient => "joint-error gradient",
            Quantity::CalibrationBound => "calibration bound",
            Quantity::LockedValue => "locked value",
            Quantity::Weight => "weight",
            Quantity::JointValue => "joint value q",
        })
    }
}

/// Bad input to an analysis routine; every variant names the input and the joint or link.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InputError {
    /// An input has the wrong number of entries for the chain.
    #[error("{input} has {got} entries but the chain needs {expected}")]
    WrongLength {
        /// Which input.
        input: Input,
        /// Entries needed.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A value is NaN or infinite.
    #[error("joint {joint}: {quantity} is not finite ({value})")]
    NonFinite {
        /// Which quantity.
        quantity: Quantity,
        /// The joint it belongs to, numbered 1..n (for a gradient entry, its row).
        joint: usize,
        /// The value.
        value: f64,
    },
    /// A value that is a magnitude is negative.
    #[error("joint {joint}: {quantity} {value} is negative (it is a magnitude)")]
    Negative {
        /// Which quantity.
        quantity: Quantity,
        /// The joint, numbered 1..n.
        joint: usize,
        /// The value.
        value: f64,
    },
    /// A joint value (a calibration bound, a locked value) beyond [`MAX_JOINT_VALUE`]:
    /// φ and the measures of it would overflow.
    #[error("{quantity} of joint {joint} is {value:e}, beyond the limit {limit:e} (rad or m)")]
    TooLarge {
        /// Which quantity.
        quantity: Quantity,
        /// The joint, numbered 1..n.
        joint: usize,
        /// The value.
        value: f64,
        /// The limit, [`MAX_JOINT_VALUE`].
        limit: f64,
    },
    /// A joint index (a slice position, 0..n) is out of range.
    #[error("joint index {index} is out of range: the chain has joints 1..={n} at indices 0..{n}")]
    JointIndexOutOfRange {
        /// The index given.
        index: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A link index (0 the base, k for link k) is out of range.
    #[error("link {link} does not exist (links are 0..={n}, 0 the base)")]
    LinkOutOfRange {
        /// The link asked for.
        link: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// A link's moments are not finite.
    #[error("link {link}: moments are not finite")]
    NonFiniteMoments {
        /// The link, 0 (base) ..= n.
        link: usize,
    },
}

/// Shorthand for the checks' results.
pub type Result<T> = std::result::Result<T, InputError>;

/// `got == expected`, or [`InputError::WrongLength`] for `input`.
///
/// ```
/// use faultline_composite::check::{length, Input};
/// assert!(length(Input::Weights, 3, 3).is_ok());
/// assert!(length(Input::Weights, 3, 2).is_err());
/// ```
#[inline]
pub fn length(input: Input, expected: usize, got: usize) -> Result<()> {
    if expected != got {
        return Err(InputError::WrongLength { input, expected, got });
    }
    Ok(())
}

/// Whether every value is finite, without a branch per value: the exponent bits of each
/// x · 0 (±0 for finite x, NaN with all-ones exponent for ±∞ or NaN), OR-ed together as
/// integers, which the compiler vectorises with no chain through the float unit. The fast
/// path of a finiteness check over an n × n gradient, the first bad index then looked for
/// only when there is one. (For n values a scan that stops at the first bad one costs no
/// more than this.)
///
/// ```
/// use faultline_composite::check::all_finite;
/// assert!(all_finite(&[1.0, -2.0, f64::MAX]));
/// assert!(!all_finite(&[1.0, f64::NAN]) && !all_finite(&[f64::NEG_INFINITY]));
/// ```
#[inline]
pub fn all_finite(values: &[f64]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    values.iter().fold(0u64, |bits, v| bits | (v * 0.0).to_bits()) & EXPONENT != EXPONENT
}

/// The index of the first value that is ±∞ or NaN, tested on its exponent bits in integer
/// registers: what `position(|v| !v.is_finite())` finds, without a float compare per value
/// (the float units are what the Panda's δ̂ waits on; `docs/performance.md`).
///
/// ```
/// use faultline_composite::check::first_non_finite;
/// assert_eq!(first_non_finite(&[1.0, -0.0, f64::MAX, f64::MIN_POSITIVE / 2.0]), None);
/// assert_eq!(first_non_finite(&[1.0, f64::NAN, f64::INFINITY]), Some(1));
/// assert_eq!(first_non_finite(&[f64::NEG_INFINITY]), Some(0));
/// ```
#[inline]
pub fn first_non_finite(values: &[f64]) -> Option<usize> {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    values.iter().position(|v| v.to_bits() & EXPONENT == EXPONENT)
}

/// Every value finite, or [`InputError::NonFinite`] naming the first bad one's joint
/// (`values[i-1]` is joint i's; with `row_len = Some(n)` the values are an n × n
/// row-major matrix and the joint is the row).
#[inline]
pub fn finite(quantity: Quantity, values: &[f64], row_len: Option<usize>) -> Result<()> {
    match first_non_finite(values) {
        None => Ok(()),
        Some(idx) => Err(InputError::NonFinite {
            quantity,
            joint: idx / row_len.unwrap_or(1).max(1) + 1,
            value: values[idx],
        }),
    }
}

/// Every value finite and non-negative (a magnitude such as a calibration bound).
///
/// ```
/// use faultline_composite::check::{magnitudes, Quantity};
/// assert!(magnitudes(Quantity::CalibrationBound, &[0.1, 0.0]).is_ok());
/// assert!(magnitudes(Quantity::CalibrationBound, &[0.1, -0.2]).is_err());
/// ```
pub fn magnitudes(quantity: Quantity, values: &[f64]) -> Result<()> {
    bounded(quantity, values)?;
    match values.iter().position(|v| *v < 0.0) {
        None => Ok(()),
        Some(i) => Err(InputError::Negative { quantity, joint: i + 1, value: values[i] }),
    }
}

/// The largest joint value (rad or m) a failure model accepts: a calibration bound or a
/// locked value beyond it would make φ = q̃² overflow the measures.
pub const MAX_JOINT_VALUE: f64 = 1e6;

/// Every value finite and at most [`MAX_JOINT_VALUE`] in magnitude.
///
/// ```
/// use faultline_composite::check::{bounded, Quantity};
/// assert!(bounded(Quantity::LockedValue, &[0.5, -3.0]).is_ok());
/// assert!(bounded(Quantity::LockedValue, &[1e308]).is_err());
/// ```
#[inline]
pub fn bounded(quantity: Quantity, values: &[f64]) -> Result<()> {
    // one branch-free pass (NaN fails the comparison); the precise checks only on failure
    if values.iter().fold(true, |ok, v| ok & (v.abs() <= MAX_JOINT_VALUE)) {
        return Ok(());
    }
    finite(quantity, values, None)?;
    match values.iter().position(|v| v.abs() > MAX_JOINT_VALUE) {
        None => Ok(()),
        Some(i) => {
            Err(InputError::TooLarge { quantity, joint: i + 1, value: values[i], limit: MAX_JOINT_VALUE })
        }
    }
}

/// `index < n`, or [`InputError::JointIndexOutOfRange`].
#[inline]
pub fn joint_index(index: usize, n: usize) -> Result<()> {
    if index >= n {
        return Err(InputError::JointIndexOutOfRange { index, n });
    }
    Ok(())
}

/// `link <= n` (0 the base), or [`InputError::LinkOutOfRange`].
#[inline]
pub fn link(link: usize, n: usize) -> Result<()> {
    if link > n {
        return Err(InputError::LinkOutOfRange { link, n });
    }
    Ok(())
}

/// One [`Moments`] per frame 0..=n (n + 1 entries), all finite.
#[inline]
pub fn link_moments(moments: &[Moments], n: usize) -> Result<()> {
    length(Input::LinkMoments, n + 1, moments.len())?;
    // Fast path, once per measure call: a sum of finite values (at most ~10²⁵ each within
    // the input bounds) is finite, and a NaN or infinity anywhere makes it not finite.
    // Entrywise sums first (independent additions, two per instruction), then their total.
    let (mut mass, mut h, mut inertia) = (0.0, nalgebra::Vector3::zeros(), nalgebra::Matrix3::zeros());
    for m in moments {
        mass += m.m;
        h += m.h;
        inertia += m.inertia;
    }
    let sum: f64 = mass + h.sum() + inertia.sum();
    if sum.is_finite() {
        return Ok(());
    }
    match moments.iter().position(|m| !m.is_finite()) {
        None => Ok(()),
        Some(link) => Err(InputError::NonFiniteMoments { link }),
    }
}

/// A [`Frames`] value is consistent with itself (n axes, kinds and q values, n + 1 link
/// poses and rotation matrices): the check at the door of every routine that reads frames.
/// `Frames` keeps this itself (its constructors check it); O(1), a guard that the indexing
/// below can rely on. q's values are checked by [`frames_and_q`] for the routines that read q.
#[inline]
pub fn frames(frames: &Frames) -> Result<()> {
    let n = frames.dof();
    length(Input::FramesQ, n, frames.q().len())?;
    length(Input::FramesKinds, n, frames.kinds().len())?;
    length(Input::FramesPoses, n + 1, frames.link_poses().len())?;
    length(Input::FramesPoses, n + 1, frames.link_rotations().len())
}

/// [`frames`], and q finite (for routines that read q itself, such as failure models;
/// `Frames`' constructors refuse a non-finite q already).
pub fn frames_and_q(frames: &Frames) -> Result<()> {
    self::frames(frames)?;
    finite(Quantity::JointValue, frames.q(), None)
}
