//! What a failure measure or cost is made of — a failure spec, φ, the interest objects'
//! weighting and mesh policy, one link's object or all, one joint or the sum — built into
//! the failures and redundancy layers' values, and the stable text ([`CostKey`]) a map
//! file records of it.

use std::fmt;

use faultline_failures::FailureModel;
use faultline_kinematics::Robot;
use faultline_measures::PhiKind;
use faultline_moments::{MeshPolicy, Moments, Weighting};
use faultline_redundancy::{CostMeasure, FailureCost};

use crate::error::{Error, Result};
use crate::model::Model;

/// The measures at a configuration: a failure spec, φ and the interest objects (all links'
/// for δ̂_i, or link K's for o_i(Ω_K)).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasureSpec {
    /// The failure spec (`calibration:B`, `locked:J=V`, `free-swinging`, `free-swinging:J`;
    /// see `faultline_failures::FailureSpec`), as given.
    pub failure: String,
    /// The point-error shape φ.
    pub phi: PhiKind,
    /// Which ρ makes a link's interest object.
    pub weighting: Weighting,
    /// What an open or inconsistently oriented mesh becomes.
    pub mesh_policy: MeshPolicy,
    /// o_i(Ω_K) of link K (1..n) instead of δ̂_i.
    pub link: Option<usize>,
}

impl MeasureSpec {
    /// The spec of `failure` with φ Euclidean, the geometry weighting, hulls for open meshes
    /// and every link's object (the command line's and the Python package's defaults).
    pub fn new(failure: impl Into<String>) -> MeasureSpec {
        MeasureSpec {
            failure: failure.into(),
            phi: PhiKind::Euclidean,
            weighting: Weighting::Geometry,
            mesh_policy: MeshPolicy::Hull,
            link: None,
        }
    }

    /// The failure model the spec names for `robot`.
    pub fn failure_model(&self, robot: &Robot) -> Result<Box<dyn FailureModel>> {
        Ok(faultline_failures::parse_failure(&self.failure, robot)?)
    }

    /// Which measure: every link's object, or link K's (checked against the chain's n).
    pub fn objects(&self, n: usize) -> Result<CostMeasure> {
        match self.link {
            None => Ok(CostMeasure::AllLinks),
            Some(k) if (1..=n).contains(&k) => Ok(CostMeasure::Object { link: k }),
            Some(link) => Err(Error::NoSuchLink { link, n }),
        }
    }
}

/// A failure cost: the measures of a [`MeasureSpec`], summed over the joints or joint I's alone.
#[derive(Debug, Clone, PartialEq)]
pub struct CostSpec {
    /// The measures summed.
    pub measure: MeasureSpec,
    /// Joint I's measure alone (1..n) instead of the sum over the joints.
    pub joint: Option<usize>,
}

impl CostSpec {
    /// Σ_i δ̂_i of `failure` with the defaults of [`MeasureSpec::new`].
    pub fn new(failure: impl Into<String>) -> CostSpec {
        CostSpec { measure: MeasureSpec::new(failure), joint: None }
    }

    /// The cost criterion for `model`'s robot (the link moments from its cache).
    pub fn build(&self, model: &Model) -> Result<FailureCost> {
        let objects = model.link_objects(self.measure.weighting, self.measure.mesh_policy)?;
        self.build_with(&model.robot, objects.moments.clone())
    }

    /// The cost criterion for `robot` with the link moments given (n + 1, base first).
    pub fn build_with(&self, robot: &Robot, moments: Vec<Moments>) -> Result<FailureCost> {
        let n = robot.chain.dof();
        let objects = self.measure.objects(n)?;
        let model = self.measure.failure_model(robot)?;
        let phi = self.measure.phi;
        Ok(match self.joint {
            None => FailureCost::sum(model, phi, moments, objects)?,
            Some(j) if (1..=n).contains(&j) => FailureCost::single(model, phi, moments, objects, j - 1)?,
            Some(joint) => return Err(Error::NoSuchJoint { joint, n }),
        })
    }

    /// The cost in words: `Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`.
    pub fn describe(&self) -> String {
        match (self.joint, self.measure.link) {
            (None, None) => "Σ_i δ̂_i".into(),
            (Some(j), None) => format!("δ̂_{j}"),
            (None, Some(k)) => format!("Σ_i o_i(Ω_{k})"),
            (Some(j), Some(k)) => format!("o_{j}(Ω_{k})"),
        }
    }

    /// The key a map file records of this cost (shards merge only when it agrees).
    pub fn key(&self) -> CostKey {
        CostKey {
            cost: self.describe(),
            failure: self.measure.failure.split_whitespace().collect::<Vec<_>>().join(" "),
            phi: self.measure.phi,
            weighting: self.measure.weighting,
            mesh_policy: self.measure.mesh_policy,
        }
    }
}

/// A cost as a map file records it, in stable names (the words the command line's flags and
/// the Python keywords take):
/// `Σ_i δ̂_i failure=free-swinging phi=path-length weighting=geometry mesh-policy=hull`.
///
/// [`CostKey::parse`] also reads the key of maps written before the names were fixed, whose
/// weighting and mesh policy were capitalised (`weighting=Geometry mesh-policy=Hull`).
#[derive(Debug, Clone, PartialEq)]
pub struct CostKey {
    /// The cost in words ([`CostSpec::describe`]).
    pub cost: String,
    /// The failure spec as given, on one line.
    pub failure: String,
    /// φ.
    pub phi: PhiKind,
    /// The weighting.
    pub weighting: Weighting,
    /// The mesh policy.
    pub mesh_policy: MeshPolicy,
}

impl fmt::Display for CostKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} failure={} phi={} weighting={} mesh-policy={}",
            self.cost,
            self.failure,
            self.phi.as_str(),
            self.weighting.as_str(),
            self.mesh_policy.as_str()
        )
    }
}

impl CostKey {
    /// The key from its text ([`CostKey`]'s `Display`, or the older capitalised form).
    ///
    /// ```
    /// use faultline::cost::{CostKey, CostSpec};
    /// let key = CostSpec::new("free-swinging").key();
    /// assert_eq!(key.to_string(), "Σ_i δ̂_i failure=free-swinging phi=euclidean weighting=geometry mesh-policy=hull");
    /// assert_eq!(CostKey::parse(&key.to_string()).unwrap(), key);
    /// let old = "Σ_i δ̂_i failure=free-swinging phi=euclidean weighting=Geometry mesh-policy=Hull";
    /// assert_eq!(CostKey::parse(old).unwrap(), key);
    /// ```
    pub fn parse(text: &str) -> Result<CostKey> {
        let bad = |problem| Error::BadCostKey { key: text.to_string(), problem };
        // From the right: the failure spec and the cost's words may hold spaces, the names do not.
        let (rest, policy) = text.rsplit_once(" mesh-policy=").ok_or(bad("no 'mesh-policy=' field"))?;
        let (rest, weighting) = rest.rsplit_once(" weighting=").ok_or(bad("no 'weighting=' field"))?;
        let (rest, phi) = rest.rsplit_once(" phi=").ok_or(bad("no 'phi=' field"))?;
        let (cost, failure) = rest.rsplit_once(" failure=").ok_or(bad("no 'failure=' field"))?;
        Ok(CostKey {
            cost: cost.trim().to_string(),
            failure: failure.trim().to_string(),
            phi: phi.trim().parse().map_err(|_| bad("phi is not a φ name"))?,
            // both parse any case: the older keys' `Geometry` and `Hull` too
            weighting: weighting.trim().parse().map_err(|_| bad("weighting is not a weighting name"))?,
            mesh_policy: policy.trim().parse().map_err(|_| bad("mesh-policy is not a mesh policy name"))?,
        })
    }

    /// `text` in the current form if it parses as a key; else unchanged (a key written by
    /// another program is free text and stays as it is).
    pub fn normalize(text: &str) -> String {
        CostKey::parse(text).map_or_else(|_| text.to_string(), |k| k.to_string())
    }
}
