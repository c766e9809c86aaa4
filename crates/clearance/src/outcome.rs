//! What a query finds for one joint's failure motion.

/// How the failure motion ends up against the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// No contact along the motion: the smallest clearance (m) and the fraction t ∈ [0, 1]
    /// where it occurs.
    Clear {
        /// The smallest distance along the motion, m.
        min_clearance: f64,
        /// Where it occurs, t ∈ [0, 1].
        at_fraction: f64,
    },
    /// The motion touches an obstacle first at this fraction (to 1e-9).
    Contact {
        /// t ∈ (0, 1] of the first contact.
        first_contact_fraction: f64,
    },
    /// The start configuration is already in contact: the motion's clearance is undefined.
    StartInContact,
    /// No link outboard of the joint has collision geometry.
    NothingMoves,
}

/// One joint's clearance along its failure motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointClearance {
    /// The joint, 1..n.
    pub joint: usize,
    /// q̃_i of the motion analysed, rad or m (for a bound both ways: the sign reported).
    pub q_error: f64,
    /// The distance at the start (t = 0), m; 0 in contact, NaN when nothing moves.
    pub start_clearance: f64,
    /// What the motion does.
    pub outcome: Outcome,
    /// The link (0..=n) of the closest or contacting pair; `None` when nothing moves.
    pub link: Option<usize>,
    /// The obstacle (its position in the scene, from 0) of that pair.
    pub obstacle: Option<usize>,
}

impl JointClearance {
    /// The smallest clearance along the motion, m (0 on contact; `None` when nothing moves).
    pub fn min_clearance(&self) -> Option<f64> {
        match self.outcome {
            Outcome::Clear { min_clearance, .. } => Some(min_clearance),
            Outcome::Contact { .. } | Outcome::StartInContact => Some(0.0),
            Outcome::NothingMoves => None,
        }
    }

    /// Where the smallest clearance occurs (the first contact on contact), t ∈ [0, 1].
    pub fn at_fraction(&self) -> Option<f64> {
        match self.outcome {
            Outcome::Clear { at_fraction, .. } => Some(at_fraction),
            Outcome::Contact { first_contact_fraction } => Some(first_contact_fraction),
            Outcome::StartInContact => Some(0.0),
            Outcome::NothingMoves => None,
        }
    }

    /// Whether the motion touches anything (from the start on).
    pub fn contact(&self) -> bool {
        matches!(self.outcome, Outcome::Contact { .. } | Outcome::StartInContact)
    }

    /// The first contact's fraction t (0 for a start in contact), `None` without contact.
    pub fn first_contact_fraction(&self) -> Option<f64> {
        match self.outcome {
            Outcome::Contact { first_contact_fraction } => Some(first_contact_fraction),
            Outcome::StartInContact => Some(0.0),
            _ => None,
        }
    }

    /// A signed clearance for ranking (m): the smallest clearance when clear, minus the
    /// fraction of the motion left after the first contact when it touches (−1 for a start
    /// in contact), +∞ when nothing moves. Smaller is worse.
    pub fn severity(&self) -> f64 {
        match self.outcome {
            Outcome::Clear { min_clearance, .. } => min_clearance,
            Outcome::Contact { first_contact_fraction } => first_contact_fraction - 1.0,
            Outcome::StartInContact => -1.0,
            Outcome::NothingMoves => f64::INFINITY,
        }
    }
}
