//! [`Moments`]: the zeroth, first and second moments (m, h, I) of a weighted object in one
//! frame, and their algebra: rigid transform, sum, scaling, parallel-axis shift, centroid
//! and principal axes.

use std::iter::Sum;
use std::ops::{Add, AddAssign, Mul, Neg, Sub};

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, Vector3};

/// The moments of a weighted object Ω in one frame (the paper's m, h, I, eqs. 8-13).
///
/// With r the position in the frame and R its cross-product matrix:
/// `m = ∫ρ dω` (units of ρ·measure), `h = ∫ρ r dω` (·m) and
/// `inertia = ∫ρ RᵀR dω = ∫ρ(‖r‖²E − r rᵀ) dω` (·m²), the inertia tensor about the frame
/// origin. With ρ in kg/m³ these are mass (kg), first moment (kg·m) and inertia (kg·m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Zeroth moment m = ∫ρ dω.
    pub m: f64,
    /// First moment h = ∫ρ r dω, in the object's frame.
    pub h: Vector3<f64>,
    /// Second moment I = ∫ρ(‖r‖²E − r rᵀ) dω about the frame origin, in the frame's axes.
    pub inertia: Matrix3<f64>,
}

/// Principal moments and axes of an inertia tensor (ascending values, right-handed axes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Principal {
    /// The principal moments, ascending, in the tensor's units.
    pub values: Vector3<f64>,
    /// Rotation whose columns are the principal axes (unit vectors) in the tensor's frame.
    pub axes: Rotation3<f64>,
}

impl Default for Moments {
    fn default() -> Self {
        Self::zero()
    }
}

impl Moments {
    /// The moments of the empty object (all zero), in any frame.
    ///
    /// ```
    /// let z = faultline_moments::Moments::zero();
    /// assert_eq!(z.m, 0.0);
    /// ```
    pub fn zero() -> Self {
        Moments { m: 0.0, h: Vector3::zeros(), inertia: Matrix3::zeros() }
    }

    /// Moments from their parts m, h, I (I about the frame origin), as stored.
    ///
    /// ```
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let m = Moments::new(2.0, Vector3::new(0.2, 0.0, 0.0), Matrix3::identity());
    /// assert_eq!(m.h.x, 0.2);
    /// ```
    pub fn new(m: f64, h: Vector3<f64>, inertia: Matrix3<f64>) -> Self {
        Moments { m, h, inertia }
    }

    /// Moments of a body of `mass` with centre of mass `com` and inertia `inertia_com` about
    /// it (all in this frame): h = m·c, I = I_c + m(‖c‖²E − c cᵀ).
    ///
    /// ```
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let b = Moments::from_inertial(1.0, Vector3::new(0.0, 0.0, 1.0), Matrix3::zeros());
    /// assert_eq!(b.inertia[(0, 0)], 1.0);
    /// ```
    pub fn from_inertial(mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) -> Self {
        Moments { m: mass, h: com * mass, inertia: inertia_com + point_inertia(mass, &com) }
    }

    /// Moments of a point weight `w` at `p` (in this frame).
    ///
    /// ```
    /// use faultline_moments::Moments;
    /// use nalgebra::Vector3;
    /// let p = Moments::point(2.0, Vector3::new(1.0, 0.0, 0.0));
    /// assert_eq!(p.inertia[(1, 1)], 2.0);
    /// ```
    pub fn point(w: f64, p: Vector3<f64>) -> Self {
        Moments { m: w, h: p * w, inertia: point_inertia(w, &p) }
    }

    /// Moments from the second moment C = ∫ρ r rᵀ dω instead of I (I = tr(C)E − C).
    ///
    /// ```
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let c = Matrix3::from_diagonal(&Vector3::new(1.0, 0.0, 0.0));
    /// let m = Moments::from_second_moment(1.0, Vector3::new(1.0, 0.0, 0.0), c);
    /// assert_eq!(m.inertia[(1, 1)], 1.0);
    /// ```
    pub fn from_second_moment(m: f64, h: Vector3<f64>, second: Matrix3<f64>) -> Self {
        Moments { m, h, inertia: Matrix3::identity() * second.trace() - second }
    }

    /// The second moment C = ∫ρ r rᵀ dω about the frame origin (C = tr(I)/2·E − I).
    pub fn second_moment(&self) -> Matrix3<f64> {
        Matrix3::identity() * (0.5 * self.inertia.trace()) - self.inertia
    }

    /// The same object's moments in another frame B, given `pose` = the pose of this frame
    /// in B (r_B = R r + t): m' = m, h' = R h + m t, I' about B's origin in B's axes.
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Self {
        let r = pose.rotation.to_rotation_matrix();
        let r = r.matrix();
        let t = pose.translation.vector;
        let rh = r * self.h;
        let c = r * self.second_moment() * r.transpose()
            + rh * t.transpose()
            + t * rh.transpose()
            + t * t.transpose() * self.m;
        Moments::from_second_moment(self.m, rh + t * self.m, c)
    }

    /// The moments in a frame with the same axes whose origin is at `p` (this frame's
    /// coordinates): r' = r − p. `shifted(p).shifted(-p)` is the identity.
    pub fn shifted(&self, p: &Vector3<f64>) -> Self {
        self.transformed(&Isometry3::from_parts(Translation3::from(-p), Default::default()))
    }

    /// The inertia tensor about the point `p` (this frame's coordinates and axes), by the
    /// parallel-axis theorem.
    pub fn inertia_about(&self, p: &Vector3<f64>) -> Matrix3<f64> {
        self.shifted(p).inertia
    }

    /// The centroid h/m in this frame (the centre of mass when ρ is a mass density);
    /// `None` when m is zero or the result is not finite.
    pub fn centroid(&self) -> Option<Vector3<f64>> {
        if self.m == 0.0 {
            return None;
        }
        let c = self.h / self.m;
        c.iter().all(|v| v.is_finite()).then_some(c)
    }

    /// The inertia tensor about the centroid, in this frame's axes: I − (‖h‖²E − h hᵀ)/m;
    /// `None` when the centroid is undefined.
    pub fn inertia_centroid(&self) -> Option<Matrix3<f64>> {
        let c = self.centroid()?;
        Some(self.inertia - point_inertia(self.m, &c))
    }

    /// Principal moments (ascending) and axes of the inertia about the centroid; `None` when
    /// the centroid is undefined or the tensor is not finite.
    pub fn principal(&self) -> Option<Principal> {
        let ic = self.inertia_centroid()?;
        principal_of(&ic)
    }

    /// Whether m, h and I are all finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.m.is_finite()
            && self.h.iter().all(|v| v.is_finite())
            && self.inertia.iter().all(|v| v.is_finite())
    }

    /// The largest absolute difference of m, h, I from `other`, relative to the size of the
    /// two (`|m| + |h|/L + |I|/L²` with L the object's radius of gyration); 0 when equal.
    pub fn relative_difference(&self, other: &Moments) -> f64 {
        let scale_m = self.m.abs().max(other.m.abs());
        let scale_i = self.inertia.norm().max(other.inertia.norm());
        let l = if scale_m > 0.0 { (scale_i / scale_m).sqrt() } else { 1.0 };
        let l = if l > 0.0 && l.is_finite() { l } else { 1.0 };
        let denom = scale_m + self.h.norm().max(other.h.norm()) / l + scale_i / (l * l);
        let num = (self.m - other.m)
            .abs()
            .max((self.h - other.h).norm() / l)
            .max((self.inertia - other.inertia).norm() / (l * l));
        if num == 0.0 {
            0.0
        } else if denom > 0.0 {
            num / denom
        } else {
            f64::INFINITY
        }
    }
}

/// Principal values (ascending) and right-handed axes of a symmetric 3×3 tensor; `None` if
/// it is not finite.
pub fn principal_of(tensor: &Matrix3<f64>) -> Option<Principal> {
    if !tensor.iter().all(|v| v.is_finite()) {
        return None;
    }
    let sym = (tensor + tensor.transpose()) * 0.5;
    let eig = sym.try_symmetric_eigen(f64::EPSILON, 1000)?;
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let values =
        Vector3::new(eig.eigenvalues[order[0]], eig.eigenvalues[order[1]], eig.eigenvalues[order[2]]);
    let mut axes = Matrix3::from_columns(&[
        eig.eigenvectors.column(order[0]).into_owned(),
        eig.eigenvectors.column(order[1]).into_owned(),
        eig.eigenvectors.column(order[2]).into_owned(),
    ]);
    if axes.determinant() < 0.0 {
        axes.set_column(2, &(-axes.column(2)));
    }
    Some(Principal { values, axes: Rotation3::from_matrix_unchecked(axes) })
}

/// m(‖c‖²E − c cᵀ): the inertia about the origin of a point weight m at c.
pub(crate) fn point_inertia(m: f64, c: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m
}

impl Add for Moments {
    type Output = Moments;
    fn add(self, o: Moments) -> Moments {
        Moments { m: self.m + o.m, h: self.h + o.h, inertia: self.inertia + o.inertia }
    }
}

impl AddAssign for Moments {
    fn add_assign(&mut self, o: Moments) {
        *self = *self + o;
    }
}

impl Sub for Moments {
    type Output = Moments;
    fn sub(self, o: Moments) -> Moments {
        self + (-o)
    }
}

impl Neg for Moments {
    type Output = Moments;
    fn neg(self) -> Moments {
        self * -1.0
    }
}

impl Mul<f64> for Moments {
    type Output = Moments;
    fn mul(self, k: f64) -> Moments {
        Moments { m: self.m * k, h: self.h * k, inertia: self.inertia * k }
    }
}

impl Mul<Moments> for f64 {
    type Output = Moments;
    fn mul(self, m: Moments) -> Moments {
        m * self
    }
}

impl Sum for Moments {
    fn sum<It: Iterator<Item = Moments>>(iter: It) -> Moments {
        iter.fold(Moments::zero(), Add::add)
    }
}

impl<'a> Sum<&'a Moments> for Moments {
    fn sum<It: Iterator<Item = &'a Moments>>(iter: It) -> Moments {
        iter.copied().sum()
    }
}
