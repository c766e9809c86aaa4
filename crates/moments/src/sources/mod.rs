//! The object kinds an interest object can be made of, one file each, all reducing to
//! [`Moments`] in the object's frame through the [`Source`] trait (or, for the round
//! primitives, exactly under a constant weighting only).

use crate::density::Density;
use crate::error::Result;
use crate::moments::Moments;
use crate::quadrature::Quadrature;

pub mod capsule;
pub mod cuboid;
pub mod curve;
pub mod cylinder;
pub mod ellipsoid;
pub mod points;
pub mod primitive;
pub mod solid;
pub mod sphere;
pub mod surface;

pub use capsule::Capsule;
pub use cuboid::Cuboid;
pub use curve::Curve;
pub use cylinder::Cylinder;
pub use ellipsoid::Ellipsoid;
pub use points::Points;
pub use primitive::{Primitive, Union};
pub use solid::Solid;
pub use sphere::Sphere;
pub use surface::Surface;

/// An object that reduces to moments in its own frame under a constant or a spatially
/// varying weighting (per m, m² or m³ as it is a curve, surface or solid).
pub trait Source {
    /// The exact moments under the constant weighting `rho`.
    fn moments(&self, rho: f64) -> Moments;
    /// The moments under ρ′(r) by `quadrature` over the object's simplices (exact for a
    /// polynomial ρ′ of degree ≤ `quadrature.degree − 2`); fails if ρ′ is not finite.
    fn moments_with(&self, density: &dyn Density, quadrature: Quadrature) -> Result<Moments>;
}

pub(crate) fn check_positive(shape: &'static str, parameter: &'static str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(crate::MomentsError::InvalidShape {
            shape,
            problem: crate::error::ShapeProblem::NotPositive { parameter, value },
        })
    }
}

pub(crate) fn check_pose(shape: &'static str, pose: &nalgebra::Isometry3<f64>) -> Result<()> {
    let ok = pose.translation.vector.iter().all(|v| v.is_finite())
        && pose.rotation.coords.iter().all(|v| v.is_finite());
    if ok {
        Ok(())
    } else {
        Err(crate::MomentsError::InvalidShape { shape, problem: crate::error::ShapeProblem::PoseNotFinite })
    }
}
