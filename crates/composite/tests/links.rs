//! Link moments checked once (`LinkMoments`) or per call (a slice): the same checks, made
//! at different times.

use faultline_composite::{InputError, LinkMoments, Links};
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
    assert_eq!(links.moments(), links.as_slice());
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
