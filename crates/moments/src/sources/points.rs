//! [`Points`]: a weighted point set (each weight its point's share of m).

use nalgebra::{Point3, Vector3};

use super::Source;
use crate::density::Density;
use crate::error::{MomentsError, Result};
use crate::moments::Moments;
use crate::quadrature::Quadrature;
use crate::simplex::Accum;

/// Weighted points in the object frame (m); each weight is a plain number (the point's
/// share of m), multiplied by the weighting.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Points {
    points: Vec<Point3<f64>>,
    weights: Vec<f64>,
}

impl Points {
    /// Points with one finite weight each (lengths must match, all values finite).
    ///
    /// ```
    /// use faultline_moments::{Points, Source};
    /// use nalgebra::Point3;
    /// let p = Points::new(vec![Point3::new(1.0, 0.0, 0.0), Point3::new(-1.0, 0.0, 0.0)], vec![1.0, 1.0]).unwrap();
    /// assert_eq!(p.moments(1.0).inertia[(2, 2)], 2.0);
    /// ```
    pub fn new(points: Vec<Point3<f64>>, weights: Vec<f64>) -> Result<Self> {
        if points.len() != weights.len() {
            return Err(MomentsError::WrongLength {
                what: "point weights",
                expected: points.len(),
                got: weights.len(),
            });
        }
        if let Some(p) = points.iter().find(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(MomentsError::InvalidShape {
                shape: "points",
                problem: crate::error::ShapeProblem::PointNotFinite { point: p.coords.into() },
            });
        }
        if let Some(w) = weights.iter().find(|w| !w.is_finite()) {
            return Err(MomentsError::NonFinite { what: "point weight", at: None, value: *w });
        }
        Ok(Points { points, weights })
    }

    /// The points, in the object frame.
    pub fn points(&self) -> &[Point3<f64>] {
        &self.points
    }

    /// The weights, one per point.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }
}

impl Source for Points {
    /// Exact: m = ρΣw, h = ρΣw p, ∫r rᵀ = ρΣw p pᵀ.
    fn moments(&self, rho: f64) -> Moments {
        let mut acc = Accum::new();
        for (p, w) in self.points.iter().zip(&self.weights) {
            acc.add_point(w * rho, &p.coords);
        }
        acc.into_moments(&Vector3::zeros())
    }

    /// Exact (no quadrature): each weight times ρ′ at its point.
    fn moments_with(&self, density: &dyn Density, _quadrature: Quadrature) -> Result<Moments> {
        let mut acc = Accum::new();
        for (p, w) in self.points.iter().zip(&self.weights) {
            let rho = density.value(p);
            if !rho.is_finite() {
                return Err(MomentsError::NonFinite {
                    what: "density",
                    at: Some(p.coords.into()),
                    value: rho,
                });
            }
            acc.add_point(w * rho, &p.coords);
        }
        Ok(acc.into_moments(&Vector3::zeros()))
    }
}
