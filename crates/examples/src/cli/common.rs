//! Arguments and helpers shared by every command.

use std::path::PathBuf;

use faultline::{Model, Orientation};
use faultline_kinematics::{LoadOptions, Robot};
use faultline_measures::PhiKind;
use faultline_moments::{MeshPolicy, Weighting};
use nalgebra::Isometry3;

/// The error type of the commands: any library error, shown as one line.
pub type CliResult<T> = Result<T, Box<dyn std::error::Error>>;

/// Bad command-line input that no library sees: every variant names the flag.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CliError {
    /// An item of a comma-separated list is not a number.
    #[error("--{flag} '{text}': not a number")]
    NotANumber {
        /// The flag, without dashes.
        flag: &'static str,
        /// The item as written.
        text: String,
    },
    /// A list has the wrong number of items.
    #[error("--{flag} takes {expected} comma-separated values, got {got}")]
    WrongCount {
        /// The flag, without dashes.
        flag: &'static str,
        /// Values needed.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A value is NaN or infinite.
    #[error("--{flag}: {value} is not finite")]
    NotFinite {
        /// The flag, without dashes.
        flag: &'static str,
        /// The value.
        value: f64,
    },
    /// `--rotation` is not orthonormal with determinant +1.
    #[error("--rotation is not a rotation matrix (orthonormal, determinant +1)")]
    NotARotation,
    /// A pose target needs an orientation.
    #[error("give the orientation with --rpy or --rotation, or pass --position-only")]
    NoOrientation,
    /// A command that needs a target position was given none.
    #[error("give the target position with --xyz X,Y,Z (m, base frame)")]
    NoTarget,
    /// A joint number outside 1..n.
    #[error("--joint {joint}: joints are 1..={n}")]
    NoSuchJoint {
        /// The joint asked for.
        joint: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
    /// `--position-only` with `--task pose`.
    #[error("--task pose holds the orientation too: give --rpy or --rotation, or use --task position")]
    PoseTaskNeedsOrientation,
    /// A `--path` file that cannot be read.
    #[error("--path {path}: cannot read: {source}")]
    PathUnreadable {
        /// The file as given.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A malformed line of a `--path` CSV.
    #[error("--path {path}: line {line}: {problem}")]
    BadPath {
        /// The file as given.
        path: String,
        /// The line, 1-based (the header is line 1).
        line: usize,
        /// What is wrong with it.
        problem: String,
    },
    /// A result about to be printed is NaN or infinite (an input at the edge of what the
    /// model represents): nothing is printed rather than a wrong number.
    #[error("the result {field} is {value}, not a finite number: nothing printed (is an input at the edge of its range?)")]
    NonFiniteOutput {
        /// The field's path in the JSON report (`joints[2].gradient[5]`).
        field: String,
        /// The value.
        value: f64,
    },
    /// A figure that could not be drawn or written.
    #[error("{path}: cannot write the figure: {problem}")]
    Figure {
        /// The SVG file.
        path: String,
        /// What went wrong (the plotting library's message).
        problem: String,
    },
    /// An output directory that cannot be created.
    #[error("--out {path}: cannot create the directory: {source}")]
    OutDir {
        /// The directory as given.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A link number outside 1..n.
    #[error("--link {link}: links are 1..={n}")]
    NoSuchLink {
        /// The link asked for.
        link: usize,
        /// The chain's degrees of freedom.
        n: usize,
    },
}

/// The point-error shape φ, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PhiArg {
    /// Euclidean distance, φ = 2(1 − cos q̃) (eq. 3).
    #[value(alias = "distance")]
    Euclidean,
    /// Path length with healthy joints stationary, φ = q̃² (eq. 2).
    #[value(alias = "path_length", alias = "pathlength")]
    PathLength,
}

impl PhiArg {
    /// The library's φ kind.
    pub fn kind(self) -> PhiKind {
        match self {
            PhiArg::Euclidean => PhiKind::Euclidean,
            PhiArg::PathLength => PhiKind::PathLength,
        }
    }
}

/// Which ρ makes a link's interest object, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum WeightingArg {
    /// Each link's objects, else collision, else visual geometry; ρ = the shape's density or 1.
    #[default]
    Geometry,
    /// The robot file's physical inertials (ρ = mass density).
    Inertial,
}

impl WeightingArg {
    /// The library's weighting.
    pub fn weighting(self) -> Weighting {
        match self {
            WeightingArg::Geometry => Weighting::Geometry,
            WeightingArg::Inertial => Weighting::Inertial,
        }
    }
}

/// What an open or inconsistently oriented mesh becomes, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum MeshPolicyArg {
    /// Its convex hull's solid (with a notice).
    #[default]
    Hull,
    /// Its surface, ρ per m² (with a notice).
    Surface,
    /// A typed error naming the mesh.
    Error,
}

impl MeshPolicyArg {
    /// The library's mesh policy.
    pub fn policy(self) -> MeshPolicy {
        match self {
            MeshPolicyArg::Hull => MeshPolicy::Hull,
            MeshPolicyArg::Surface => MeshPolicy::Surface,
            MeshPolicyArg::Error => MeshPolicy::Error,
        }
    }
}

/// A tool pose target in the base frame: position, and orientation as roll-pitch-yaw or
/// a rotation matrix, or none (`--position-only`).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct PoseArgs {
    /// Tool position in the base frame, m: `x,y,z`.
    #[arg(long, allow_hyphen_values = true)]
    pub xyz: Option<String>,
    /// Tool orientation as roll, pitch, yaw about fixed x, y, z (rad): `r,p,y`.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "rotation")]
    pub rpy: Option<String>,
    /// Tool orientation as a rotation matrix, 9 values row by row: `r11,r12,...,r33`.
    #[arg(long, allow_hyphen_values = true)]
    pub rotation: Option<String>,
    /// Reach the position only, leaving the orientation free.
    #[arg(long, conflicts_with_all = ["rpy", "rotation"])]
    pub position_only: bool,
}

impl PoseArgs {
    /// The orientation of `--rpy` or `--rotation` (free when neither is given).
    pub fn orientation(&self) -> CliResult<Orientation> {
        Ok(match (&self.rpy, &self.rotation) {
            (Some(rpy), _) => Orientation::Rpy(fixed("rpy", rpy)?),
            (None, Some(m)) => Orientation::Matrix(fixed("rotation", m)?),
            (None, None) => Orientation::Free,
        })
    }

    /// The target pose (identity rotation with `--position-only`), or `None` when no
    /// `--xyz` was given; a bad list, a non-rotation or a missing orientation is a
    /// [`CliError`].
    pub fn pose(&self) -> CliResult<Option<Isometry3<f64>>> {
        let Some(xyz) = &self.xyz else {
            return Ok(None);
        };
        let p = fixed("xyz", xyz)?;
        let orientation = self.orientation()?;
        if !orientation.is_given() && !self.position_only {
            return Err(CliError::NoOrientation.into());
        }
        Ok(Some(faultline::task::pose(p, &orientation).map_err(flagged)?))
    }
}

/// A facade error as the command line says it: a link, joint or target value names its flag.
pub fn flagged(e: faultline::Error) -> Box<dyn std::error::Error> {
    use faultline::Error as E;
    match e {
        E::NoSuchLink { link, n } => CliError::NoSuchLink { link, n }.into(),
        E::NoSuchJoint { joint, n } => CliError::NoSuchJoint { joint, n }.into(),
        E::NotARotation => CliError::NotARotation.into(),
        E::PoseTaskNeedsOrientation => CliError::NoOrientation.into(),
        E::OrientationWithoutPosition => CliError::NoTarget.into(),
        E::NotFinite { what, value } => {
            CliError::NotFinite { flag: if what == "position" { "xyz" } else { what }, value }.into()
        }
        other => other.into(),
    }
}

/// `N` finite comma-separated numbers from `--flag`'s text.
pub fn fixed<const N: usize>(flag: &'static str, text: &str) -> CliResult<[f64; N]> {
    let v = numbers(flag, text, N)?;
    let mut out = [0.0; N];
    out.copy_from_slice(&v);
    Ok(out)
}

/// `n` finite comma-separated numbers from `--flag`'s text.
pub fn numbers(flag: &'static str, text: &str, n: usize) -> CliResult<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| {
            s.trim().parse::<f64>().map_err(|_| CliError::NotANumber { flag, text: s.trim().to_string() })
        })
        .collect::<Result<_, _>>()?;
    if v.len() != n {
        return Err(CliError::WrongCount { flag, expected: n, got: v.len() }.into());
    }
    if let Some(&value) = v.iter().find(|x| !x.is_finite()) {
        return Err(CliError::NotFinite { flag, value }.into());
    }
    Ok(v)
}

/// Which robot to load and how to cut its chain.
#[derive(Debug, Clone, clap::Args)]
pub struct RobotArgs {
    /// Robot file: a D-H robot file (.toml), a URDF (.urdf), an MJCF (.xml with a <mujoco> root) or a xacro file (.xacro).
    #[arg(long)]
    pub robot: PathBuf,
    /// Base link (URDF) or body (MJCF) (default: the root link; the MJCF world).
    #[arg(long)]
    pub base: Option<String>,
    /// Tip link (URDF) or body (MJCF) (default: the end of the longest chain of movable joints; the MJCF leaf whose path carries joints).
    #[arg(long)]
    pub tip: Option<String>,
    /// Extra folders to search for `package://NAME/...` meshes (repeatable).
    #[arg(long = "package-path")]
    pub package_path: Vec<PathBuf>,
    /// A xacro argument NAME=VALUE for a .xacro robot file (repeatable).
    #[arg(long = "xacro-arg")]
    pub xacro_arg: Vec<String>,
}

impl RobotArgs {
    /// Loads the robot these arguments name.
    pub fn load(&self) -> CliResult<Robot> {
        let options = LoadOptions {
            base: self.base.clone(),
            tip: self.tip.clone(),
            package_paths: self.package_path.clone(),
            xacro_args: self.xacro_arg.clone(),
        };
        Robot::load(&self.robot, &options).map_err(|e| -> Box<dyn std::error::Error> {
            use faultline_kinematics::KinematicsError as K;
            // the library names the values; the command line adds the flag that sets them
            match &e {
                K::Ambiguous { which, .. } => format!("{e} (--{which} LINK)").into(),
                K::NoMovableJoints { .. } => format!("{e} (--base, --tip)").into(),
                K::WeightingInRobotFile { .. } => format!("{e} (--weighting geometry|inertial)").into(),
                _ => e.into(),
            }
        })
    }

    /// Loads the robot as a [`Model`] (its link objects computed when first asked for).
    pub fn model(&self) -> CliResult<Model> {
        Ok(Model::new(self.load()?))
    }
}

/// A 3-vector as a JSON-friendly array.
pub fn arr3(v: &nalgebra::Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// A 3×3 matrix as rows.
pub fn rows3(m: &nalgebra::Matrix3<f64>) -> [[f64; 3]; 3] {
    [[m[(0, 0)], m[(0, 1)], m[(0, 2)]], [m[(1, 0)], m[(1, 1)], m[(1, 2)]], [m[(2, 0)], m[(2, 1)], m[(2, 2)]]]
}
