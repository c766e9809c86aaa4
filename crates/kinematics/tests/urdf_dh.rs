//! A D-H robot written as an equivalent URDF gives the same frames as `dh_chain`.
//!
//! URDF link `moving{i}` hangs on joint i at the origin of D-H frame i-1, moving about
//! its z; a fixed joint from it to link `frame{i}` places D-H frame i with origin
//! `Rz(θ) Tz(d) Tx(a) Rx(α)` (xyz = (a cos θ, a sin θ, d), rpy = (α, 0, θ)); a `tool` link
//! hangs on the last frame with a fixed offset.

use std::f64::consts::PI;
use std::fmt::Write;
use std::path::Path;

use faultline_kinematics::urdf::parse_urdf;
use faultline_kinematics::{dh_chain, Chain, DhLink, Frames, JointKind, LoadOptions};
use nalgebra::{Isometry3, Vector3};
use proptest::prelude::*;

const TOL: f64 = 1e-10;

/// The K-1207i table: from `fixtures/robots/k1207i.toml` when present, else the paper's Table I.
fn k1207i() -> Vec<DhLink> {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/robots/k1207i.toml");
    if let Ok(text) = std::fs::read_to_string(&file) {
        let v: toml::Value = toml::from_str(&text).expect("k1207i.toml parses");
        let links = v["link"].as_array().expect("[[link]]");
        return links
            .iter()
            .map(|l| {
                let f = |k: &str| l.get(k).and_then(|x| x.as_float()).unwrap_or(0.0);
                let kind = match l.get("kind").and_then(|x| x.as_str()) {
                    Some("prismatic") => JointKind::Prismatic,
                    _ => JointKind::Revolute,
                };
                DhLink { a: f("a"), d: f("d"), alpha: f("alpha"), theta: f("theta"), kind }
            })
            .collect();
    }
    let a = [-0.1016, 0.1016, -0.0857, 0.0857, -0.0591, 0.0591, 0.0];
    let d = [0.0, 0.0, 0.5461, 0.0, 0.5461, 0.0, 0.1778];
    let h = PI / 2.0;
    let alpha = [-h, h, -h, h, -h, h, 0.0];
    (0..7).map(|i| DhLink::revolute(a[i], d[i], alpha[i])).collect()
}

/// `(xyz, rpy)` of the fixed joint placing D-H frame i in the moving link's frame.
fn fixed_origin(l: &DhLink) -> ([f64; 3], [f64; 3]) {
    ([l.a * l.theta.cos(), l.a * l.theta.sin(), l.d], [l.alpha, 0.0, l.theta])
}

fn origin_tag(xyz: [f64; 3], rpy: [f64; 3]) -> String {
    format!("<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>", xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2])
}

/// The URDF text of a D-H table; `continuous[i]` writes revolute joint i as `continuous`.
fn dh_urdf(links: &[DhLink], continuous: &[bool], tool: ([f64; 3], [f64; 3])) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<robot name=\"dh\">\n  <link name=\"frame0\"/>\n");
    for (i, l) in links.iter().enumerate() {
        let k = i + 1;
        let ty = match l.kind {
            JointKind::Prismatic => "prismatic",
            JointKind::Revolute if continuous.get(i).copied().unwrap_or(false) => "continuous",
            JointKind::Revolute => "revolute",
        };
        let (xyz, rpy) = fixed_origin(l);
        writeln!(
            s,
            "  <link name=\"moving{k}\"/>\n  <link name=\"frame{k}\"/>\n  \
             <joint name=\"joint{k}\" type=\"{ty}\"><parent link=\"frame{i}\"/><child link=\"moving{k}\"/>\
             <axis xyz=\"0 0 1\"/><limit lower=\"-10\" upper=\"10\" effort=\"1\" velocity=\"1\"/></joint>\n  \
             <joint name=\"fixed{k}\" type=\"fixed\"><parent link=\"moving{k}\"/><child link=\"frame{k}\"/>{}</joint>",
            origin_tag(xyz, rpy)
        )
        .unwrap();
    }
    let n = links.len();
    writeln!(
        s,
        "  <link name=\"tool\"/>\n  <joint name=\"tool_joint\" type=\"fixed\"><parent link=\"frame{n}\"/>\
         <child link=\"tool\"/>{}</joint>\n</robot>",
        origin_tag(tool.0, tool.1)
    )
    .unwrap();
    s
}

fn pose(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Vector3::from(xyz).into(),
        nalgebra::UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn urdf_chain(links: &[DhLink], continuous: &[bool], tool: ([f64; 3], [f64; 3])) -> Chain {
    let text = dh_urdf(links, continuous, tool);
    parse_urdf(&text, Path::new("dh.urdf"), &LoadOptions::default()).expect("the D-H URDF parses").chain
}

fn max_abs(a: &nalgebra::Matrix4<f64>, b: &nalgebra::Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

/// Compares every frame of the URDF chain with the D-H chain at q.
fn compare(
    links: &[DhLink],
    continuous: &[bool],
    tool: ([f64; 3], [f64; 3]),
    q: &[f64],
) -> Result<(), String> {
    let urdf = urdf_chain(links, continuous, tool);
    let mut dh = dh_chain("dh", links).map_err(|e| e.to_string())?;
    dh.tool = pose(tool.0, tool.1);
    if urdf.dof() != links.len() {
        return Err(format!("URDF chain has {} joints, want {}", urdf.dof(), links.len()));
    }
    for (i, (j, l)) in urdf.joints.iter().zip(links).enumerate() {
        if j.kind != l.kind {
            return Err(format!("joint {} kind {:?}, want {:?}", i + 1, j.kind, l.kind));
        }
        let want_limits = !continuous.get(i).copied().unwrap_or(false) || l.kind == JointKind::Prismatic;
        if j.limits.is_some() != want_limits {
            return Err(format!("joint {} limits {:?}", i + 1, j.limits));
        }
    }
    let fu = Frames::at(&urdf, q).map_err(|e| e.to_string())?;
    let fd = Frames::at(&dh, q).map_err(|e| e.to_string())?;
    for (i, link) in links.iter().enumerate() {
        let (u, d) = (&fu.axes()[i], &fd.axes()[i]);
        let dp = (u.point - d.point).norm();
        let dz = (u.direction.into_inner() - d.direction.into_inner()).norm();
        if dp > TOL || dz > TOL {
            return Err(format!("joint {} axis differs: point {dp:e}, direction {dz:e}", i + 1));
        }
        // URDF chain link k is the moving link; D-H frame k is it times the fixed origin.
        let (xyz, rpy) = fixed_origin(link);
        let dk = max_abs(
            &(fu.link_poses()[i + 1] * pose(xyz, rpy)).to_homogeneous(),
            &fd.link_poses()[i + 1].to_homogeneous(),
        );
        if dk > TOL {
            return Err(format!("frame {} differs by {dk:e}", i + 1));
        }
    }
    let dt = max_abs(&fu.tool_pose().to_homogeneous(), &fd.tool_pose().to_homogeneous());
    if dt > TOL {
        return Err(format!("tool pose differs by {dt:e}"));
    }
    let dj = (fu.tool_jacobian() - fd.tool_jacobian()).abs().max();
    if dj > TOL {
        return Err(format!("tool Jacobian differs by {dj:e}"));
    }
    Ok(())
}

#[test]
fn k1207i_urdf_equals_dh_at_home_and_zero() {
    let links = k1207i();
    assert_eq!(links.len(), 7);
    let tool = ([0.01, -0.02, 0.1], [0.1, -0.2, 0.3]);
    compare(&links, &[], tool, &[0.0; 7]).unwrap();
    compare(&links, &[true; 7], tool, &[0.0, -1.2, -0.3, -1.6, 0.2, -0.9, 0.0]).unwrap();
    // The tip is the tool link by default, and the tool offset holds the last fixed joint too.
    let chain = urdf_chain(&links, &[], tool);
    assert_eq!(chain.bodies.last().unwrap().name, "moving7");
    assert_eq!(chain.bodies.last().unwrap().merged, ["frame7", "tool"]);
    assert_eq!(chain.bodies[0].name, "frame0");
}

#[test]
fn a_wrong_offset_is_detected() {
    // The comparison can fail: a URDF written with the wrong twist sign differs.
    let mut links = k1207i();
    let text = dh_urdf(&links, &[], ([0.0; 3], [0.0; 3]));
    links[2].alpha = -links[2].alpha;
    let urdf = parse_urdf(&text, Path::new("dh.urdf"), &LoadOptions::default()).unwrap().chain;
    let dh = dh_chain("dh", &links).unwrap();
    let q = [0.3, -1.0, 0.2, -1.1, 0.4, -0.5, 0.6];
    let (fu, fd) = (Frames::at(&urdf, &q).unwrap(), Frames::at(&dh, &q).unwrap());
    assert!(max_abs(&fu.tool_pose().to_homogeneous(), &fd.tool_pose().to_homogeneous()) > 1e-3);
}

fn dh_link() -> impl Strategy<Value = DhLink> {
    (-1.0..1.0f64, -1.0..1.0f64, -PI..PI, -PI..PI, any::<bool>()).prop_map(
        |(a, d, alpha, theta, prismatic)| DhLink {
            a,
            d,
            alpha,
            theta,
            kind: if prismatic { JointKind::Prismatic } else { JointKind::Revolute },
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn k1207i_urdf_equals_dh(q in prop::collection::vec(-PI..PI, 7), cont in prop::collection::vec(any::<bool>(), 7)) {
        let links = k1207i();
        let tool = ([0.0, 0.0, 0.1], [0.0, 0.0, 0.0]);
        prop_assert_eq!(compare(&links, &cont, tool, &q), Ok(()));
    }

    #[test]
    fn random_dh_tables_urdf_equals_dh(
        (links, q, cont) in (1usize..9).prop_flat_map(|n| (
            prop::collection::vec(dh_link(), n),
            prop::collection::vec(-2.0..2.0f64, n),
            prop::collection::vec(any::<bool>(), n),
        )),
        xyz in prop::array::uniform3(-0.5..0.5f64),
        rpy in prop::array::uniform3(-PI..PI),
    ) {
        prop_assert_eq!(compare(&links, &cont, (xyz, rpy), &q), Ok(()));
    }
}
