//! `faultline moments`: each link's interest parameters m, h, I (paper eqs. 8-13), in the
//! link's own frame, for links 1..n.

use std::fmt::Write;

use faultline_moments::{link_moments, Weighting};
use serde::Serialize;

use super::common::{arr3, rows3, CliResult, MeshPolicyArg, RobotArgs, WeightingArg};
use super::format;

/// Arguments of `faultline moments`.
#[derive(Debug, Clone, clap::Args)]
pub struct MomentsArgs {
    #[command(flatten)]
    pub robot: RobotArgs,
    /// Weighting: `geometry` (each link's objects, else collision, else visual geometry;
    /// ρ = the shape's density or 1) or `inertial` (the URDF masses). Weighting is an
    /// analysis choice, not a robot-file setting.
    #[arg(long, value_enum, default_value_t = WeightingArg::Geometry)]
    pub weighting: WeightingArg,
    /// What an open or inconsistently oriented mesh becomes: `hull` (its convex hull's
    /// solid), `surface` (its surface, ρ per m²) or `error`.
    #[arg(long, value_enum, default_value_t = MeshPolicyArg::Hull)]
    pub mesh_policy: MeshPolicyArg,
    /// Print JSON instead of a table (notices then go to standard error).
    #[arg(long)]
    pub json: bool,
}

/// One link of `faultline moments --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct LinkOut {
    /// The link, 1..n.
    pub link: usize,
    /// Its name.
    pub name: String,
    /// m = ∫ρ dω.
    pub m: f64,
    /// h = ∫ρ r dω, link frame.
    pub h: [f64; 3],
    /// I = ∫ρ(‖r‖²E − r rᵀ) dω about the link frame origin, rows.
    #[serde(rename = "I")]
    pub inertia: [[f64; 3]; 3],
}

/// The JSON of `faultline moments --json` (a contract: add fields, never rename).
#[derive(Debug, Serialize)]
pub struct MomentsOut {
    /// The chain's name.
    pub robot: String,
    /// Links 1..n.
    pub links: Vec<LinkOut>,
    /// The weighting used (for the table).
    #[serde(skip)]
    pub weighting: Weighting,
    /// Loader notices (for the table, or standard error with --json).
    #[serde(skip)]
    pub notes: Vec<String>,
}

/// Computes `faultline moments`'s report.
pub fn compute(args: &MomentsArgs) -> CliResult<MomentsOut> {
    let robot = args.robot.load()?;
    let chain = &robot.chain;
    let weighting = args.weighting.weighting();
    // index k of `moments` is link k (0 = the base, which no joint moves: not printed)
    let (moments, notices) = link_moments(chain, weighting, args.mesh_policy.policy())?;
    let links: Vec<LinkOut> = chain
        .bodies
        .iter()
        .zip(&moments)
        .enumerate()
        .skip(1)
        .map(|(k, (body, m))| LinkOut {
            link: k,
            name: body.name.clone(),
            m: m.m,
            h: arr3(&m.h),
            inertia: rows3(&m.inertia),
        })
        .collect();
    let notes = notices.iter().map(ToString::to_string).collect();
    Ok(MomentsOut { robot: chain.name.clone(), links, weighting, notes })
}

/// The table of a report: each link's h and I entries below [`format::ZERO_BELOW`] of
/// that link's largest h or I entry print as 0.
pub fn table(out: &MomentsOut) -> Result<String, std::fmt::Error> {
    let unit = match out.weighting {
        Weighting::Geometry => {
            "ρ = shape density or 1 (per m, m², m³): m in ρ·m³, h in ρ·m⁴, I in ρ·m⁵ for solids"
        }
        Weighting::Inertial => "ρ = mass density: m in kg, h in kg·m, I in kg·m²",
    };
    let mut s = String::new();
    writeln!(
        s,
        "robot {}: moments of each link's object in its own frame ({} weighting)",
        out.robot,
        out.weighting.as_str()
    )?;
    writeln!(s, "{unit}; I about the link frame origin")?;
    writeln!(
        s,
        "{:>4}  {:<20} {:>12}  {:>12} {:>12} {:>12}  {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}",
        "link", "name", "m", "h_x", "h_y", "h_z", "I_xx", "I_yy", "I_zz", "I_xy", "I_xz", "I_yz"
    )?;
    for l in &out.links {
        let i = &l.inertia;
        let hs = format::scale_of(&l.h);
        let is = format::scale_of(i.iter().flatten());
        let h: Vec<String> = l.h.iter().map(|v| format::sci(*v, hs, 5, 12)).collect();
        let inertia: Vec<String> = [i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2]]
            .iter()
            .map(|v| format::sci(*v, is, 5, 12))
            .collect();
        writeln!(
            s,
            "{:>4}  {:<20} {}  {}  {}",
            l.link,
            l.name,
            format::sci(l.m, 0.0, 5, 12),
            h.join(" "),
            inertia.join(" ")
        )?;
    }
    for n in &out.notes {
        writeln!(s, "note: {n}")?;
    }
    Ok(s)
}

/// Runs `faultline moments` and returns what to print.
pub fn run(args: &MomentsArgs) -> CliResult<String> {
    let out = compute(args)?;
    super::finite::check(&out)?;
    if args.json {
        for n in &out.notes {
            eprintln!("note: {n}");
        }
        return Ok(serde_json::to_string_pretty(&out)? + "\n");
    }
    Ok(table(&out)?)
}

#[cfg(test)]
mod tests {
    use std::path::PathBuf;

    use super::*;

    fn panda_args(json: bool, weighting: WeightingArg) -> MomentsArgs {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
        MomentsArgs {
            robot: RobotArgs {
                robot: root.join(
                    "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf",
                ),
                base: Some("panda_link0".into()),
                tip: Some("panda_hand".into()),
                package_path: vec![root.join("fixtures/robots/panda")],
                xacro_arg: vec![],
            },
            weighting,
            mesh_policy: MeshPolicyArg::Hull,
            json,
        }
    }

    #[test]
    fn panda_json_has_links_1_to_n() {
        let text = run(&panda_args(true, WeightingArg::Geometry)).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let links = v["links"].as_array().unwrap();
        assert_eq!(links.len(), 7);
        assert_eq!(links[0]["link"], 1);
        assert_eq!(links[0]["name"], "panda_link1");
        // ρ = 1 m⁻³: m is the collision mesh's volume (trimesh: 2.975037899e-3 m³)
        assert!((links[0]["m"].as_f64().unwrap() - 2.975037899e-3).abs() < 1e-11);
        assert_eq!(links[0]["I"].as_array().unwrap().len(), 3);
        assert_eq!(links[0]["h"].as_array().unwrap().len(), 3);
    }

    #[test]
    fn panda_table_and_inertial() {
        let text = run(&panda_args(false, WeightingArg::Inertial)).unwrap();
        assert!(text.contains("panda_link7") && text.contains("inertial weighting"));
        assert!(!text.contains("panda_link0 "));
    }
}
