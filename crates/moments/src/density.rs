//! Spatially varying weightings ρ′(r): the [`Density`] trait, implemented by closures and
//! by the exact-integrable [`Polynomial`].

use nalgebra::Point3;

/// A spatially varying weighting ρ′(r), r in the object's frame (m); ρ′ per m, m² or m³ as
/// the object is a curve, surface or solid.
pub trait Density {
    /// ρ′ at `r` (object frame, m).
    fn value(&self, r: &Point3<f64>) -> f64;
    /// Total polynomial degree when ρ′ is a polynomial (then quadrature can be exact),
    /// `None` for a general function.
    fn degree(&self) -> Option<u32> {
        None
    }
}

impl<F: Fn(&Point3<f64>) -> f64> Density for F {
    fn value(&self, r: &Point3<f64>) -> f64 {
        self(r)
    }
}

/// A polynomial weighting ρ′(x, y, z) = Σ c·xᵃ yᵇ zᶜ in the object's frame (x, y, z in m).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polynomial {
    /// The terms: coefficient c and exponents [a, b, c] of x, y, z.
    pub terms: Vec<(f64, [u32; 3])>,
}

impl Polynomial {
    /// A polynomial from its terms (coefficient, exponents of x, y, z).
    ///
    /// ```
    /// use faultline_moments::{Density, Polynomial};
    /// // ρ′ = 1 + 2x²
    /// let p = Polynomial::new(vec![(1.0, [0, 0, 0]), (2.0, [2, 0, 0])]);
    /// assert_eq!(p.value(&nalgebra::Point3::new(1.0, 5.0, 5.0)), 3.0);
    /// assert_eq!(p.degree(), Some(2));
    /// ```
    pub fn new(terms: Vec<(f64, [u32; 3])>) -> Self {
        Polynomial { terms }
    }

    /// The constant polynomial ρ′ = c.
    ///
    /// ```
    /// use faultline_moments::{Density, Polynomial};
    /// assert_eq!(Polynomial::constant(2.5).value(&nalgebra::Point3::origin()), 2.5);
    /// ```
    pub fn constant(c: f64) -> Self {
        Polynomial { terms: vec![(c, [0, 0, 0])] }
    }

    /// The affine polynomial ρ′ = c₀ + g·r.
    ///
    /// ```
    /// use faultline_moments::{Density, Polynomial};
    /// let p = Polynomial::affine(1.0, nalgebra::Vector3::new(0.0, 0.0, 2.0));
    /// assert_eq!(p.value(&nalgebra::Point3::new(0.0, 0.0, 1.0)), 3.0);
    /// ```
    pub fn affine(c0: f64, g: nalgebra::Vector3<f64>) -> Self {
        Polynomial { terms: vec![(c0, [0, 0, 0]), (g.x, [1, 0, 0]), (g.y, [0, 1, 0]), (g.z, [0, 0, 1])] }
    }
}

impl Density for Polynomial {
    fn value(&self, r: &Point3<f64>) -> f64 {
        self.terms.iter().map(|(c, [a, b, e])| c * pow(r.x, *a) * pow(r.y, *b) * pow(r.z, *e)).sum()
    }
    fn degree(&self) -> Option<u32> {
        Some(
            self.terms
                .iter()
                .map(|(_, [a, b, c])| a.saturating_add(*b).saturating_add(*c))
                .max()
                .unwrap_or(0),
        )
    }
}

fn pow(x: f64, n: u32) -> f64 {
    x.powi(i32::try_from(n).unwrap_or(i32::MAX))
}
