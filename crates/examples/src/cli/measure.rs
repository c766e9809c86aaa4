//! `faultline measure`: the failure measures δ̂_i (or o_i of one link's object) and their
//! gradients at q.

use std::fmt::Write;

use faultline_composite::JointErrors;
use faultline_failures::{parse_failure, Workspace as FailureWorkspace};
use faultline_kinematics::Frames;
use faultline_measures::{multi_object_gradients, object_gradients, Measures, PhiKind, Workspace};
use faultline_moments::{link_moments, MeshPolicy, Weighting};
use serde::Serialize;

use super::common::{CliResult, RobotArgs};

/// Arguments of `faultline measure`.
#[derive(Debug, Clone, clap::Args)]
pub struct MeasureArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// Point-error shape: `euclidean` (2(1 − cos q̃), eq. 3) or `path-length` (q̃², eq. 2).
    #[arg(long, default_value = "euclidean")]
    phi: String,
    /// Failure model: `calibration:B` (one bound, or n), `locked:J=V[,K=W]` or `locked:V1,..,Vn`
    /// (`-` for a free joint), `free-swinging` (every joint) or `free-swinging:J`.
    #[arg(long, allow_hyphen_values = true)]
    failure: String,
    /// Interest objects: `geometry` (objects/collision/visual, ρ = 1; the default) or `inertial` (ρ = mass density).
    #[arg(long)]
    weighting: Option<String>,
    /// Give the single-object measures o_i(Ω_K) of link K's object instead of δ̂_i.
    #[arg(long)]
    link: Option<usize>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct JointOut {
    joint: usize,
    /// The failure model's outcome for this joint (`bounded`, `settled`, `stop-lower`, `neutral-...`).
    status: &'static str,
    joint_error: f64,
    measure: f64,
    gradient: Vec<f64>,
}

#[derive(Serialize)]
struct MeasureOut {
    robot: String,
    phi: &'static str,
    failure: String,
    weighting: &'static str,
    link: Option<usize>,
    joints: Vec<JointOut>,
    total: f64,
}

/// Runs `faultline measure` and returns what to print.
pub fn run(args: &MeasureArgs) -> CliResult<String> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let n = chain.dof();
    let q = robot.parse_q(&args.q)?;
    let phi_kind: PhiKind = args.phi.parse()?;
    let weighting: Weighting = args.weighting.as_deref().unwrap_or("geometry").parse()?;
    let (moments, notices) = link_moments(chain, weighting, MeshPolicy::Hull)?;
    let model = parse_failure(&args.failure, &robot)?;
    let frames = Frames::at(chain, &q)?;
    let mut failure_ws = FailureWorkspace::new(n);
    let mut errors = JointErrors::zeros(n);
    model.evaluate(&frames, &mut failure_ws, &mut errors)?;
    let mut ws = Workspace::new(n);
    let mut out = Measures::new(n);
    let phi = phi_kind.phi();
    match args.link {
        None => multi_object_gradients(&frames, &moments, phi, &errors, &mut ws, &mut out)?,
        Some(k) => {
            let m =
                moments.get(k).filter(|_| k >= 1).ok_or_else(|| format!("--link {k}: links are 1..={n}"))?;
            object_gradients(&frames, k, m, phi, &errors, &mut ws, &mut out)?
        }
    }
    let report = MeasureOut {
        robot: chain.name.clone(),
        phi: match phi_kind {
            PhiKind::Euclidean => "euclidean",
            PhiKind::PathLength => "path-length",
        },
        failure: args.failure.clone(),
        weighting: weighting.as_str(),
        link: args.link,
        joints: (0..n)
            .map(|i| JointOut {
                joint: i + 1,
                status: failure_ws.status[i].as_str(),
                joint_error: errors.value[i],
                measure: out.value[i],
                gradient: out.gradient_row(i).to_vec(),
            })
            .collect(),
        total: out.value.iter().sum(),
    };
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    let mut s = String::new();
    let what = match args.link {
        None => "multi-object measure δ̂_i (all links)".to_string(),
        Some(k) => format!("object measure o_i of link {k}'s object"),
    };
    writeln!(s, "robot {} — {what}", report.robot)?;
    writeln!(
        s,
        "phi {} — failure {} — weighting {} — q = {:?}",
        report.phi, report.failure, report.weighting, q
    )?;
    // Only the notices of the links measured: the base (never moved) and, with --link K,
    // the other links do not enter the numbers.
    let measured: Vec<&str> = match args.link {
        Some(k) => vec![chain.bodies[k].name.as_str()],
        None => chain.bodies[1..].iter().map(|b| b.name.as_str()).collect(),
    };
    for note in &chain.notices {
        writeln!(s, "note: {note}")?;
    }
    for note in notices.iter().filter(|n| n.link().is_some_and(|l| measured.contains(&l))) {
        writeln!(s, "note: {note}")?;
    }
    writeln!(s, "\n{:>5} {:<26} {:>12} {:>14}  gradient ∂/∂q_1..q_{n}", "joint", "status", "q̃_i", "measure")?;
    for j in &report.joints {
        let g: Vec<String> = j.gradient.iter().map(|v| format!("{v:>10.3e}")).collect();
        writeln!(
            s,
            "{:>5} {:<26} {:>12.6} {:>14.6e}  {}",
            j.joint,
            j.status,
            j.joint_error,
            j.measure,
            g.join(" ")
        )?;
    }
    writeln!(s, "\ntotal Σ measure = {:.6e}", report.total)?;
    Ok(s)
}
