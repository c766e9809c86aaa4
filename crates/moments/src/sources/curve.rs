//! [`Curve`]: straight segments and polylines (length measure), weighting per m.

use nalgebra::{Point3, Vector3};

use super::Source;
use crate::density::Density;
use crate::error::{MomentsError, Result};
use crate::moments::Moments;
use crate::quadrature::{integrate_simplex, Quadrature};
use crate::simplex::{length, Accum};

/// A curve made of straight segments in the object frame (m); weighting per m.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Curve {
    segments: Vec<[Point3<f64>; 2]>,
}

impl Curve {
    /// The curve of the given segments (end points finite, m).
    ///
    /// ```
    /// use faultline_moments::{Curve, Source};
    /// use nalgebra::Point3;
    /// let c = Curve::segments(vec![[Point3::origin(), Point3::new(2.0, 0.0, 0.0)]]).unwrap();
    /// assert_eq!(c.moments(1.0).m, 2.0);
    /// ```
    pub fn segments(segments: Vec<[Point3<f64>; 2]>) -> Result<Self> {
        if let Some(p) = segments.iter().flatten().find(|p| !p.iter().all(|c| c.is_finite())) {
            return Err(MomentsError::InvalidShape {
                shape: "curve",
                problem: crate::error::ShapeProblem::PointNotFinite { point: p.coords.into() },
            });
        }
        Ok(Curve { segments })
    }

    /// The single segment from `a` to `b` (m).
    ///
    /// ```
    /// use faultline_moments::{Curve, Source};
    /// use nalgebra::Point3;
    /// let c = Curve::segment(Point3::origin(), Point3::new(0.0, 0.0, 1.0)).unwrap();
    /// assert!((c.moments(1.0).inertia[(0, 0)] - 1.0 / 3.0).abs() < 1e-15);
    /// ```
    pub fn segment(a: Point3<f64>, b: Point3<f64>) -> Result<Self> {
        Self::segments(vec![[a, b]])
    }

    /// The polyline through `points` in order (m); fewer than two points give an empty curve.
    ///
    /// ```
    /// use faultline_moments::{Curve, Source};
    /// use nalgebra::Point3;
    /// let l = Curve::polyline(&[Point3::origin(), Point3::new(1.0, 0.0, 0.0), Point3::new(1.0, 1.0, 0.0)]).unwrap();
    /// assert_eq!(l.length(), 2.0);
    /// ```
    pub fn polyline(points: &[Point3<f64>]) -> Result<Self> {
        Self::segments(points.windows(2).map(|w| [w[0], w[1]]).collect())
    }

    /// The segments, in the object frame.
    pub fn as_segments(&self) -> &[[Point3<f64>; 2]] {
        &self.segments
    }

    /// Total length, m.
    pub fn length(&self) -> f64 {
        self.segments.iter().map(|[a, b]| length(&a.coords, &b.coords)).sum()
    }

    fn origin(&self) -> Vector3<f64> {
        let mut it = self.segments.iter().flatten().map(|p| p.coords);
        match it.next() {
            Some(f) => {
                let (lo, hi) = it.fold((f, f), |(lo, hi), p| (lo.inf(&p), hi.sup(&p)));
                (lo + hi) * 0.5
            }
            None => Vector3::zeros(),
        }
    }
}

impl Source for Curve {
    /// Exact: per segment L = |b−a|, ∫r = L (a+b)/2, ∫r rᵀ = L/6 (a aᵀ + b bᵀ + s sᵀ).
    fn moments(&self, rho: f64) -> Moments {
        let o = self.origin();
        let mut acc = Accum::new();
        for [a, b] in &self.segments {
            acc.add_simplex(&[a.coords - o, b.coords - o], length(&a.coords, &b.coords), rho);
        }
        acc.into_moments(&o)
    }

    fn moments_with(&self, density: &dyn Density, quadrature: Quadrature) -> Result<Moments> {
        let o = self.origin();
        let rule = quadrature.rule(1);
        let mut acc = Accum::new();
        for [a, b] in &self.segments {
            let l = length(&a.coords, &b.coords);
            integrate_simplex(
                &mut acc,
                &[a.coords - o, b.coords - o],
                l,
                &rule,
                quadrature.splits,
                density,
                &o,
            )?;
        }
        Ok(acc.into_moments(&o))
    }
}
