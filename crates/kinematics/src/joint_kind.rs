//! [`JointKind`] and [`Limits`]: how a joint moves and how far (a leaf module, so that
//! `chain` and `notice` can both use them without importing each other).

/// How a joint moves: a rotation about its axis (rad) or a translation along it (m).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum JointKind {
    /// Rotation about the axis, q in radians.
    Revolute,
    /// Translation along the axis, q in metres.
    Prismatic,
}

impl JointKind {
    /// The lower-case name used in files and JSON (`revolute`, `prismatic`).
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        }
    }
}

/// A joint's travel limits, in rad (revolute) or m (prismatic).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Limits {
    /// Lowest allowed value.
    pub lower: f64,
    /// Highest allowed value.
    pub upper: f64,
}

impl Limits {
    /// Whether `q` lies within the limits (inclusive).
    pub fn contains(&self, q: f64) -> bool {
        q >= self.lower && q <= self.upper
    }
    /// `q` clamped into the limits.
    pub fn clamp(&self, q: f64) -> f64 {
        q.clamp(self.lower, self.upper)
    }
}
