//! Arguments shared by the redundancy commands (`optimize`, `self-motion`, `track`): the
//! task the hand keeps and the failure cost the self-motion moves.

use faultline_failures::parse_failure;
use faultline_kinematics::Robot;
use faultline_moments::{link_moments, Moments};
use faultline_redundancy::{CostMeasure, FailureCost, Task, TaskKind};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use super::common::{numbers, CliError, CliResult, MeshPolicyArg, PhiArg, PoseArgs, WeightingArg};

/// What the hand keeps, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum TaskArg {
    /// The tool frame's position and orientation (6 rows).
    #[default]
    Pose,
    /// The tool frame's position (3 rows).
    Position,
    /// The tool position in the base x-y plane (2 rows, planar arms).
    Plane,
}

impl TaskArg {
    /// The library's task kind.
    pub fn kind(self) -> TaskKind {
        match self {
            TaskArg::Pose => TaskKind::Pose,
            TaskArg::Position => TaskKind::Position,
            TaskArg::Plane => TaskKind::Plane,
        }
    }
}

/// The task: its kind and an optional explicit target (default: where START puts the tool).
#[derive(Debug, Clone, clap::Args)]
pub struct TaskArgs {
    /// What the hand keeps: `pose` (6 rows), `position` (3) or `plane` (x, y: 2).
    #[arg(long, value_enum, default_value_t = TaskArg::Pose)]
    pub task: TaskArg,
    #[command(flatten)]
    pub target: PoseArgs,
}

impl TaskArgs {
    /// The task for `robot` with START `q`: the target of `--xyz` (and `--rpy`/`--rotation`
    /// for a pose task), or where `q` puts the tool. A position or plane task needs no
    /// orientation; a pose task with `--position-only` is a [`CliError`].
    pub fn task(&self, robot: &Robot, q: &[f64]) -> CliResult<Task> {
        let kind = self.task.kind();
        let t = &self.target;
        if t.xyz.is_none() {
            if t.rpy.is_some() || t.rotation.is_some() {
                return Err(CliError::NoTarget.into());
            }
            return Ok(Task::at(kind, &robot.chain, q)?);
        }
        let target = match kind {
            TaskKind::Pose if t.position_only => return Err(CliError::PoseTaskNeedsOrientation.into()),
            TaskKind::Pose => t.pose()?.ok_or(CliError::NoTarget)?,
            TaskKind::Position | TaskKind::Plane => match (&t.rpy, &t.rotation) {
                (None, None) => {
                    let p = numbers("xyz", t.xyz.as_deref().unwrap_or_default(), 3)?;
                    Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), UnitQuaternion::identity())
                }
                _ => t.pose()?.ok_or(CliError::NoTarget)?,
            },
        };
        Ok(Task::new(kind, target))
    }
}

/// The failure cost the self-motion moves: Σ_i δ̂_i, one δ̂_I, or the same over o_i(Ω_K).
#[derive(Debug, Clone, clap::Args)]
pub struct CostArgs {
    /// Point-error shape: `euclidean` (2(1 − cos q̃), eq. 3) or `path-length` (q̃², eq. 2).
    #[arg(long, value_enum, default_value_t = PhiArg::Euclidean)]
    pub phi: PhiArg,
    /// Failure model: `calibration:B` (one bound, or n), `locked:J=V[,K=W]` or `locked:V1,..,Vn`
    /// (`-` for a free joint), `free-swinging` (every joint) or `free-swinging:J`.
    #[arg(long, allow_hyphen_values = true)]
    pub failure: String,
    /// Interest objects: `geometry` (objects/collision/visual, ρ = 1) or `inertial` (ρ = mass density).
    #[arg(long, value_enum, default_value_t = WeightingArg::Geometry)]
    pub weighting: WeightingArg,
    /// What an open or inconsistently oriented mesh becomes: `hull`, `surface` or `error`.
    #[arg(long, value_enum, default_value_t = MeshPolicyArg::Hull)]
    pub mesh_policy: MeshPolicyArg,
    /// Use the single-object measures o_i(Ω_K) of link K's object instead of δ̂_i.
    #[arg(long)]
    pub link: Option<usize>,
    /// The cost is joint I's measure alone (δ̂_I or o_I(Ω_K)) instead of the sum over joints.
    #[arg(long)]
    pub joint: Option<usize>,
}

impl CostArgs {
    /// The cost criterion for `robot`, or a typed error (bad spec, link or joint number).
    pub fn cost(&self, robot: &Robot) -> CliResult<FailureCost> {
        let moments = self.moments(robot)?;
        self.cost_with(robot, moments)
    }

    /// The link objects' moments the cost uses (the slow part of [`CostArgs::cost`]: meshes
    /// are read and integrated), to build many costs with [`CostArgs::cost_with`].
    pub fn moments(&self, robot: &Robot) -> CliResult<Vec<Moments>> {
        let (moments, _notices) =
            link_moments(&robot.chain, self.weighting.weighting(), self.mesh_policy.policy())?;
        Ok(moments)
    }

    /// [`CostArgs::cost`] with the moments given ([`CostArgs::moments`]).
    pub fn cost_with(&self, robot: &Robot, moments: Vec<Moments>) -> CliResult<FailureCost> {
        let chain = &robot.chain;
        let n = chain.dof();
        let measure = match self.link {
            None => CostMeasure::AllLinks,
            Some(k) if (1..=n).contains(&k) => CostMeasure::Object { link: k },
            Some(link) => return Err(CliError::NoSuchLink { link, n }.into()),
        };
        let model = parse_failure(&self.failure, robot)?;
        let phi = self.phi.kind();
        Ok(match self.joint {
            None => FailureCost::sum(model, phi, moments, measure)?,
            Some(j) if (1..=n).contains(&j) => FailureCost::single(model, phi, moments, measure, j - 1)?,
            Some(joint) => return Err(CliError::NoSuchJoint { joint, n }.into()),
        })
    }

    /// The cost in words, for tables: `Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`.
    pub fn describe(&self) -> String {
        match (self.joint, self.link) {
            (None, None) => "Σ_i δ̂_i".into(),
            (Some(j), None) => format!("δ̂_{j}"),
            (None, Some(k)) => format!("Σ_i o_i(Ω_{k})"),
            (Some(j), Some(k)) => format!("o_{j}(Ω_{k})"),
        }
    }
}
