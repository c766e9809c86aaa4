//! `faultline frames`: forward kinematics at q.

use std::fmt::Write;

use faultline_kinematics::Frames;
use serde::Serialize;

use super::common::{arr3, rows3, CliResult, RobotArgs};
use super::format;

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

/// One joint of `faultline frames --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct JointOut {
    /// The joint, 1..n.
    pub joint: usize,
    /// Its name in the robot file.
    pub name: String,
    /// `revolute` or `prismatic`.
    pub kind: &'static str,
    /// A point on its axis, m, base frame.
    pub axis_point: [f64; 3],
    /// Its unit axis direction, base frame.
    pub axis_direction: [f64; 3],
}

/// One link frame of `faultline frames --json`.
#[derive(Debug, Serialize)]
pub struct LinkOut {
    /// The link, 1..n.
    pub link: usize,
    /// Its name.
    pub name: String,
    /// Frame origin, m, base frame.
    pub position: [f64; 3],
    /// Rotation matrix rows, base frame.
    pub rotation: [[f64; 3]; 3],
}

/// The JSON of `faultline frames --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct FramesOut {
    /// The chain's name.
    pub robot: String,
    /// n.
    pub dof: usize,
    /// Joints 1..n.
    pub joints: Vec<JointOut>,
    /// Link frames 1..n.
    pub links: Vec<LinkOut>,
    /// The tool Jacobian, 6 rows (vx vy vz wx wy wz) × n, base frame.
    pub jacobian: Vec<Vec<f64>>,
    /// The configuration (for the table).
    #[serde(skip)]
    pub q: Vec<f64>,
    /// Loader notices (for the table).
    #[serde(skip)]
    pub notes: Vec<String>,
    /// The tool frame's origin, m, base frame (for the table).
    #[serde(skip)]
    pub tool: [f64; 3],
}

/// Runs `faultline frames` and returns what to print.
pub fn run(args: &FramesArgs) -> CliResult<String> {
    let out = compute(args)?;
    super::finite::check(&out)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    Ok(table(&out)?)
}

/// Computes `faultline frames`'s report.
pub fn compute(args: &FramesArgs) -> CliResult<FramesOut> {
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
            .zip(frames.axes())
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
            .zip(frames.link_poses().iter().skip(1))
            .enumerate()
            .map(|(k, (name, pose))| LinkOut {
                link: k + 1,
                name: name.to_string(),
                position: arr3(&pose.translation.vector),
                rotation: rows3(&pose.rotation.to_rotation_matrix().into_inner()),
            })
            .collect(),
        jacobian: (0..6).map(|r| jac.row(r).iter().copied().collect()).collect(),
        notes: chain.notices.iter().map(ToString::to_string).collect(),
        tool: arr3(&frames.tool_pose().translation.vector),
        q,
    };
    Ok(out)
}

/// The table of a report (each vector's entries below [`format::ZERO_BELOW`] of its
/// largest print as 0; the Jacobian relative to its largest entry).
pub fn table(out: &FramesOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    writeln!(s, "robot {} — {} joints — q = {:?}", out.robot, out.dof, out.q)?;
    for note in &out.notes {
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
    writeln!(s, "\ntool frame origin: {}", fmt3(&out.tool))?;
    writeln!(s, "tool Jacobian (rows vx vy vz wx wy wz; columns joints 1..{}):", out.dof)?;
    let scale = format::scale_of(out.jacobian.iter().flatten());
    for (row, label) in out.jacobian.iter().zip(["vx", "vy", "vz", "wx", "wy", "wz"]) {
        let cells: Vec<String> = row.iter().map(|v| format::fixed(*v, scale, 5, 9)).collect();
        writeln!(s, "  {label} {}", cells.join(" "))?;
    }
    Ok(s)
}

fn fmt3(v: &[f64; 3]) -> String {
    format::vector3(v, 4, 8)
}
