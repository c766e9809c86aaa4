//! `faultline frames`: forward kinematics at q.

use std::fmt::Write;

use faultline_kinematics::Frames;
use serde::Serialize;

use super::common::{arr3, rows3, CliResult, RobotArgs};

/// Arguments of `faultline frames`.
#[derive(Debug, Clone, clap::Args)]
pub struct FramesArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct JointOut {
    joint: usize,
    name: String,
    kind: &'static str,
    axis_point: [f64; 3],
    axis_direction: [f64; 3],
}

#[derive(Serialize)]
struct LinkOut {
    link: usize,
    name: String,
    position: [f64; 3],
    rotation: [[f64; 3]; 3],
}

#[derive(Serialize)]
struct FramesOut {
    robot: String,
    dof: usize,
    joints: Vec<JointOut>,
    links: Vec<LinkOut>,
    jacobian: Vec<Vec<f64>>,
}

/// Runs `faultline frames` and returns what to print.
pub fn run(args: &FramesArgs) -> CliResult<String> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let q = robot.parse_q(&args.q)?;
    let frames = Frames::at(chain, &q)?;
    let jac = frames.tool_jacobian();
    let out = FramesOut {
        robot: chain.name.clone(),
        dof: chain.dof(),
        joints: chain
            .joints
            .iter()
            .zip(&frames.axes)
            .enumerate()
            .map(|(i, (j, ax))| JointOut {
                joint: i + 1,
                name: j.name.clone(),
                kind: j.kind.as_str(),
                axis_point: arr3(&ax.point.coords),
                axis_direction: arr3(&ax.direction),
            })
            .collect(),
        links: chain
            .link_names()
            .zip(frames.link_poses.iter().skip(1))
            .enumerate()
            .map(|(k, (name, pose))| LinkOut {
                link: k + 1,
                name: name.to_string(),
                position: arr3(&pose.translation.vector),
                rotation: rows3(&pose.rotation.to_rotation_matrix().into_inner()),
            })
            .collect(),
        jacobian: (0..6).map(|r| jac.row(r).iter().copied().collect()).collect(),
    };
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    let mut s = String::new();
    writeln!(s, "robot {} — {} joints — q = {:?}", out.robot, out.dof, q)?;
    for note in &chain.notices {
        writeln!(s, "note: {note}")?;
    }
    writeln!(s, "\njoint axes (base frame): joint i turns about z_(i-1) through o_(i-1)")?;
    writeln!(
        s,
        "{:>5}  {:<16} {:<9} {:>28}  {:>28}",
        "joint", "name", "kind", "axis point (m)", "axis direction"
    )?;
    for j in &out.joints {
        writeln!(
            s,
            "{:>5}  {:<16} {:<9} {}  {}",
            j.joint,
            j.name,
            j.kind,
            fmt3(&j.axis_point),
            fmt3(&j.axis_direction)
        )?;
    }
    writeln!(s, "\nlink frames (base frame)")?;
    writeln!(s, "{:>5}  {:<16} {:>28}  rotation rows", "link", "name", "position (m)")?;
    for l in &out.links {
        writeln!(
            s,
            "{:>5}  {:<16} {}  {} {} {}",
            l.link,
            l.name,
            fmt3(&l.position),
            fmt3(&l.rotation[0]),
            fmt3(&l.rotation[1]),
            fmt3(&l.rotation[2])
        )?;
    }
    let t = frames.tool_pose.translation.vector;
    writeln!(s, "\ntool frame origin: {}", fmt3(&arr3(&t)))?;
    writeln!(s, "tool Jacobian (rows vx vy vz wx wy wz; columns joints 1..{}):", out.dof)?;
    for (row, label) in out.jacobian.iter().zip(["vx", "vy", "vz", "wx", "wy", "wz"]) {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:>9.5}")).collect();
        writeln!(s, "  {label} {}", cells.join(" "))?;
    }
    Ok(s)
}

fn fmt3(v: &[f64; 3]) -> String {
    format!("[{:>8.4} {:>8.4} {:>8.4}]", v[0], v[1], v[2])
}
