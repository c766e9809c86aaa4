//! The workspace's one seeded pseudo-random generator, [`SeededRng`](crate::rng::SeededRng), and its one random
//! chain, [`random_chain`](crate::rng::random_chain): the random IK starts and restarts, the maps' and self-motion
//! searches' starts, and every test and bench that needs numbers that repeat draw from them.
//!
//! Hidden from the docs (`#[doc(hidden)]` on the module): the library's own random starts
//! are chosen by a `seed: u64` in its options, and this is how the workspace's crates turn
//! that seed into numbers; it is not an API for users. Its sequences are fixed: the library's
//! results (IK restarts, maps, self-motion loops) depend on them bit for bit.

use crate::chain::{Chain, JointKind, Limits};
use crate::dh::{dh_chain, DhLink};
use crate::error::Result;

/// The splitmix64 increment (2⁶⁴ / φ), also the workspace's usual seed.
pub const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;

/// splitmix64's output function: a bijective mix of the 64 bits of `z`.
///
/// ```
/// # use faultline_kinematics::rng::mix64;
/// assert_ne!(mix64(1), mix64(2));
/// assert_eq!(mix64(0), 0);
/// ```
#[inline]
pub fn mix64(z: u64) -> u64 {
    let z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A small seeded generator of uniform numbers: xorshift64 (shifts 13, 7, 17) or a
/// splitmix64 stream, the two sequences the library's random starts use.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SeededRng {
    state: u64,
    stream: Stream,
}

/// Which sequence a [`SeededRng`] steps through.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stream {
    Xorshift,
    SplitMix,
}

impl SeededRng {
    /// xorshift64 from `state`, stepped before each draw; a zero state would stay zero, so
    /// it is replaced by [`GOLDEN`].
    ///
    /// ```
    /// # use faultline_kinematics::rng::SeededRng;
    /// let mut a = SeededRng::xorshift(7);
    /// let mut b = SeededRng::xorshift(7);
    /// assert_eq!(a.uniform(), b.uniform());
    /// ```
    pub fn xorshift(state: u64) -> Self {
        SeededRng { state: if state == 0 { GOLDEN } else { state }, stream: Stream::Xorshift }
    }

    /// The splitmix64 stream from `state`: draw k is [`mix64`] of `state + k·GOLDEN`.
    ///
    /// ```
    /// # use faultline_kinematics::rng::{mix64, SeededRng, GOLDEN};
    /// assert_eq!(SeededRng::splitmix(5).next_u64(), mix64(5 + GOLDEN));
    /// ```
    pub fn splitmix(state: u64) -> Self {
        SeededRng { state, stream: Stream::SplitMix }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        match self.stream {
            Stream::Xorshift => {
                self.state ^= self.state << 13;
                self.state ^= self.state >> 7;
                self.state ^= self.state << 17;
                self.state
            }
            Stream::SplitMix => {
                self.state = self.state.wrapping_add(GOLDEN);
                mix64(self.state)
            }
        }
    }

    /// A uniform number in [0, 1): the top 53 bits of [`SeededRng::next_u64`] over 2⁵³.
    ///
    /// ```
    /// # use faultline_kinematics::rng::SeededRng;
    /// let mut rng = SeededRng::splitmix(1);
    /// assert!((0..1000).map(|_| rng.uniform()).all(|u| (0.0..1.0).contains(&u)));
    /// ```
    #[inline]
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform number in [−1, 1): 2·[`SeededRng::uniform`] − 1.
    #[inline]
    pub fn signed(&mut self) -> f64 {
        self.uniform() * 2.0 - 1.0
    }

    /// A configuration drawn uniformly inside `chain`'s limits, joint by joint; a joint
    /// without limits in [−π, π).
    ///
    /// ```
    /// # use faultline_kinematics::rng::{random_chain, SeededRng};
    /// let mut rng = SeededRng::xorshift(3);
    /// let chain = random_chain(&mut rng, "r", 6, 0.5).unwrap();
    /// assert!(rng.q_inside(&chain).iter().all(|q| q.abs() <= 3.0));
    /// ```
    pub fn q_inside(&mut self, chain: &Chain) -> Vec<f64> {
        chain
            .joints
            .iter()
            .map(|j| match j.limits {
                Some(l) => l.lower + self.uniform() * (l.upper - l.lower),
                None => (2.0 * self.uniform() - 1.0) * std::f64::consts::PI,
            })
            .collect()
    }
}

/// `n` random revolute D-H links: per link a and d uniform in ±`scale` m, α and θ in ±3 rad,
/// drawn from `rng` in that order.
pub fn random_dh_links(rng: &mut SeededRng, n: usize, scale: f64) -> Vec<DhLink> {
    (0..n)
        .map(|_| {
            let a = rng.signed() * scale;
            let d = rng.signed() * scale;
            let alpha = 3.0 * rng.signed();
            let theta = 3.0 * rng.signed();
            DhLink { a, d, alpha, theta, kind: JointKind::Revolute }
        })
        .collect()
}

/// The random chain of tests and benches: the D-H chain `name` of [`random_dh_links`]
/// (`n` revolute joints, a and d in ±`scale` m), every joint limited to ±3 rad.
///
/// ```
/// # use faultline_kinematics::rng::{random_chain, SeededRng};
/// let chain = random_chain(&mut SeededRng::xorshift(1), "random", 5, 0.2).unwrap();
/// assert_eq!(chain.dof(), 5);
/// ```
pub fn random_chain(rng: &mut SeededRng, name: &str, n: usize, scale: f64) -> Result<Chain> {
    let mut chain = dh_chain(name, &random_dh_links(rng, n, scale))?;
    for j in &mut chain.joints {
        j.limits = Some(Limits { lower: -3.0, upper: 3.0 });
    }
    Ok(chain)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sequences the library's results depend on, as the hand-written copies each
    /// crate had computed them (xorshift64 13/7/17, splitmix64), bit for bit.
    #[test]
    fn both_sequences_are_the_ones_the_library_used() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut x = SeededRng::xorshift(s);
        let mut t = 42u64 ^ GOLDEN;
        let mut m = SeededRng::splitmix(t);
        for _ in 0..1000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            assert_eq!(x.uniform().to_bits(), ((s >> 11) as f64 / (1u64 << 53) as f64).to_bits());
            t = t.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = t;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            assert_eq!(
                m.uniform().to_bits(),
                (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64).to_bits()
            );
        }
    }

    #[test]
    fn a_zero_xorshift_state_does_not_stick() {
        let mut rng = SeededRng::xorshift(0);
        assert_ne!(rng.next_u64(), 0);
    }
}
