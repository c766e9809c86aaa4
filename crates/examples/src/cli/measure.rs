//! `faultline measure`: the failure measures δ̂_i (or o_i of one link's object) and their
//! gradients at q.

use std::fmt::Write;

use faultline_composite::JointErrors;
use faultline_failures::{parse_failure, FailureScratch};
use faultline_kinematics::Frames;
use faultline_measures::{multi_object_gradients, MeasureScratch, Measures, Object};
use faultline_moments::link_moments;
use serde::Serialize;

use super::common::{CliError, CliResult, MeshPolicyArg, PhiArg, RobotArgs, WeightingArg};
use super::format;

/// Arguments of `faultline measure`.
#[derive(Debug, Clone, clap::Args)]
pub struct MeasureArgs {
    #[command(flatten)]
    robot: RobotArgs,
    /// Configuration: `zeros`, a named one (`home`), or n comma-separated values (rad or m).
    #[arg(long, allow_hyphen_values = true)]
    q: String,
    /// Point-error shape: `euclidean` (2(1 − cos q̃), eq. 3) or `path-length` (q̃², eq. 2).
    #[arg(long, value_enum, default_value_t = PhiArg::Euclidean)]
    phi: PhiArg,
    /// Failure model: `calibration:B` (one bound, or n), `locked:J=V[,K=W]` or `locked:V1,..,Vn`
    /// (`-` for a free joint), `free-swinging` (every joint) or `free-swinging:J`.
    #[arg(long, allow_hyphen_values = true)]
    failure: String,
    /// Interest objects: `geometry` (objects/collision/visual, ρ = 1) or `inertial` (ρ = mass density).
    #[arg(long, value_enum, default_value_t = WeightingArg::Geometry)]
    weighting: WeightingArg,
    /// What an open or inconsistently oriented mesh becomes: `hull`, `surface` or `error`.
    #[arg(long, value_enum, default_value_t = MeshPolicyArg::Hull)]
    mesh_policy: MeshPolicyArg,
    /// Give the single-object measures o_i(Ω_K) of link K's object instead of δ̂_i.
    #[arg(long)]
    link: Option<usize>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// One joint's row of `faultline measure --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct JointOut {
    /// The joint, 1..n.
    pub joint: usize,
    /// The failure model's outcome for this joint (`bounded`, `settled`, `stop-lower`, `neutral-...`).
    pub status: &'static str,
    /// q̃_i, rad or m.
    pub joint_error: f64,
    /// δ̂_i or o_i(Ω_K), ρ-units × m².
    pub measure: f64,
    /// ∂measure/∂q_j for j = 1..n.
    pub gradient: Vec<f64>,
}

/// The JSON of `faultline measure --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct MeasureOut {
    /// The chain's name.
    pub robot: String,
    /// `euclidean` or `path-length`.
    pub phi: &'static str,
    /// The failure spec as given.
    pub failure: String,
    /// `geometry` or `inertial`.
    pub weighting: &'static str,
    /// The link K of `--link`, if given.
    pub link: Option<usize>,
    /// One row per joint 1..n.
    pub joints: Vec<JointOut>,
    /// Σ_i of the measures.
    pub total: f64,
    /// The configuration measured at (rad or m), added for the table; not part of older readers.
    #[serde(skip)]
    pub q: Vec<f64>,
    /// What loading decided (typed notices, shown as sentences), for the table.
    #[serde(skip)]
    pub notes: Vec<String>,
}

/// Computes `faultline measure`'s report.
pub fn compute(args: &MeasureArgs) -> CliResult<MeasureOut> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let n = chain.dof();
    let q = robot.parse_q(&args.q)?;
    let weighting = args.weighting.weighting();
    let (moments, notices) = link_moments(chain, weighting, args.mesh_policy.policy())?;
    let model = parse_failure(&args.failure, &robot)?;
    let frames = Frames::at(chain, &q)?;
    let mut failure_ws = FailureScratch::new(n);
    let mut errors = JointErrors::zeros(n);
    model.evaluate(&frames, &mut failure_ws, &mut errors)?;
    let mut ws = MeasureScratch::new(n);
    let mut out = Measures::new(n);
    let phi = args.phi.kind().phi();
    match args.link {
        None => multi_object_gradients(&frames, &moments, phi, &errors, &mut ws, &mut out)?,
        Some(k) if (1..=n).contains(&k) => multi_object_gradients(
            &frames,
            &Object { link: k, moments: &moments[k] },
            phi,
            &errors,
            &mut ws,
            &mut out,
        )?,
        Some(link) => return Err(CliError::NoSuchLink { link, n }.into()),
    }
    // Only the notices of the links measured: the base (never moved) and, with --link K,
    // the other links do not enter the numbers.
    let measured: Vec<&str> = match args.link {
        Some(k) => vec![chain.bodies[k].name.as_str()],
        None => chain.bodies[1..].iter().map(|b| b.name.as_str()).collect(),
    };
    let notes = chain
        .notices
        .iter()
        .map(ToString::to_string)
        .chain(
            notices
                .iter()
                .filter(|n| n.link().is_some_and(|l| measured.contains(&l)))
                .map(ToString::to_string),
        )
        .collect();
    Ok(MeasureOut {
        robot: chain.name.clone(),
        phi: args.phi.kind().as_str(),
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
        q,
        notes,
    })
}

/// The table of a report: values below [`format::ZERO_BELOW`] of the largest measure (for
/// measures) or of the largest gradient entry (for gradients) print as 0.
pub fn table(report: &MeasureOut) -> Result<String, std::fmt::Error> {
    let mut s = String::new();
    let n = report.joints.len();
    let what = match report.link {
        None => "multi-object measure δ̂_i (all links)".to_string(),
        Some(k) => format!("object measure o_i of link {k}'s object"),
    };
    writeln!(s, "robot {} — {what}", report.robot)?;
    let q: Vec<String> = report.q.iter().map(|v| format!("{v}")).collect();
    writeln!(
        s,
        "phi {} — failure {} — weighting {} — q = [{}]",
        report.phi,
        report.failure,
        report.weighting,
        q.join(", ")
    )?;
    for note in &report.notes {
        writeln!(s, "note: {note}")?;
    }
    let measure_scale = format::scale_of(report.joints.iter().map(|j| &j.measure));
    let gradient_scale = format::scale_of(report.joints.iter().flat_map(|j| &j.gradient));
    writeln!(s, "\n{:>5} {:<26} {:>12} {:>14}  gradient ∂/∂q_1..q_{n}", "joint", "status", "q̃_i", "measure")?;
    for j in &report.joints {
        let g: Vec<String> = j.gradient.iter().map(|v| format::sci(*v, gradient_scale, 3, 10)).collect();
        writeln!(
            s,
            "{:>5} {:<26} {} {}  {}",
            j.joint,
            j.status,
            format::fixed(j.joint_error, 0.0, 6, 12),
            format::sci(j.measure, measure_scale, 6, 14),
            g.join(" ")
        )?;
    }
    writeln!(s, "\ntotal Σ measure = {}", format::sci(report.total, measure_scale, 6, 0))?;
    Ok(s)
}

/// Runs `faultline measure` and returns what to print.
pub fn run(args: &MeasureArgs) -> CliResult<String> {
    let report = compute(args)?;
    super::finite::check(&report)?;
    if args.json {
        return Ok(serde_json::to_string_pretty(&report)? + "\n");
    }
    Ok(table(&report)?)
}
