//! The free-swinging model's parameters: link moments, joint limits, gravity, the failed
//! joints and the neutral tolerance, with the constructors that check them.

use faultline_composite::check::{self, Input};
use faultline_composite::LinkMoments;
use faultline_kinematics::{Chain, Limits, Robot};
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use nalgebra::Vector3;

use crate::error::{FailuresError, Result};

/// The default relative tolerance of the neutral tests (see the module docs).
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// The free-swinging failure model for an n-joint chain: physical link moments, joint
/// limits and gravity (world axes), and which joints it fails.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeSwinging {
    pub(super) moments: LinkMoments,
    pub(super) limits: Vec<Option<Limits>>,
    pub(super) gravity: Vector3<f64>,
    /// ĝ = g/|g| (zero when g is), computed without squaring g: the rest angle, the neutral
    /// tests and ∇q̃ use the direction only, so no finite |g| over- or underflows them.
    pub(super) gravity_unit: Vector3<f64>,
    /// |g| (m/s²), for the gravity loads.
    pub(super) gravity_norm: f64,
    pub(super) failed: Vec<bool>,
    pub(super) tolerance: f64,
}

impl FreeSwinging {
    /// A model from the chain's limits, the links' physical [`Moments`] (n + 1 entries,
    /// link k's at `[k]` in link frame k, the base's at `[0]`; kg, kg·m, kg·m²) and gravity
    /// in the frames' world axes (m/s²); every joint fails.
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// use faultline_moments::Moments;
    /// use nalgebra::{Matrix3, Vector3};
    /// let chain = dh_chain("pendulum", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
    /// let model = FreeSwinging::new(&chain, vec![Moments::default(), bob], Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// assert_eq!(model.tolerance(), faultline_failures::DEFAULT_TOLERANCE);
    /// ```
    pub fn new(chain: &Chain, moments: Vec<Moments>, gravity: Vector3<f64>) -> Result<Self> {
        let n = chain.dof();
        check::length(Input::LinkMoments, n + 1, moments.len())?;
        for (k, m) in moments.iter().enumerate() {
            let finite = m.m.is_finite()
                && m.h.iter().all(|v| v.is_finite())
                && m.inertia.iter().all(|v| v.is_finite());
            // a massless link has no first moment: m = 0 with h ≠ 0 would pull with gravity
            // and still be taken for an empty link (Neutral::NoMass)
            if !finite || m.m < 0.0 || (m.m == 0.0 && m.h != Vector3::zeros()) {
                return Err(FailuresError::BadMoments { link: k });
            }
        }
        let bad_gravity = FailuresError::BadGravity { gravity: [gravity.x, gravity.y, gravity.z] };
        if !gravity.iter().all(|v| v.is_finite()) {
            return Err(bad_gravity);
        }
        let (gravity_unit, gravity_norm) = direction_and_norm(&gravity);
        if !gravity_norm.is_finite() {
            return Err(bad_gravity);
        }
        Ok(FreeSwinging {
            moments: LinkMoments::new(moments)?,
            limits: chain.joints.iter().map(|j| j.limits).collect(),
            gravity,
            gravity_unit,
            gravity_norm,
            failed: vec![true; n],
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// A model from the chain's own physical inertials (URDF `<inertial>`, D-H
    /// `[link.inertial]`) through the moments crate's inertial weighting, with `gravity`
    /// in world axes (m/s²); every joint fails.
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("massless", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let model = FreeSwinging::from_chain(&chain, nalgebra::Vector3::new(0.0, 0.0, -9.81)).unwrap();
    /// assert_eq!(model.moments()[1].m, 0.0);
    /// ```
    pub fn from_chain(chain: &Chain, gravity: Vector3<f64>) -> Result<Self> {
        let (moments, _notices) = link_moments(chain, Weighting::Inertial, MeshPolicy::default())?;
        FreeSwinging::new(chain, moments, gravity)
    }

    /// A model from a loaded robot: its chain's inertials and its file's gravity. The file
    /// gives gravity in the base frame (frame 0, [`Robot::gravity`]) while the frames are
    /// in world axes, so the model's gravity is R_base·g with R_base the rotation of the
    /// chain's base pose (a D-H file's `[base]`): re-placing frame 0 moves gravity with it
    /// and changes no q̃_i.
    ///
    /// ```
    /// use faultline_failures::{FailureModel, FreeSwinging};
    /// use faultline_kinematics::{LoadOptions, Robot};
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
    /// let robot = Robot::load(path.as_ref(), &LoadOptions::default()).unwrap();
    /// let model = FreeSwinging::from_robot(&robot).unwrap();
    /// assert_eq!(model.dof(), 3);
    /// ```
    pub fn from_robot(robot: &Robot) -> Result<Self> {
        FreeSwinging::from_chain(&robot.chain, robot.chain.base.rotation * robot.gravity)
    }

    /// The same model failing only the joint at `index` (0..n, joint index+1); the others report
    /// [`Status::Healthy`](crate::Status::Healthy) with q̃ = 0 and ∇q̃ = 0.
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap();
    /// let model = FreeSwinging::from_chain(&chain, nalgebra::Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// assert_eq!(model.only(1).unwrap().failed_joints(), vec![1]);
    /// ```
    pub fn only(mut self, index: usize) -> Result<Self> {
        check::joint_index(index, self.failed.len())?;
        self.failed.fill(false);
        self.failed[index] = true;
        Ok(self)
    }

    /// The same model with another neutral tolerance (finite, ≥ 0; see the module docs).
    ///
    /// ```
    /// use faultline_failures::FreeSwinging;
    /// use faultline_kinematics::{dh_chain, DhLink};
    /// let chain = dh_chain("one", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
    /// let model = FreeSwinging::from_chain(&chain, nalgebra::Vector3::new(0.0, -9.81, 0.0)).unwrap();
    /// assert_eq!(model.with_tolerance(1e-6).unwrap().tolerance(), 1e-6);
    /// ```
    pub fn with_tolerance(mut self, tolerance: f64) -> Result<Self> {
        if !tolerance.is_finite() || tolerance < 0.0 {
            return Err(FailuresError::BadTolerance { value: tolerance });
        }
        self.tolerance = tolerance;
        Ok(self)
    }

    /// The relative tolerance of the neutral tests (dimensionless).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// Gravity, world axes, m/s².
    pub fn gravity(&self) -> &Vector3<f64> {
        &self.gravity
    }

    /// The physical moments of frames 0..=n, link k's at `[k]` in link frame k (kg, kg·m, kg·m²).
    pub fn moments(&self) -> &[Moments] {
        self.moments.as_slice()
    }

    /// The indices (0..n, joint index+1) of the joints this model fails, ascending.
    pub fn failed_joints(&self) -> Vec<usize> {
        self.failed.iter().enumerate().filter(|(_, &f)| f).map(|(i, _)| i).collect()
    }
}

/// `v`'s unit direction and length without squaring `v` (no overflow or underflow for
/// any finite `v` whose length is representable); zero for the zero vector.
fn direction_and_norm(v: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let scale = v.amax();
    if scale == 0.0 {
        return (Vector3::zeros(), 0.0);
    }
    let w = v / scale;
    let len = w.norm();
    (w / len, scale * len)
}
