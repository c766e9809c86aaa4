//! What the backward passes return per joint: the outboard set of links i..n about joint
//! i's axis point ([`Outboard`], (25)-(30)), its mass part for gravity ([`OutboardMass`]),
//! and the two numbers the measure's values read ([`AxialMoments`]).

use faultline_kinematics::Frames;
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

use crate::sym::{upper_triangle, Sym};

/// The links i..n taken together, seen from joint i's axis point p_i (world axes).
///
/// With physical moments (ρ = mass density) these are the outboard mass, first moment and
/// inertia that the free-swinging model and the joint-space inertia matrix use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outboard {
    /// U_i = Σ_{k≥i} m_k (27): the net outboard interest parameter (kg for physical moments).
    pub mass: f64,
    /// h*_i = Σ_{k≥i} ∫ρ (x − p_i) dω (28), world axes; h*/U is the outboard centroid relative to p_i.
    pub first_moment: Vector3<f64>,
    /// I*_i = Σ_{k≥i} ∫ρ (‖x − p_i‖²E − (x − p_i)(x − p_i)ᵀ) dω (25), (29): about p_i, world axes.
    pub inertia: Matrix3<f64>,
}

impl Outboard {
    /// Nothing: zero mass and moments.
    pub const ZERO: Outboard = Outboard {
        mass: 0.0,
        first_moment: Vector3::new(0.0, 0.0, 0.0),
        inertia: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// The same set seen from a point `offset` away: `offset = a − b` moves the reference
    /// from a to b (parallel-axis shift of h and I; I read by its upper triangle, symmetric
    /// as every outboard inertia is), m.
    ///
    /// ```
    /// use faultline_composite::Outboard;
    /// use nalgebra::{Matrix3, Vector3};
    /// let point = Outboard { mass: 2.0, first_moment: Vector3::zeros(), inertia: Matrix3::zeros() };
    /// let seen = point.shifted(&Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(seen.about_axis(&Vector3::z()), 2.0); // m·d² about a parallel axis 1 m away
    /// ```
    #[inline]
    pub fn shifted(&self, offset: &Vector3<f64>) -> Outboard {
        let mut s = Sym::of(self);
        s.shift(offset);
        s.outboard()
    }

    /// Adds another set seen from the same point.
    #[inline]
    pub fn add(&mut self, other: &Outboard) {
        self.mass += other.mass;
        self.first_moment += other.first_moment;
        self.inertia += other.inertia;
    }

    /// The second moment about the line through the reference point along unit `z`:
    /// z·I z = ∫ρ ‖(x − p) × z‖² dω (ρ-units × m²).
    #[inline]
    pub fn about_axis(&self, z: &Vector3<f64>) -> f64 {
        z.dot(&(self.inertia * z))
    }

    /// Link k's moments (given in link frame k) in world axes, seen from frame k's origin.
    #[inline]
    pub fn of_link(frames: &Frames, k: usize, m: &Moments) -> Outboard {
        Sym::of_link(&frames.link_rotations()[k], m).outboard()
    }
}

/// The links i..n's mass, first moment and polar second moment about joint i's axis point
/// p_i (world axes): what a gravity model reads, without the inertia's rotations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutboardMass {
    /// U_i = Σ_{k≥i} m_k (27) (kg for physical moments).
    pub mass: f64,
    /// h*_i = Σ_{k≥i} ∫ρ (x − p_i) dω (28), world axes: the same value as
    /// [`Outboard::first_moment`], to the last bit.
    pub first_moment: Vector3<f64>,
    /// Σ_{k≥i} ∫ρ ‖x − p_i‖² dω = ½ tr I*_i (ρ-units × m², kg·m² for physical moments).
    pub polar: f64,
}

impl OutboardMass {
    /// Nothing: zero mass and moments.
    pub const ZERO: OutboardMass =
        OutboardMass { mass: 0.0, first_moment: Vector3::new(0.0, 0.0, 0.0), polar: 0.0 };
}

/// Links i..n seen from joint i's axis: what the values of the multi-object measure read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxialMoments {
    /// U_i = Σ_{k≥i} m_k (27) (kg for physical moments).
    pub mass: f64,
    /// ẑ_i·I*_i ẑ_i = Σ_{k≥i} ∫ρ ‖(x − p_i) × ẑ_i‖² dω (26): the second moment of links i..n
    /// about joint i's axis line (ρ-units × m²); the same number as
    /// [`Outboard::about_axis`] of joint i's world direction.
    pub about_axis: f64,
}

impl AxialMoments {
    /// Nothing: zero mass and moment.
    pub const ZERO: AxialMoments = AxialMoments { mass: 0.0, about_axis: 0.0 };
}

impl Sym {
    /// An [`Outboard`]'s moments, its inertia by the six entries of its upper triangle
    /// (symmetric by construction).
    #[inline(always)]
    pub(crate) fn of(o: &Outboard) -> Sym {
        Sym { mass: o.mass, h: o.first_moment, i: upper_triangle(&o.inertia) }
    }

    #[inline(always)]
    pub(crate) fn outboard(&self) -> Outboard {
        Outboard { mass: self.mass, first_moment: self.h, inertia: self.inertia() }
    }
}
