//! `faultline settle`: where a free-swinging joint comes to rest under gravity at q.

use std::fmt::Write;

use faultline_failures::{joint_index, FailureScratch, FreeSwinging, Status, Stop};
use faultline_kinematics::{Frames, JointKind};
use serde::Serialize;

use super::common::{CliResult, RobotArgs};
use super::format;

/// Arguments of `faultline settle`.
#[derive(Debug, Clone, clap::Args)]
pub struct SettleArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// The joint that loses its actuator torque, 1..n.
    #[arg(long)]
    joint: usize,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// The JSON of `faultline settle --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct SettleOut {
    /// The chain's name.
    pub robot: String,
    /// The failed joint, 1..n.
    pub joint: usize,
    /// q̃_i, rad or m.
    pub joint_error: f64,
    /// ∂q̃_i/∂q_j, j = 1..n.
    pub gradient: Vec<f64>,
    /// Whether a joint stop came first.
    pub hit_stop: bool,
    /// Whether gravity has no drive on the joint.
    pub neutral: bool,
    /// The configuration after the failure, rad or m.
    pub settled_q: Vec<f64>,
    /// What the table needs beside the contract.
    #[serde(skip)]
    pub detail: SettleDetail,
}

/// The parts of a settle report only the table shows.
#[derive(Debug)]
pub struct SettleDetail {
    q: Vec<f64>,
    name: String,
    kind: JointKind,
    status: Status,
    gravity: [f64; 3],
    gravity_load: f64,
}

/// Runs `faultline settle` and returns what to print.
pub fn run(args: &SettleArgs) -> CliResult<String> {
    let out = compute(args)?;
    super::finite::check(&out)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    Ok(table(&out)?)
}

/// Computes `faultline settle`'s report.
pub fn compute(args: &SettleArgs) -> CliResult<SettleOut> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let q = robot.parse_q(&args.q)?;
    let i = args.joint;
    let index = joint_index(i, chain.dof())?;
    let model = FreeSwinging::from_robot(&robot)?.only(index)?;
    let frames = Frames::at(chain, &q)?;
    // One joint's row only: O(n) memory on any chain length.
    let mut ws = FailureScratch::new(chain.dof());
    let mut gradient = vec![0.0; chain.dof()];
    let joint_error = model.settle_one(&frames, &mut ws, index, &mut gradient)?;
    let status = ws.status_of(index)?;
    let mut settled_q = q.clone();
    settled_q[index] += joint_error;
    let out = SettleOut {
        robot: chain.name.clone(),
        joint: i,
        joint_error,
        gradient,
        hit_stop: status.hit_stop(),
        neutral: status.is_neutral(),
        settled_q,
        detail: SettleDetail {
            name: chain.joints[index].name.clone(),
            kind: chain.joints[index].kind,
            status,
            gravity: [robot.gravity.x, robot.gravity.y, robot.gravity.z],
            gravity_load: ws.gravity_load[index],
            q,
        },
    };
    Ok(out)
}

/// The text of a report.
pub fn table(out: &SettleOut) -> Result<String, std::fmt::Error> {
    let d = &out.detail;
    let i = out.joint;
    let kind = d.kind;
    let (unit, load_unit) = match kind {
        JointKind::Revolute => ("rad", "N·m"),
        JointKind::Prismatic => ("m", "N"),
    };
    let mut s = String::new();
    writeln!(
        s,
        "robot {} — joint {} ('{}', {}) free-swinging — q = {:?}",
        out.robot,
        i,
        d.name,
        kind.as_str(),
        d.q
    )?;
    writeln!(s, "gravity {:?} m/s² (base frame)", d.gravity)?;
    let degrees = match kind {
        JointKind::Revolute => format!(" ({:+.3}°)", out.joint_error.to_degrees()),
        JointKind::Prismatic => String::new(),
    };
    writeln!(s, "joint error q̃_{i} = {:+.9} {unit}{degrees}", out.joint_error)?;
    let status = d.status;
    let what = match status {
        Status::Settled => "settles with the outboard centre of mass at its lowest point".to_string(),
        Status::Stop(Stop::Lower) => "stops at its lower limit on the way down".to_string(),
        Status::Stop(Stop::Upper) => "stops at its upper limit on the way down".to_string(),
        Status::Neutral(_) => {
            format!("neutral ({}): no gravity drive, q̃ = 0 and ∇q̃ = 0 by convention", status.as_str())
        }
        other => other.as_str().to_string(),
    };
    writeln!(s, "outcome: {what}")?;
    writeln!(s, "gravity load (drive amplitude): {:.6} {load_unit}", d.gravity_load)?;
    writeln!(s, "hit stop: {} — neutral: {}", out.hit_stop, out.neutral)?;
    let cells: Vec<String> = out.settled_q.iter().map(|v| format!("{v:.6}")).collect();
    writeln!(s, "settled q: [{}]", cells.join(", "))?;
    let scale = format::scale_of(&out.gradient);
    let cells: Vec<String> = out.gradient.iter().map(|v| format::fixed(*v, scale, 6, 0)).collect();
    writeln!(s, "∂q̃_{i}/∂q_j, j = 1..{}: [{}]", out.gradient.len(), cells.join(", "))?;
    Ok(s)
}
