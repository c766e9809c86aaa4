//! Proptest strategies for random chains and configurations (feature `proptest`).

use proptest::prelude::*;

use nalgebra::{Isometry3, Quaternion, Translation3, Unit, UnitQuaternion, Vector3};

use crate::chain::{Chain, Joint, JointKind, LinkBody};
use crate::dh::{dh_chain, DhLink};

/// A random D-H link: a, d in [-1, 1] m, α, θ in [-π, π], revolute with probability 3/4.
pub fn dh_link() -> impl Strategy<Value = DhLink> {
    (-1.0..1.0f64, -1.0..1.0f64, -3.2..3.2f64, -3.2..3.2f64, 0..4u8).prop_map(|(a, d, alpha, theta, k)| {
        DhLink { a, d, alpha, theta, kind: if k == 0 { JointKind::Prismatic } else { JointKind::Revolute } }
    })
}

/// A random D-H chain of `min..=max` joints (mixed revolute and prismatic).
pub fn dh_chain_of(min: usize, max: usize) -> impl Strategy<Value = Chain> {
    proptest::collection::vec(dh_link(), min..=max)
        .prop_map(|links| dh_chain("random", &links).expect("finite random D-H parameters"))
}

/// A random constant placement: translation in [-1, 1]³ m; rotation the identity, a URDF
/// `rpy` of multiples of π/2 (as a URDF loader computes it, so cos(π/2) = 6·10⁻¹⁷, not 0),
/// or any rotation, each with probability 1/3.
pub fn placement() -> impl Strategy<Value = Isometry3<f64>> {
    let t = (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64);
    let quarter_turns = (0..4i32, 0..4i32, 0..4i32);
    let any = (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64);
    (t, 0..3u8, quarter_turns, any).prop_map(|((x, y, z), pick, (r, p, w), (a, b, c, d))| {
        let half_pi = std::f64::consts::FRAC_PI_2;
        let q = Quaternion::new(a, b, c, d);
        let rotation = match pick {
            0 => UnitQuaternion::identity(),
            1 => {
                UnitQuaternion::from_euler_angles(r as f64 * half_pi, p as f64 * half_pi, w as f64 * half_pi)
            }
            _ if q.norm() > 1e-3 => UnitQuaternion::from_quaternion(q),
            _ => UnitQuaternion::identity(),
        };
        Isometry3::from_parts(Translation3::new(x, y, z), rotation)
    })
}

/// A random joint axis: ±x, ±y or ±z (3/8 of the time), within ~10⁻⁷ rad of one of them
/// (1/4: where an angle from acos(z·a) loses its digits), else any unit vector.
pub fn axis() -> impl Strategy<Value = Unit<Vector3<f64>>> {
    (0..16u8, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(pick, x, y, z)| {
        let sign = if pick % 2 == 0 { 1.0 } else { -1.0 };
        let principal = [Vector3::x(), Vector3::y(), Vector3::z()];
        let random = Vector3::new(x, y, z);
        match pick / 2 {
            k @ 0..=2 => Unit::new_normalize(principal[k as usize] * sign),
            k @ 3..=4 => Unit::new_normalize(
                principal[(pick as usize) % 3] * sign + random * 10f64.powi(-4 - k as i32),
            ),
            _ if random.norm() > 1e-3 => Unit::new_normalize(random),
            _ => Vector3::z_axis(),
        }
    })
}

/// A random chain of `min..=max` joints in the general form of [`Joint`]: each with a
/// random `before` ([`placement`]), a random [`axis`], an `after` that is the identity (as
/// in a URDF) or a random placement, each with probability 1/2, and revolute with
/// probability 3/4.
pub fn joint_chain_of(min: usize, max: usize) -> impl Strategy<Value = Chain> {
    let joint = (placement(), axis(), placement(), any::<bool>(), 0..4u8);
    proptest::collection::vec(joint, min..=max).prop_map(|joints| {
        let n = joints.len();
        let joints = joints
            .into_iter()
            .enumerate()
            .map(|(i, (before, axis, after, urdf, k))| Joint {
                name: format!("joint{}", i + 1),
                kind: if k == 0 { JointKind::Prismatic } else { JointKind::Revolute },
                limits: None,
                before,
                axis,
                after: if urdf { Isometry3::identity() } else { after },
            })
            .collect();
        let bodies = (0..=n).map(|k| LinkBody { name: format!("link{k}"), ..Default::default() }).collect();
        Chain::new("random", joints, bodies, Isometry3::identity()).expect("finite random joints, unit axes")
    })
}

/// A random chain and a random configuration for it (q in [-π, π] rad or [-1, 1] m).
pub fn chain_and_q(min: usize, max: usize) -> impl Strategy<Value = (Chain, Vec<f64>)> {
    dh_chain_of(min, max).prop_flat_map(|chain| {
        let n = chain.dof();
        (Just(chain), proptest::collection::vec(-3.1..3.1f64, n))
    })
}

/// Runs `test` on `config.cases` values of `strategy` as `proptest!` does (rejections,
/// shrinking, the regressions file of `config.source_file`), where each case returns how
/// many checks it made, then panics unless at least `min` checks were made over the run:
/// a property that skips inputs cannot pass having checked nothing. Prints and returns the
/// count.
pub fn run_counted<S>(
    name: &str,
    config: ProptestConfig,
    strategy: S,
    min: usize,
    test: impl Fn(S::Value) -> Result<usize, TestCaseError>,
) -> usize
where
    S: Strategy,
    S::Value: std::fmt::Debug,
{
    let count = std::sync::atomic::AtomicUsize::new(0);
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let result = runner.run(&strategy, |value| {
        let checked = test(value)?;
        count.fetch_add(checked, std::sync::atomic::Ordering::Relaxed);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
    let checked = count.into_inner();
    eprintln!("{name}: {checked} checks (minimum {min})");
    assert!(checked >= min, "{name}: only {checked} checks made, fewer than the minimum {min}");
    checked
}

/// `text` with one to three byte edits, each flipping, inserting or deleting one byte at a
/// random place, read back as UTF-8 (lossily): fuzz input that mostly gets past a parser's
/// first syntax check, unlike random bytes.
pub fn mutated(text: String) -> impl Strategy<Value = String> {
    let edits = proptest::collection::vec((0..3u8, any::<usize>(), 1..=255u8), 1..=3);
    edits.prop_map(move |edits| {
        let mut bytes = text.clone().into_bytes();
        for (kind, at, byte) in edits {
            let at = at % (bytes.len() + 1);
            match kind {
                0 if at < bytes.len() => bytes[at] ^= byte,
                1 => bytes.insert(at, byte),
                _ if at < bytes.len() => {
                    bytes.remove(at);
                }
                _ => bytes.push(byte),
            }
        }
        String::from_utf8_lossy(&bytes).into_owned()
    })
}
