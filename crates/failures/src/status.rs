//! What a failure model reports for each joint beside q̃_i and ∇q̃_i: its [`Status`], and
//! for a free-swinging joint the [`Stop`] it came to rest against or why it is [`Neutral`].

/// Which joint stop a free-swinging joint came to rest against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// The lower limit (q̃ = lower − q_i ≤ 0).
    Lower,
    /// The upper limit (q̃ = upper − q_i ≥ 0).
    Upper,
}

/// Why gravity exerts no torque (revolute) or force (prismatic) on a free-swinging joint.
///
/// In every neutral case the model returns q̃_i = 0 and ∇q̃_i = 0: the failed joint has no
/// preferred rest value (any value is an equilibrium), so "it stays where it is" is the
/// only choice that does not invent a direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Neutral {
    /// The gravity vector is zero.
    NoGravity,
    /// The links outboard of the joint have no mass (U_i = 0).
    NoMass,
    /// Revolute joint whose axis is parallel to gravity (|ĝ_⊥| within tolerance of 0).
    AxisAlongGravity,
    /// Revolute joint whose outboard centre of mass lies on its axis (|c_⊥| within
    /// tolerance of 0, relative to the outboard links' RMS distance from the axis point).
    CentreOnAxis,
    /// Prismatic joint whose axis is horizontal (|ĝ·z| within tolerance of 0).
    AxisHorizontal,
}

/// What a failure model found for one joint, beside its q̃_i and ∇q̃_i.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The model does not fail this joint: q̃_i = 0, ∇q̃_i = 0.
    Healthy,
    /// Calibration: q̃_i is a fixed bound, ∇q̃_i = 0.
    Bounded,
    /// Locked: q̃_i = locked − q_i, ∂q̃_i/∂q_j = −δ_ij.
    Locked,
    /// Free-swinging, at rest with the outboard centre of mass at its lowest point.
    Settled,
    /// Free-swinging, stopped at a joint limit on the way: q̃_i = limit − q_i,
    /// ∂q̃_i/∂q_j = −δ_ij (q̃_i = 0 with that slope when q_i is exactly at the stop; q̃_i = 0
    /// and ∇q̃_i = 0 when q_i is strictly beyond it, pressed against it).
    Stop(Stop),
    /// Free-swinging with no gravity drive: q̃_i = 0, ∇q̃_i = 0.
    Neutral(Neutral),
}

impl Status {
    /// Whether a free-swinging joint stopped at a joint limit.
    pub fn hit_stop(&self) -> bool {
        matches!(self, Status::Stop(_))
    }
    /// Whether a free-swinging joint is neutral (no gravity drive, q̃ = 0 by convention).
    pub fn is_neutral(&self) -> bool {
        matches!(self, Status::Neutral(_))
    }
    /// A short lower-case name for output (`healthy`, `bounded`, `locked`, `settled`,
    /// `stop-lower`, `stop-upper`, `neutral-...`).
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Healthy => "healthy",
            Status::Bounded => "bounded",
            Status::Locked => "locked",
            Status::Settled => "settled",
            Status::Stop(Stop::Lower) => "stop-lower",
            Status::Stop(Stop::Upper) => "stop-upper",
            Status::Neutral(Neutral::NoGravity) => "neutral-no-gravity",
            Status::Neutral(Neutral::NoMass) => "neutral-no-mass",
            Status::Neutral(Neutral::AxisAlongGravity) => "neutral-axis-along-gravity",
            Status::Neutral(Neutral::CentreOnAxis) => "neutral-centre-on-axis",
            Status::Neutral(Neutral::AxisHorizontal) => "neutral-axis-horizontal",
        }
    }
}
