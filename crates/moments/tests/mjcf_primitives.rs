//! Geometry-weighted moments (ρ = 1 m⁻³) of every MJCF primitive geom type, read as MuJoCo
//! defines its `size` (radius, half-length, half-sizes), against textbook closed forms:
//! one body per geom, each geom moved and turned in its body, also through `fromto`.

use faultline_kinematics::{parse_mjcf, LoadOptions};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::f64::consts::PI;

const MODEL: &str = r#"<mujoco model="geoms">
  <compiler angle="radian"/>
  <worldbody>
    <body name="sphere"><joint name="j1"/><geom type="sphere" size="0.1" pos="0.1 0.2 0.3"/>
    <body name="box"><joint name="j2"/><geom type="box" size="0.1 0.2 0.3" pos="0 0.1 0" axisangle="0 0 1 0.5"/>
    <body name="cylinder"><joint name="j3"/><geom type="cylinder" size="0.05 0.2" pos="0.3 0 0" euler="0.4 0 0"/>
    <body name="capsule"><joint name="j4"/><geom type="capsule" fromto="0 0 0 0 0.5 0" size="0.04"/>
    <body name="ellipsoid"><joint name="j5"/><geom type="ellipsoid" size="0.1 0.2 0.05" quat="0.8 0 0.6 0"/>
    </body></body></body></body></body>
  </worldbody>
</mujoco>"#;

/// (volume, centroid, rotation, principal inertia per unit volume about the centroid)
type Expected = (f64, Vector3<f64>, UnitQuaternion<f64>, Vector3<f64>);

fn closed_forms() -> Vec<Expected> {
    let z = |a: f64| UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a);
    let x = |a: f64| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), a);
    let (r, s) = (0.1, 4.0 / 3.0 * PI * 0.1f64.powi(3));
    let sphere =
        (s, Vector3::new(0.1, 0.2, 0.3), UnitQuaternion::identity(), Vector3::repeat(0.4 * r * r * s));
    let (a, b, c) = (0.2, 0.4, 0.6); // full edges
    let v = a * b * c;
    let boxed = (
        v,
        Vector3::new(0.0, 0.1, 0.0),
        z(0.5),
        Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b) * v / 12.0,
    );
    let (r, h) = (0.05, 0.4);
    let v = PI * r * r * h;
    let cyl = (
        v,
        Vector3::new(0.3, 0.0, 0.0),
        x(0.4),
        Vector3::new((3.0 * r * r + h * h) / 12.0, (3.0 * r * r + h * h) / 12.0, r * r / 2.0) * v,
    );
    // capsule along y from 0 to 0.5: a cylinder of 0.5 and two hemispheres (centroid 3r/8 from the cap's flat face)
    let (r, h) = (0.04, 0.5);
    let (vc, vh) = (PI * r * r * h, 2.0 / 3.0 * PI * r.powi(3));
    let perp = vc * (3.0 * r * r + h * h) / 12.0
        + 2.0 * (vh * 83.0 / 320.0 * r * r + vh * (h / 2.0 + 3.0 * r / 8.0).powi(2));
    let axial = vc * r * r / 2.0 + 2.0 * vh * 0.4 * r * r;
    let cap = (vc + 2.0 * vh, Vector3::new(0.0, 0.25, 0.0), x(-PI / 2.0), Vector3::new(perp, perp, axial));
    let (a, b, c) = (0.1, 0.2, 0.05);
    let v = 4.0 / 3.0 * PI * a * b * c;
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(0.8, 0.0, 0.6, 0.0));
    let ell = (v, Vector3::zeros(), q, Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b) * v / 5.0);
    vec![sphere, boxed, cyl, cap, ell]
}

#[test]
fn every_primitive_geom_matches_its_closed_form() {
    let d = parse_mjcf(MODEL, "geoms.xml".as_ref(), &LoadOptions::default()).unwrap();
    let (moments, _) = link_moments(&d.chain, Weighting::Geometry, MeshPolicy::Hull).unwrap();
    for (k, (v, c, rot, principal)) in closed_forms().into_iter().enumerate() {
        let m = &moments[k + 1];
        let name = &d.chain.bodies[k + 1].name;
        assert!((m.m - v).abs() < 1e-12 * v, "{name}: volume {} vs {v}", m.m);
        assert!((m.centroid().unwrap() - c).amax() < 1e-12, "{name}: centroid {:?} vs {c:?}", m.centroid());
        let r = rot.to_rotation_matrix();
        let want = r.matrix() * Matrix3::from_diagonal(&principal) * r.matrix().transpose();
        let got = m.inertia_centroid().unwrap();
        assert!((got - want).amax() < 1e-12 * want.amax(), "{name}: inertia {got} vs {want}");
    }
}
