//! [`WeightedMoments`]: the paper's time-varying weighting ρ(r, t) = Σᵢ ρ′ᵢ(r) ρ″ᵢ(t) (5):
//! the terms ⁱm′, ⁱh′, ⁱI′ (8)-(10) reduced offline once, combined online by (11)-(13).

use nalgebra::Isometry3;

use crate::density::Density;
use crate::error::{MomentsError, Result};
use crate::moments::Moments;
use crate::quadrature::Quadrature;
use crate::sources::Source;

/// One object's moments under each spatial factor ρ′ᵢ of a decomposed weighting (5), all in
/// the object's frame: `terms[i]` = (ⁱm′, ⁱh′, ⁱI′) of eqs. (8)-(10).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WeightedMoments {
    /// The moments under ρ′ᵢ, one per term i.
    pub terms: Vec<Moments>,
}

impl WeightedMoments {
    /// The decomposition from its already reduced terms.
    ///
    /// ```
    /// use faultline_moments::{Moments, WeightedMoments};
    /// let w = WeightedMoments::new(vec![Moments::point(1.0, nalgebra::Vector3::x())]);
    /// assert_eq!(w.terms.len(), 1);
    /// ```
    pub fn new(terms: Vec<Moments>) -> Self {
        WeightedMoments { terms }
    }

    /// Reduces `source` once under each ρ′ᵢ of `densities` (8)-(10), with `quadrature`, or
    /// when `None` each density's own [`Quadrature::for_density`] (exact for polynomials).
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Density, Polynomial, WeightedMoments};
    /// let cube = Cuboid::new(nalgebra::Vector3::new(1.0, 1.0, 1.0)).unwrap();
    /// let (a, b) = (Polynomial::constant(1.0), Polynomial::affine(0.0, nalgebra::Vector3::x()));
    /// let w = WeightedMoments::reduce(&cube, &[&a as &dyn Density, &b], None).unwrap();
    /// // ρ(r, t) = 1 + t·x at t = 2: m = 1 (the x term integrates to 0 over the centred cube)
    /// assert!((w.at(&[1.0, 2.0]).unwrap().m - 1.0).abs() < 1e-12);
    /// ```
    pub fn reduce(
        source: &dyn Source,
        densities: &[&dyn Density],
        quadrature: Option<Quadrature>,
    ) -> Result<Self> {
        let terms = densities
            .iter()
            .map(|d| source.moments_with(*d, quadrature.unwrap_or_else(|| Quadrature::for_density(*d))))
            .collect::<Result<Vec<_>>>()?;
        Ok(WeightedMoments { terms })
    }

    /// The moments at one instant, m(t), h(t), I(t) = Σᵢ ρ″ᵢ(t)·(ⁱm′, ⁱh′, ⁱI′) (11)-(13),
    /// without integrating; `factors[i]` = ρ″ᵢ(t) (dimensionless), one per term, finite.
    pub fn at(&self, factors: &[f64]) -> Result<Moments> {
        if factors.len() != self.terms.len() {
            return Err(MomentsError::WrongLength {
                what: "weighting factors ρ″",
                expected: self.terms.len(),
                got: factors.len(),
            });
        }
        if let Some(f) = factors.iter().find(|f| !f.is_finite()) {
            return Err(MomentsError::NonFinite { what: "weighting factor ρ″", at: None, value: *f });
        }
        Ok(self.terms.iter().zip(factors).map(|(m, f)| *m * *f).sum())
    }

    /// Every term expressed in another frame (`pose` = this frame's pose in it).
    pub fn transformed(&self, pose: &Isometry3<f64>) -> Self {
        WeightedMoments { terms: self.terms.iter().map(|m| m.transformed(pose)).collect() }
    }
}
