//! Random one-joint motions of a box against a sphere and a half-space: the query against
//! the closed forms sampled densely (the box's corners for the plane; the point-to-box
//! distance of the sphere's centre for the sphere).

use faultline_clearance::{
    ClearanceModel, ClearanceScratch, MeshMode, Obstacle, ObstacleShape, Outcome, Scene,
};
use faultline_kinematics::{dh_chain, DhLink, Frames, Geometry, Shape};
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use proptest::prelude::*;

/// Distance from p to the solid box of half extents h (its frame).
fn point_box(p: &Point3<f64>, h: &Vector3<f64>) -> f64 {
    let q = p.coords.abs() - h;
    q.sup(&Vector3::zeros()).norm()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    #[test]
    fn box_link_against_sphere_and_plane(
        a in 0.3f64..1.0, alpha in -1.5f64..1.5, q0 in -3.0f64..3.0, q_error in -2.0f64..2.0,
        hx in 0.02f64..0.2, hy in 0.02f64..0.2, hz in 0.02f64..0.2,
        cx in -1.2f64..1.2, cy in -1.2f64..1.2, cz in -0.5f64..0.5, r in 0.05f64..0.3,
        nx in -1.0f64..1.0, ny in -1.0f64..1.0, off in -1.5f64..-0.2,
    ) {
        let mut chain = dh_chain("one", &[DhLink::revolute(a, 0.0, alpha)]).unwrap();
        let h = Vector3::new(hx, hy, hz);
        chain.bodies[1].collision.push(Shape { pose: Isometry3::identity(), geometry: Geometry::Box { size: h * 2.0 }, density: None });
        let frames = Frames::at(&chain, &[q0]).unwrap();
        let axis = frames.axes()[0];
        let pose = |t: f64| {
            let rot = UnitQuaternion::from_axis_angle(&axis.direction, t * q_error);
            let map = Isometry3::from_parts((axis.point.coords - rot * axis.point.coords).into(), rot);
            map * frames.link_poses()[1]
        };
        let centre = Point3::new(cx, cy, cz);
        let n = Vector3::new(nx, ny, 1.0).normalize();
        let plane_point = Point3::from(n * off);
        for (label, obstacle, signed) in [
            ("sphere", ObstacleShape::Sphere { radius: r }, Box::new(|t: f64| point_box(&(pose(t).inverse() * centre), &h) - r) as Box<dyn Fn(f64) -> f64>),
            ("plane", ObstacleShape::HalfSpace { normal: nalgebra::Unit::new_normalize(n) }, Box::new(|t: f64| {
                (0..8).map(|i| {
                    let c = Point3::new(if i & 1 == 0 { -hx } else { hx }, if i & 2 == 0 { -hy } else { hy }, if i & 4 == 0 { -hz } else { hz });
                    n.dot(&(pose(t) * c - plane_point))
                }).fold(f64::INFINITY, f64::min)
            })),
        ] {
            let place = if label == "sphere" { Isometry3::translation(cx, cy, cz) } else { Isometry3::translation(plane_point.x, plane_point.y, plane_point.z) };
            let scene = Scene::new(vec![Obstacle::new(label, place, obstacle)]).unwrap();
            let model = ClearanceModel::new(&chain, &scene, MeshMode::Surface).unwrap();
            let got = model.joint_clearance(&frames, 0, q_error, &mut ClearanceScratch::new(&model)).unwrap();
            let samples: Vec<f64> = (0..=4000).map(|k| signed(k as f64 / 4000.0)).collect();
            if samples[0] <= 0.0 {
                prop_assert!(matches!(got.outcome, Outcome::StartInContact), "{label}: {got:?}");
            } else if let Some(k) = samples.iter().position(|&s| s <= 0.0) {
                let Outcome::Contact { first_contact_fraction } = got.outcome else { panic!("{label}: {got:?}") };
                // the contact lies in the sampled bracket (or just before it, for a graze)
                prop_assert!(first_contact_fraction <= k as f64 / 4000.0 + 1e-12 && first_contact_fraction >= (k as f64 - 1.0) / 4000.0 - 1e-3, "{label}: {first_contact_fraction} vs sample {k}");
            } else {
                let brute = samples.iter().copied().fold(f64::INFINITY, f64::min);
                let Outcome::Clear { min_clearance, .. } = got.outcome else { panic!("{label}: {got:?}") };
                // sampling every 1/4000 of at most 2 rad at ≲ 1.4 m: the brute force is within 1e-6 above the minimum
                prop_assert!(min_clearance <= brute + 1e-9 && min_clearance >= brute - 1e-6, "{label}: {min_clearance} vs {brute}");
            }
        }
    }
}
