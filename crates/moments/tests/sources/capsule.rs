use faultline_moments::{Capsule, Solid, Source, Sphere};
use nalgebra::{Isometry3, Point3, Vector3};

use crate::common::{assert_close, qmc_solid};

#[test]
fn zero_length_is_a_ball() {
    let c = Capsule::new(0.3, 0.0).unwrap().moments(1.0);
    assert_close(&c, &Sphere::new(0.3).unwrap().moments(1.0), 1e-15);
}

/// parry3d's capsule mass properties, an independent implementation.
#[test]
fn matches_parry() {
    let (r, l, rho) = (0.2, 0.7, 3.0);
    let c = Capsule::new(r, l).unwrap().moments(rho);
    let mp = parry3d_f64::mass_properties::MassProperties::from_capsule(
        rho,
        Point3::new(0.0, 0.0, -l / 2.0),
        Point3::new(0.0, 0.0, l / 2.0),
        r,
    );
    assert!((c.m - mp.mass()).abs() < 1e-12 * c.m);
    let ic = mp.reconstruct_inertia_matrix();
    assert!((c.inertia - ic).norm() < 1e-9 * c.inertia.norm(), "{} vs {}", c.inertia, ic);
}

#[test]
fn posed_capsule_matches_qmc() {
    let pose = Isometry3::new(Vector3::new(0.0, 0.1, 0.2), Vector3::new(0.5, 0.0, 0.4));
    let (r, l) = (0.1, 0.3);
    let cap = Capsule::new(r, l).unwrap().with_pose(pose).unwrap();
    let inv = pose.inverse();
    let inside = |p: &Vector3<f64>| {
        let q = inv * Point3::from(*p);
        let z = q.z.clamp(-l / 2.0, l / 2.0);
        (q.coords - Vector3::new(0.0, 0.0, z)).norm() <= r
    };
    let t = pose.translation.vector;
    let q = qmc_solid(inside, |_| 1.0, t - Vector3::repeat(0.26), t + Vector3::repeat(0.26), 400_000);
    assert_close(&cap.moments(1.0), &q, 3e-3);
}

#[test]
fn fine_tessellation_converges() {
    let c = Capsule::new(0.2, 0.5).unwrap();
    let d = Solid::new(&c.mesh(256)).unwrap().moments(1.0).relative_difference(&c.moments(1.0));
    assert!(d < 5e-4, "{d:e}");
}

#[test]
fn invalid() {
    use faultline_moments::{MomentsError, ShapeProblem};
    assert!(matches!(
        Capsule::new(0.0, 1.0),
        Err(MomentsError::InvalidShape {
            shape: "capsule",
            problem: ShapeProblem::NotPositive { parameter: "radius", .. }
        })
    ));
    for length in [-1.0, f64::INFINITY] {
        assert!(matches!(
            Capsule::new(1.0, length),
            Err(MomentsError::InvalidShape {
                shape: "capsule",
                problem: ShapeProblem::Negative { parameter: "length", .. }
            })
        ));
    }
}
