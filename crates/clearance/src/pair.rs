//! The distance of one moving shape to one obstacle, and the cheap lower bounds that let a
//! query skip pairs. A triangle mesh against a convex obstacle or a half-space is computed
//! here rather than by parry's composite query, whose bound (the obstacle's bounding box in
//! the mesh's frame) is loose for a large rotated obstacle such as a table: the mesh's
//! vertices are taken into the obstacle's frame, each triangle's box there bounds its
//! distance, and parry's exact triangle–shape distance runs only on triangles that can beat
//! the best. Against a half-space the distance of a surface is exact from its vertices.

use nalgebra::{Isometry3, Point3};
use parry3d_f64::query::{self, PointQuery, Unsupported};
use parry3d_f64::shape::{SharedShape, Triangle};

use crate::shapes::Placed;

/// Working memory of [`distance`]: the mesh's vertices in the obstacle's frame and the
/// candidate triangles.
#[derive(Debug, Clone, Default)]
pub struct PairScratch {
    vertices: Vec<Point3<f64>>,
    candidates: Vec<(f64, u32)>,
}

/// Distance (m) from a point's bounding sphere (centre `c`, base frame; radius `r`) to the
/// obstacle, a lower bound of any shape inside that sphere (0 when they may touch).
pub fn sphere_bound(c: &Point3<f64>, r: f64, o: &Placed) -> f64 {
    let d = match (o.plane_normal, &o.local_aabb) {
        (Some(n), _) => n.dot(&(c - o.center)),
        (None, Some(aabb)) => aabb.distance_to_local_point(&(o.inv_pose * c), true),
        (None, None) => (c - o.center).norm() - o.radius,
    };
    (d - r).max(0.0)
}

/// The distance (m) between `shape` at `pose` (base frame) and the obstacle `o`, or any value
/// ≥ `cap` when it is at least `cap`; 0 when they touch or overlap.
pub fn distance(
    shape: &SharedShape,
    pose: &Isometry3<f64>,
    o: &Placed,
    cap: f64,
    s: &mut PairScratch,
) -> Result<f64, Unsupported> {
    let Some(mesh) = shape.as_trimesh() else {
        return query::distance(pose, &**shape, &o.pose, &*o.shape);
    };
    if o.shape.as_composite_shape().is_some() {
        return query::distance(pose, &**shape, &o.pose, &*o.shape);
    }
    let rel = o.inv_pose * pose;
    s.vertices.clear();
    s.vertices.extend(mesh.vertices().iter().map(|v| rel * v));
    if let Some(n) = o.local_normal {
        // the plane through the obstacle frame's origin: a surface's nearest point is a vertex
        let d = s.vertices.iter().map(|v| n.dot(&v.coords)).fold(f64::INFINITY, f64::min);
        return Ok(d.max(0.0));
    }
    let Some(aabb) = &o.local_aabb else {
        return query::distance(pose, &**shape, &o.pose, &*o.shape);
    };
    s.candidates.clear();
    for (k, t) in mesh.indices().iter().enumerate() {
        let (a, b, c) = (&s.vertices[t[0] as usize], &s.vertices[t[1] as usize], &s.vertices[t[2] as usize]);
        let lo = a.inf(b).inf(c);
        let hi = a.sup(b).sup(c);
        // the distance between the triangle's box and the obstacle's box
        let gap = (aabb.mins - hi).sup(&(lo - aabb.maxs)).sup(&nalgebra::Vector3::zeros());
        let lb = gap.norm();
        if lb < cap {
            s.candidates.push((lb, k as u32));
        }
    }
    s.candidates.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
    let mut best = cap;
    let id = Isometry3::identity();
    for &(lb, k) in &s.candidates {
        if lb >= best {
            break;
        }
        let t = mesh.indices()[k as usize];
        let tri =
            Triangle::new(s.vertices[t[0] as usize], s.vertices[t[1] as usize], s.vertices[t[2] as usize]);
        let d = query::distance(&id, &tri, &id, &*o.shape)?;
        if d < best {
            best = d;
            if best <= 0.0 {
                break;
            }
        }
    }
    Ok(best)
}
