//! Identity 1 across crates: o_i of the paper's L (four solid cubes, moments from the
//! moments crate's closed forms) equals Monte-Carlo integration of ρ·e_i² over the cubes'
//! volume with every point moved by the true rotation of joint i — on the K-1207i at the
//! hand pose (37), for both φ.

use faultline_kinematics::{Frames, Geometry, LoadOptions, Robot};
use faultline_measures::{
    multi_object_measures, EuclideanDistance, MeasureScratch, Measures, Object, PathLength, Phi,
};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use faultline_tests::fixture;
use nalgebra::{Point3, UnitQuaternion, Vector3};

#[test]
fn l_object_measure_equals_monte_carlo_over_its_volume() {
    let robot = Robot::load(&fixture("robots/k1207i.toml"), &LoadOptions::default()).unwrap();
    let chain = &robot.chain;
    let (moments, _) = link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    let q = robot.configurations["home"].clone();
    let frames = Frames::at(chain, &q).unwrap();
    let bounds = [0.1, 0.3, 0.5, 0.7, 0.9, 1.1, 1.3];
    let errors = faultline_tests::constant_errors(&bounds).unwrap();
    let mut ws = MeasureScratch::new(7);
    let mut out = Measures::new(7);
    // Stratified samples: a regular grid of cell centres in every cube (exact for the
    // quadratic integrand up to the midpoint rule's O(h²) bias, with 32³ cells per cube).
    let cells = 32;
    let mut samples = Vec::new();
    for shape in &chain.bodies[7].objects {
        let Geometry::Box { size } = shape.geometry else { panic!("the L is made of boxes") };
        let dv = size.x * size.y * size.z / (cells * cells * cells) as f64;
        for a in 0..cells {
            for b in 0..cells {
                for c in 0..cells {
                    let u = Vector3::new(a as f64, b as f64, c as f64).add_scalar(0.5) / cells as f64
                        - Vector3::repeat(0.5);
                    let local = shape.pose * Point3::from(u.component_mul(&size));
                    samples.push((frames.link_poses()[7] * local, dv));
                }
            }
        }
    }
    for (phi, euclid) in [(&EuclideanDistance as &dyn Phi, true), (&PathLength as &dyn Phi, false)] {
        multi_object_measures(
            &frames,
            &Object { link: 7, moments: &moments[7] },
            phi,
            &errors,
            &mut ws,
            &mut out,
        )
        .unwrap();
        for i in 0..7 {
            let ax = frames.axes()[i];
            let rot = UnitQuaternion::from_axis_angle(&ax.direction, bounds[i]);
            let brute: f64 = samples
                .iter()
                .map(|(x, dv)| {
                    let e2 = if euclid {
                        (ax.point + rot * (x - ax.point) - x).norm_squared()
                    } else {
                        let v = x - ax.point;
                        (bounds[i] * (v - ax.direction.into_inner() * v.dot(&ax.direction)).norm()).powi(2)
                    };
                    e2 * dv
                })
                .sum();
            let rel = (out.value[i] - brute).abs() / brute;
            assert!(
                rel < 1e-3,
                "{} joint {}: o_i {} vs integration {brute} (rel {rel:e})",
                phi.name(),
                i + 1,
                out.value[i]
            );
        }
    }
}
