//! [`Notice`]: what building a chain reports to the user without failing (held side
//! joints, merged links, joints that cannot move, ignored links).

use std::fmt;

use crate::joint_kind::JointKind;

/// One notice from building a chain, with the links and joints it concerns; `Display`
/// gives the one-line text shown to users.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Notice {
    /// A chain joint's limits are equal: it cannot move (its `<limit>` is likely missing).
    ImmovableJoint {
        /// The joint's name.
        joint: String,
        /// Lower limit, rad or m.
        lower: f64,
        /// Upper limit, rad or m.
        upper: f64,
    },
    /// A movable joint off the chain is held rigid; its child link is merged into a chain link.
    HeldJoint {
        /// The held joint's name.
        joint: String,
        /// Revolute or prismatic.
        kind: JointKind,
        /// The value it is held at (q = 0 clamped into its limits), rad or m.
        q: f64,
        /// The joint it mimics, if it is a mimic joint (held regardless).
        mimics: Option<String>,
        /// The held joint's child link.
        link: String,
        /// The chain link it is merged into.
        into: String,
    },
    /// A `floating`, `planar` or `spherical` joint off the chain is held at its origin.
    HeldAtOrigin {
        /// The joint's name.
        joint: String,
        /// Its URDF type (`floating`, `planar`, `spherical`).
        kind: &'static str,
        /// The joint's child link.
        link: String,
        /// The chain link it is merged into.
        into: String,
    },
    /// An MJCF free joint at the top of the body tree: the body is taken as fixed to the world.
    FreeBaseFixed {
        /// The free joint's name.
        joint: String,
        /// Its body.
        body: String,
    },
    /// A geom faultline cannot hold as a shape (an MJCF plane, which is infinite) was skipped.
    SkippedGeom {
        /// The body holding it.
        body: String,
        /// The geom (kind and name or line).
        geom: String,
        /// Its type.
        kind: &'static str,
    },
    /// Links not below the chosen base link are ignored.
    IgnoredLinks {
        /// The base link.
        base: String,
        /// The ignored links.
        links: Vec<String>,
    },
}

impl Notice {
    /// The chain link the notice concerns (the merge target, or the joint's child), if one.
    pub fn link(&self) -> Option<&str> {
        match self {
            Notice::HeldJoint { into, .. } | Notice::HeldAtOrigin { into, .. } => Some(into),
            Notice::FreeBaseFixed { body, .. } | Notice::SkippedGeom { body, .. } => Some(body),
            Notice::ImmovableJoint { .. } | Notice::IgnoredLinks { .. } => None,
        }
    }

    /// The joint the notice concerns, if one.
    pub fn joint(&self) -> Option<&str> {
        match self {
            Notice::ImmovableJoint { joint, .. }
            | Notice::HeldJoint { joint, .. }
            | Notice::HeldAtOrigin { joint, .. }
            | Notice::FreeBaseFixed { joint, .. } => Some(joint),
            Notice::IgnoredLinks { .. } | Notice::SkippedGeom { .. } => None,
        }
    }
}

impl fmt::Display for Notice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Notice::ImmovableJoint { joint, lower, upper } => write!(
                f,
                "joint '{joint}' has limits [{lower}, {upper}]: it cannot move (is its <limit> missing?)"
            ),
            Notice::HeldJoint { joint, kind, q, mimics, link, into } => {
                let mimic = mimics.as_ref().map(|m| format!(" (mimics '{m}'; held regardless)")).unwrap_or_default();
                let unit = if *kind == JointKind::Revolute { "rad" } else { "m" };
                write!(
                    f,
                    "joint '{joint}' is off the chain{mimic}: held rigid at q = {q} {unit}; link '{link}' merged into '{into}'"
                )
            }
            Notice::HeldAtOrigin { joint, kind, link, into } => write!(
                f,
                "joint '{joint}' ({kind}) is off the chain: held at its origin; link '{link}' merged into '{into}'"
            ),
            Notice::FreeBaseFixed { joint, body } => write!(
                f,
                "free joint '{joint}' of body '{body}' is taken as a fixed base (the body does not move)"
            ),
            Notice::SkippedGeom { body, geom, kind } => {
                write!(f, "{geom} in body '{body}' is a {kind}, which has no finite shape: skipped")
            }
            Notice::IgnoredLinks { base, links } => write!(
                f,
                "{} link(s) not below the base '{base}' are ignored: {}",
                links.len(),
                links.join(", ")
            ),
        }
    }
}
