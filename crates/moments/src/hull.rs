//! The one adapter to parry3d: the convex hull of a point set, returned as a
//! [`TriangleMesh`]. No parry type leaves this module.

use std::path::Path;

use nalgebra::Point3;

use crate::error::{HullFailure, HullProblem, MomentsError, Result};
use crate::mesh::TriangleMesh;

/// The convex hull of `points` (m) as a closed, outward-oriented triangle mesh; errors name
/// `path`. Parry panics are caught and reported as [`MomentsError::Hull`].
pub fn convex_hull(points: &[Point3<f64>], path: &Path) -> Result<TriangleMesh> {
    let err = |problem: HullProblem| MomentsError::Hull { path: path.to_path_buf(), problem };
    if points.len() < 4 {
        return Err(err(HullProblem::TooFewPoints { count: points.len() }));
    }
    let pts = points.to_vec();
    let out =
        faultline_kinematics::guard::quietly(move || parry3d_f64::transformation::try_convex_hull(&pts))
            .map_err(|_| err(HullProblem::Panicked))?
            .map_err(|e| err(HullProblem::Failed { kind: failure(&e) }))?;
    let (vertices, idx) = out;
    let triangles = idx.iter().map(|t| [t[0] as usize, t[1] as usize, t[2] as usize]).collect();
    TriangleMesh::named(vertices, triangles, path)
}

/// The parry error as this crate's [`HullFailure`] (no parry type leaves this module).
fn failure(e: &parry3d_f64::transformation::ConvexHullError) -> HullFailure {
    use parry3d_f64::transformation::ConvexHullError as E;
    #[allow(unreachable_patterns)]
    match e {
        E::InternalError(s) => HullFailure::Internal(s),
        E::MissingSupportPoint => HullFailure::MissingSupportPoint,
        E::IncompleteInput => HullFailure::IncompleteInput,
        E::Unreachable => HullFailure::Unreachable,
        E::UnfinishedTriangle => HullFailure::UnfinishedTriangle,
        E::TJunction(t, a, b) => HullFailure::TJunction(*t, *a, *b),
        E::DuplicatePoints(a, b) => HullFailure::DuplicatePoints(*a, *b),
        _ => HullFailure::Other,
    }
}
