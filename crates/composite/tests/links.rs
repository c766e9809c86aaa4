//! Link moments checked once (`LinkMoments`) or per call (a slice): the same checks, made
//! at different times.

use faultline_composite::{InputError, LinkMoments, Links, SplitMoments};
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};

fn bob(m: f64) -> Moments {
    Moments::from_inertial(m, Vector3::new(0.1, 0.0, 0.0), Matrix3::identity() * 0.01)
}

#[test]
fn a_non_finite_link_is_named_when_the_moments_are_made() {
    for bad in [f64::NAN, f64::INFINITY] {
        let mut moments = vec![bob(1.0); 4];
        moments[2].inertia[(1, 2)] = bad;
        match LinkMoments::new(moments.clone()) {
            Err(InputError::NonFiniteMoments { link }) => assert_eq!(link, 2),
            other => panic!("{other:?}"),
        }
        // a slice is checked the same way, on every call
        assert!(matches!(moments.check(3), Err(InputError::NonFiniteMoments { link: 2 })));
    }
    assert!(LinkMoments::new(vec![]).is_err(), "not even the base's");
}

#[test]
fn checked_moments_are_checked_for_length_alone() {
    let links = LinkMoments::new(vec![bob(1.0), bob(2.0), bob(3.0)]).unwrap();
    assert_eq!(links.dof(), 2);
    assert!(links.check(2).is_ok());
    assert!(matches!(links.check(3), Err(InputError::WrongLength { expected: 4, got: 3, .. })));
    assert_eq!(links.link(1), links.as_slice().get(1));
    assert_eq!(links[1].m, 2.0);
    assert_eq!(links.into_inner().len(), 3);
}

/// Regression: the generic moments parameter refused what deref coercion used to accept
/// (a `&[Moments]` variable passed by reference, an `Arc<Vec<_>>`, a `Box<[_]>`); each now
/// gives what the plain slice gives.
#[test]
fn references_and_smart_pointers_are_taken_as_their_moments() {
    use faultline_composite::{outboard_moments, Outboard};
    use faultline_kinematics::{dh_chain, DhLink, Frames};
    use std::sync::Arc;
    let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    let frames = Frames::at(&chain, &[0.3, -0.2]).unwrap();
    let owned = vec![bob(1.0), bob(2.0), bob(3.0)];
    let slice: &[Moments] = &owned;
    let (arc, boxed) = (Arc::new(owned.clone()), owned.clone().into_boxed_slice());
    let mut want = [Outboard::ZERO; 2];
    outboard_moments(&frames, slice, &mut want).unwrap();
    let mut got = [Outboard::ZERO; 2];
    outboard_moments(&frames, &slice, &mut got).unwrap();
    assert_eq!(got, want);
    outboard_moments(&frames, &arc, &mut got).unwrap();
    assert_eq!(got, want);
    outboard_moments(&frames, &boxed, &mut got).unwrap();
    assert_eq!(got, want);
}

/// λE + a aᵀ + b bᵀ within [`SplitMoments::TOLERANCE`] of I (relative to its largest
/// entry), with λ the smallest eigenvalue (so a aᵀ + b bᵀ is what lies above it), a ⊥ b,
/// and m and h kept as they are.
fn assert_splits(m: &Moments) {
    let split = SplitMoments::of(m).unwrap_or_else(|| panic!("{m:?} did not split"));
    let scale = m.inertia.amax();
    let off = (split.inertia() - m.inertia).amax();
    assert!(off <= SplitMoments::TOLERANCE * scale, "off by {off:e} of {scale:e}: {m:?}");
    let smallest = m.inertia.symmetric_eigenvalues().min();
    assert!(
        (split.floor - smallest).abs() <= 1e-14 * scale.max(f64::MIN_POSITIVE),
        "λ {} vs {smallest}",
        split.floor
    );
    assert!(split.a.dot(&split.b).abs() <= 1e-14 * scale.max(f64::MIN_POSITIVE));
    assert_eq!((split.mass, split.first_moment), (m.m, m.h));
}

proptest::proptest! {
    /// Any physical moments (weighted points, so also flat and collinear sets) and any
    /// rigid body split, and the split stands for the inertia.
    #[test]
    fn split_moments_stand_for_their_inertia(
        points in faultline_moments::strategies::moments(),
        (m, c, i) in faultline_moments::strategies::inertial(),
    ) {
        assert_splits(&points);
        assert_splits(&Moments::from_inertial(m, c, i));
    }
}

/// The degenerate tensors: nothing, a point mass off the origin (rank 2), a thin rod
/// along its own axis through the origin, an isotropic body (a = b = 0), two equal
/// principal moments.
#[test]
fn degenerate_inertias_split() {
    let c = Vector3::new(0.3, -0.2, 0.5);
    for m in [
        Moments::default(),
        Moments::from_inertial(2.0, c, Matrix3::zeros()),
        Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::from_diagonal(&Vector3::new(0.0, 0.2, 0.2))),
        Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::identity() * 0.4),
        Moments::from_inertial(1.0, c, Matrix3::from_diagonal(&Vector3::new(0.1, 0.1, 0.3))),
    ] {
        assert_splits(&m);
    }
    let empty = SplitMoments::of(&Moments::default()).unwrap();
    assert_eq!((empty.floor, empty.a, empty.b), (0.0, Vector3::zeros(), Vector3::zeros()));
}

/// `LinkMoments` keeps every link's split, in order; references and smart pointers hand
/// it on, and a slice has none.
#[test]
fn link_moments_keep_their_split() {
    use std::sync::Arc;
    let moments = vec![bob(1.0), bob(2.0), Moments::from_inertial(3.0, Vector3::x(), Matrix3::zeros())];
    let links = LinkMoments::new(moments.clone()).unwrap();
    let split = links.split().expect("every link splits");
    assert_eq!(split.len(), 3);
    for (s, m) in split.iter().zip(&moments) {
        assert_eq!(Some(*s), SplitMoments::of(m));
    }
    assert_eq!(Links::split(&&links), Some(split));
    assert_eq!(Arc::new(links.clone()).split(), Some(split));
    assert_eq!(Box::new(links.clone()).split(), Some(split));
    assert_eq!(Links::split(&moments[..]), None);
    assert_eq!(Links::split(&moments), None);
}

/// What does not split is refused, not split wrong: an inertia whose eigensolve overflows
/// (entries near f64::MAX: NaN eigenvalues), one asymmetric beyond rounding; and then
/// `LinkMoments` keeps no split at all, so every pass rotates I itself.
#[test]
fn what_does_not_split_is_refused() {
    let huge = Moments {
        m: 1.0,
        h: Vector3::zeros(),
        inertia: Matrix3::from_diagonal(&Vector3::new(1e308, 1.0, 1.0)),
    };
    let mut skew = bob(1.0);
    skew.inertia[(0, 1)] += 1e-3;
    for m in [huge, skew] {
        assert_eq!(SplitMoments::of(&m), None, "{m:?}");
        let links = LinkMoments::new(vec![bob(1.0), m]).unwrap();
        assert_eq!(links.split(), None);
    }
}
