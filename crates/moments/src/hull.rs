//! The one adapter to parry3d: the convex hull of a point set, returned as a
//! [`TriangleMesh`]. No parry type leaves this module.

use std::path::Path;

use nalgebra::Point3;

use crate::error::{MomentsError, Result};
use crate::mesh::TriangleMesh;

/// The convex hull of `points` (m) as a closed, outward-oriented triangle mesh; errors name
/// `path`. Parry panics are caught and reported as [`MomentsError::Hull`].
pub fn convex_hull(points: &[Point3<f64>], path: &Path) -> Result<TriangleMesh> {
    let err = |message: String| MomentsError::Hull { path: path.to_path_buf(), message };
    if points.len() < 4 {
        return Err(err(format!("{} points cannot enclose a volume", points.len())));
    }
    let pts = points.to_vec();
    let out = std::panic::catch_unwind(move || parry3d_f64::transformation::try_convex_hull(&pts))
        .map_err(|_| err("the hull builder panicked".into()))?
        .map_err(|e| err(format!("{e:?}")))?;
    let (vertices, idx) = out;
    let triangles = idx.iter().map(|t| [t[0] as usize, t[1] as usize, t[2] as usize]).collect();
    TriangleMesh::named(vertices, triangles, path)
}
