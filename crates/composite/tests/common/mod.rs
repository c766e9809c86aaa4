//! Helpers shared by the composite crate's tests.

use faultline_kinematics::Chain;
use faultline_moments::Moments;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

/// A rigid-body inertial: mass (kg), centre of mass (m) and inertia about it (kg·m²).
pub type Inertial = (f64, Vector3<f64>, Matrix3<f64>);

/// Link moments from `inertials` (links 1..n), frame 0 (the base) carrying a mass too: no
/// joint moves it, so no outboard sum may hold it.
pub fn with_base(inertials: &[Inertial]) -> Vec<Moments> {
    let base = Moments::from_inertial(3.0, Vector3::new(0.1, 0.2, 0.3), Matrix3::identity());
    std::iter::once(base)
        .chain(inertials.iter().map(|(m, c, i)| Moments::from_inertial(*m, *c, *i)))
        .collect()
}

/// A random chain of `min..=max` joints, D-H (each link shifted to its joint's axis point)
/// or of the general joint form (URDF-like and arbitrary placements, both joint kinds),
/// and a configuration for it (q in [−3.1, 3.1] rad or m).
pub fn any_chain_and_q(min: usize, max: usize) -> impl Strategy<Value = (Chain, Vec<f64>)> {
    prop_oneof![
        faultline_kinematics::strategies::chain_and_q(min, max),
        faultline_kinematics::strategies::joint_chain_of(min, max).prop_flat_map(|c| {
            let n = c.dof();
            (Just(c), proptest::collection::vec(-3.1..3.1f64, n))
        }),
    ]
}

/// Link moments given by a closure (`None`: a link that carries nothing), as another source
/// of moments would implement [`faultline_composite::Links`]; no check of its own.
#[allow(dead_code)]
pub struct LinksFrom<'a, F>(F, std::marker::PhantomData<&'a Moments>);

/// [`LinksFrom`] the closure `f`.
#[allow(dead_code)]
pub fn links_from<'a, F: Fn(usize) -> Option<&'a Moments>>(f: F) -> LinksFrom<'a, F> {
    LinksFrom(f, std::marker::PhantomData)
}

impl<'a, F: Fn(usize) -> Option<&'a Moments>> faultline_composite::Links for LinksFrom<'a, F> {
    fn link(&self, k: usize) -> Option<&Moments> {
        (self.0)(k)
    }
    fn check(&self, _n: usize) -> faultline_composite::Result<()> {
        Ok(())
    }
}

/// Moments with a split of the caller's choosing (of any length), to reach the passes'
/// checks of the split.
#[allow(dead_code)]
pub struct WithSplit<'a> {
    /// The moments, link k's at `[k]`.
    pub moments: &'a [Moments],
    /// Their split for rotation.
    pub split: &'a [faultline_composite::SplitMoments],
}

impl faultline_composite::Links for WithSplit<'_> {
    fn link(&self, k: usize) -> Option<&Moments> {
        self.moments.get(k)
    }
    fn check(&self, _n: usize) -> faultline_composite::Result<()> {
        Ok(())
    }
    fn split(&self) -> Option<&[faultline_composite::SplitMoments]> {
        Some(self.split)
    }
}
