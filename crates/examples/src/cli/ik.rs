//! `faultline ik`: a configuration that puts the tool frame at a given pose.

use std::fmt::Write;

use faultline_kinematics::{solve_ik_restarts, IkOptions};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};
use serde::Serialize;

use super::common::{CliResult, RobotArgs};

/// Arguments of `faultline ik`.
#[derive(Debug, Clone, clap::Args)]
pub struct IkArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Tool position in the base frame, m: `x,y,z`.
    #[arg(long, allow_hyphen_values = true)]
    xyz: String,
    /// Tool orientation as roll, pitch, yaw about fixed x, y, z (rad): `r,p,y`.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "rotation")]
    rpy: Option<String>,
    /// Tool orientation as a rotation matrix, 9 values row by row: `r11,r12,...,r33`.
    #[arg(long, allow_hyphen_values = true)]
    rotation: Option<String>,
    /// Reach the position only, leaving the orientation free.
    #[arg(long, conflicts_with_all = ["rpy", "rotation"])]
    position_only: bool,
    /// Start configuration: `zeros`, a named one (default `home`), or n values.
    #[arg(long, allow_hyphen_values = true, default_value = "home")]
    start: String,
    /// Further random starts inside the limits to try while the first does not converge.
    #[arg(long, default_value_t = 100)]
    restarts: usize,
    /// Seed of the random starts (results repeat for the same seed).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct IkOut {
    robot: String,
    q: Vec<f64>,
    position_residual: f64,
    orientation_residual: f64,
    iterations: usize,
}

fn numbers(flag: &str, text: &str, n: usize) -> CliResult<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>().map_err(|e| format!("--{flag} '{}': {e}", s.trim())))
        .collect::<Result<_, _>>()?;
    if v.len() != n {
        return Err(format!("--{flag} takes {n} comma-separated values, got {}", v.len()).into());
    }
    if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
        return Err(format!("--{flag}: {bad} is not finite").into());
    }
    Ok(v)
}

/// Runs `faultline ik` and returns what to print.
pub fn run(args: &IkArgs) -> CliResult<String> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let start = robot.parse_q(&args.start)?;
    let p = numbers("xyz", &args.xyz, 3)?;
    let rotation = match (&args.rpy, &args.rotation) {
        (Some(rpy), _) => {
            let r = numbers("rpy", rpy, 3)?;
            UnitQuaternion::from_euler_angles(r[0], r[1], r[2])
        }
        (None, Some(m)) => {
            let m = numbers("rotation", m, 9)?;
            let m = Matrix3::from_row_slice(&m);
            if (m.transpose() * m - Matrix3::identity()).norm() > 1e-6 || m.determinant() < 0.0 {
                return Err("--rotation is not a rotation matrix (orthonormal, determinant +1)".into());
            }
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m))
        }
        (None, None) if args.position_only => UnitQuaternion::identity(),
        (None, None) => {
            return Err("give the orientation with --rpy or --rotation, or pass --position-only".into())
        }
    };
    let target = Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), rotation);
    let options = IkOptions { position_only: args.position_only, ..IkOptions::default() };
    let sol = solve_ik_restarts(chain, &target, &start, &options, args.restarts, args.seed)?;
    let out = IkOut {
        robot: chain.name.clone(),
        q: sol.q,
        position_residual: sol.position_residual,
        orientation_residual: sol.orientation_residual,
        iterations: sol.iterations,
    };
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    let mut s = String::new();
    writeln!(s, "robot {} — tool frame at {:?} from start {}", out.robot, p, args.start)?;
    let cells: Vec<String> = out.q.iter().map(|v| format!("{v}")).collect();
    writeln!(s, "q = {}", cells.join(","))?;
    writeln!(
        s,
        "residuals: position {:.2e} m, orientation {:.2e} rad, after {} iterations",
        out.position_residual, out.orientation_residual, out.iterations
    )?;
    Ok(s)
}
