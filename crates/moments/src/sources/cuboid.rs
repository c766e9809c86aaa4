//! [`Cuboid`]: a solid box with its pose.

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::{check_pose, check_positive, Source};
use crate::density::Density;
use crate::error::Result;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;
use crate::quadrature::Quadrature;
use crate::sources::solid::Solid;

/// A solid box of edge lengths `size` (m) centred on its own frame, whose pose in the
/// object frame is `pose`; weighting per m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cuboid {
    /// Pose of the box's centre frame in the object frame.
    pub pose: Isometry3<f64>,
    /// Edge lengths along the box's x, y, z, m.
    pub size: Vector3<f64>,
}

impl Cuboid {
    /// A box of edge lengths `size` (m, all finite and positive) centred at the origin.
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Source};
    /// let cube = Cuboid::new(nalgebra::Vector3::new(1.0, 1.0, 1.0)).unwrap();
    /// assert!((cube.moments(1.0).inertia[(0, 0)] - 1.0 / 6.0).abs() < 1e-15);
    /// ```
    pub fn new(size: Vector3<f64>) -> Result<Self> {
        for (v, parameter) in size.iter().zip(["size.x", "size.y", "size.z"]) {
            check_positive("box", parameter, *v)?;
        }
        Ok(Cuboid { pose: Isometry3::identity(), size })
    }

    /// The same box placed at `pose` in the object frame (checked finite).
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Source};
    /// use nalgebra::{Isometry3, Vector3};
    /// let b = Cuboid::new(Vector3::new(1.0, 1.0, 1.0)).unwrap()
    ///     .with_pose(Isometry3::translation(1.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(b.moments(1.0).h.x, 1.0);
    /// ```
    pub fn with_pose(self, pose: Isometry3<f64>) -> Result<Self> {
        check_pose("box", &pose)?;
        Ok(Cuboid { pose, ..self })
    }

    /// The box's boundary as a closed, outward-oriented 12-triangle mesh in the object frame.
    pub fn mesh(&self) -> TriangleMesh {
        let h = self.size * 0.5;
        let vertices: Vec<Point3<f64>> = (0..8)
            .map(|i| {
                let s = |bit: usize| if i & bit == 0 { -1.0 } else { 1.0 };
                self.pose * Point3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)
            })
            .collect();
        let triangles = vec![
            [0, 2, 3],
            [0, 3, 1], // -z
            [4, 5, 7],
            [4, 7, 6], // +z
            [0, 1, 5],
            [0, 5, 4], // -y
            [2, 6, 7],
            [2, 7, 3], // +y
            [0, 4, 6],
            [0, 6, 2], // -x
            [1, 3, 7],
            [1, 7, 5], // +x
        ];
        TriangleMesh::new(vertices, triangles).unwrap_or_default()
    }
}

impl Source for Cuboid {
    /// Closed form: m = ρabc, I_c = m/12·diag(b²+c², a²+c², a²+b²), then placed by the pose.
    fn moments(&self, rho: f64) -> Moments {
        let (a, b, c) = (self.size.x, self.size.y, self.size.z);
        let m = rho * a * b * c;
        let ic =
            Matrix3::from_diagonal(&Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b)) * (m / 12.0);
        Moments::from_inertial(m, Vector3::zeros(), ic).transformed(&self.pose)
    }

    fn moments_with(&self, density: &dyn Density, quadrature: Quadrature) -> Result<Moments> {
        Solid::new(&self.mesh())?.moments_with(density, quadrature)
    }
}
