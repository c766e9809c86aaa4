//! Arguments shared by the redundancy commands (`optimize`, `self-motion`, `track`): the
//! task the hand keeps and the failure cost the self-motion moves.

use faultline::{CostSpec, MeasureSpec, Model, TaskSpec};
use faultline_kinematics::Robot;
use faultline_redundancy::{FailureCost, Task, TaskKind};

use super::common::{fixed, flagged, CliError, CliResult, MeshPolicyArg, PhiArg, PoseArgs, WeightingArg};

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
        if t.xyz.is_some() && kind == TaskKind::Pose && t.position_only {
            return Err(CliError::PoseTaskNeedsOrientation.into());
        }
        let position = t.xyz.as_deref().map(|xyz| fixed("xyz", xyz)).transpose()?;
        let spec = TaskSpec { kind, position, orientation: t.orientation()? };
        spec.task(&robot.chain, q).map_err(flagged)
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
    /// The cost these arguments name.
    pub fn spec(&self) -> CostSpec {
        CostSpec {
            measure: MeasureSpec {
                failure: self.failure.clone(),
                phi: self.phi.kind(),
                weighting: self.weighting.weighting(),
                mesh_policy: self.mesh_policy.policy(),
                link: self.link,
            },
            joint: self.joint,
        }
    }

    /// The cost criterion for `model`, or a typed error (bad spec, link or joint number).
    pub fn cost(&self, model: &Model) -> CliResult<FailureCost> {
        self.spec().build(model).map_err(flagged)
    }

    /// The cost in words, for tables: `Σ_i δ̂_i`, `δ̂_5`, `Σ_i o_i(Ω_7)`, `o_5(Ω_7)`.
    pub fn describe(&self) -> String {
        self.spec().describe()
    }
}
