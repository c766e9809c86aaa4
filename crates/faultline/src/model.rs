//! A robot loaded once with the link objects' moments of each weighting it is asked for:
//! what stays constant while the configuration changes (Pinocchio's `Model`).

use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex, PoisonError};

use faultline_kinematics::{Chain, LoadOptions, Robot};
use faultline_moments::{link_moments, MeshPolicy, Moments, Notice, Weighting};

use crate::error::Result;

/// Every link's interest object for one weighting and mesh policy.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkObjects {
    /// The moments, link k's at `[k]` in link frame k (n + 1 entries, the base at `[0]`).
    pub moments: Vec<Moments>,
    /// What computing them decided (hulls of open meshes, shapes used), each naming its link.
    pub notices: Vec<Notice>,
}

impl LinkObjects {
    /// The notices about the links a measure reads: link `link` alone, or links 1..n (the
    /// base, never moved, does not enter a measure).
    pub fn notices_of<'a>(
        &'a self,
        chain: &'a Chain,
        link: Option<usize>,
    ) -> impl Iterator<Item = &'a Notice> {
        let measured: Vec<&str> = match link {
            Some(k) => chain.bodies.get(k).map(|b| b.name.as_str()).into_iter().collect(),
            None => chain.bodies.iter().skip(1).map(|b| b.name.as_str()).collect(),
        };
        self.notices.iter().filter(move |n| n.link().is_some_and(|l| measured.contains(&l)))
    }
}

/// The link objects already computed, by (weighting, mesh policy) name.
type Cache = Mutex<HashMap<(&'static str, &'static str), Arc<LinkObjects>>>;

/// A robot and the link objects computed for it so far (each weighting once).
#[derive(Debug)]
pub struct Model {
    /// The robot: chain, gravity, named configurations.
    pub robot: Robot,
    objects: Cache,
}

impl Model {
    /// The model of a loaded robot.
    pub fn new(robot: Robot) -> Model {
        Model { robot, objects: Mutex::new(HashMap::new()) }
    }

    /// Loads a robot file (URDF or D-H TOML, see `faultline_kinematics::Robot::load`).
    pub fn load(path: &Path, options: &LoadOptions) -> Result<Model> {
        Ok(Model::new(Robot::load(path, options)?))
    }

    /// The chain.
    pub fn chain(&self) -> &Chain {
        &self.robot.chain
    }

    /// The link objects of `weighting` with `policy` for open meshes: computed on the first
    /// call (meshes read and integrated), shared afterwards.
    pub fn link_objects(&self, weighting: Weighting, policy: MeshPolicy) -> Result<Arc<LinkObjects>> {
        let key = (weighting.as_str(), policy.as_str());
        // A panic while holding the lock leaves whole entries only: the map is still good.
        if let Some(o) = self.objects.lock().unwrap_or_else(PoisonError::into_inner).get(&key) {
            return Ok(o.clone());
        }
        let (moments, notices) = link_moments(&self.robot.chain, weighting, policy)?;
        let entry = Arc::new(LinkObjects { moments, notices });
        self.objects.lock().unwrap_or_else(PoisonError::into_inner).insert(key, entry.clone());
        Ok(entry)
    }
}
