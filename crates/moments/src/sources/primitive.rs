//! [`Primitive`]: any of the posed solid primitives, and [`Union`]: several of them
//! (disjoint or touching, like the paper's L of four cubes) reduced as one object.

use nalgebra::{Isometry3, Vector3};

use super::{Capsule, Cuboid, Cylinder, Source, Sphere};
use crate::error::Result;
use crate::mesh::TriangleMesh;
use crate::moments::Moments;

/// One posed solid primitive in the object frame; weighting per m³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Primitive {
    /// A box.
    Box(Cuboid),
    /// A cylinder.
    Cylinder(Cylinder),
    /// A ball.
    Sphere(Sphere),
    /// A capsule.
    Capsule(Capsule),
}

impl Primitive {
    /// The exact moments under the constant weighting `rho`, in the object frame.
    pub fn moments(&self, rho: f64) -> Moments {
        match self {
            Primitive::Box(b) => b.moments(rho),
            Primitive::Cylinder(c) => c.moments(rho),
            Primitive::Sphere(s) => s.moments(rho),
            Primitive::Capsule(c) => c.moments(rho),
        }
    }

    /// A closed boundary mesh in the object frame (round shapes inscribed with `segments`
    /// around).
    pub fn mesh(&self, segments: usize) -> TriangleMesh {
        match self {
            Primitive::Box(b) => b.mesh(),
            Primitive::Cylinder(c) => c.mesh(segments),
            Primitive::Sphere(s) => s.mesh(segments),
            Primitive::Capsule(c) => c.mesh(segments),
        }
    }
}

/// Several primitives forming one object in the object frame; their moments are summed, so
/// they must not overlap (touching is fine).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Union {
    /// The parts, each posed in the object frame.
    pub parts: Vec<Primitive>,
}

impl Union {
    /// The union of the given non-overlapping parts.
    ///
    /// ```
    /// use faultline_moments::{Cuboid, Primitive, Union};
    /// let cube = Cuboid::new(nalgebra::Vector3::new(1.0, 1.0, 1.0)).unwrap();
    /// let u = Union::new(vec![Primitive::Box(cube), Primitive::Box(cube)]);
    /// assert_eq!(u.moments(1.0).m, 2.0);
    /// ```
    pub fn new(parts: Vec<Primitive>) -> Self {
        Union { parts }
    }

    /// Axis-aligned cubes of edge `edge` (m) centred at `centres` (object frame, m), such as
    /// the paper's L of four 0.06 m cubes.
    ///
    /// ```
    /// use faultline_moments::Union;
    /// use nalgebra::Vector3;
    /// let a = 0.06;
    /// let l = Union::cubes(a, &[Vector3::new(0.0, 0.0, 0.0), Vector3::new(0.0, 0.0, a),
    ///     Vector3::new(0.0, 0.0, 2.0 * a), Vector3::new(a, 0.0, 0.0)]).unwrap();
    /// assert!((l.moments(1.0).m - 4.0 * a * a * a).abs() < 1e-15);
    /// ```
    pub fn cubes(edge: f64, centres: &[Vector3<f64>]) -> Result<Self> {
        let cube = Cuboid::new(Vector3::repeat(edge))?;
        let parts = centres
            .iter()
            .map(|c| cube.with_pose(Isometry3::translation(c.x, c.y, c.z)).map(Primitive::Box))
            .collect::<Result<Vec<_>>>()?;
        Ok(Union { parts })
    }

    /// The exact moments under the constant weighting `rho`: the sum over the parts.
    pub fn moments(&self, rho: f64) -> Moments {
        self.parts.iter().map(|p| p.moments(rho)).sum()
    }

    /// All parts' boundary meshes as one mesh (touching faces are kept, so it is a set of
    /// closed shells, not the union's outer boundary).
    pub fn mesh(&self, segments: usize) -> TriangleMesh {
        self.parts.iter().fold(TriangleMesh::default(), |acc, p| acc.merged(&p.mesh(segments)))
    }
}
