//! Bad URDF input: each case is rejected with the right error variant, and no input panics.

use std::path::{Path, PathBuf};

use faultline_kinematics::strategies::{mutated, run_counted};
use faultline_kinematics::urdf::{load_urdf, parse_urdf};
use faultline_kinematics::{
    Element, Item, KinematicsError, LinkRole, LoadOptions, Notice, ParameterProblem as P, RobotDescription,
    UrdfProblem,
};
use proptest::prelude::*;

fn opts(base: Option<&str>, tip: Option<&str>) -> LoadOptions {
    LoadOptions {
        base: base.map(String::from),
        tip: tip.map(String::from),
        package_paths: vec![],
        xacro_args: vec![],
    }
}

fn parse(text: &str, options: &LoadOptions) -> Result<RobotDescription, KinematicsError> {
    parse_urdf(text, Path::new("/nonexistent/test.urdf"), options)
}

/// A robot `t` with links a → b → c (revolute j1, j2) and any extra XML inside `<robot>`.
fn arm(extra: &str) -> String {
    format!(
        r#"<robot name="t">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/>
    <origin xyz="0 0 0.5"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  {extra}
</robot>"#
    )
}

/// One joint `j` of `ty` from a to b with the given inner XML.
fn one_joint(ty: &str, inner: &str) -> String {
    format!(
        r#"<robot name="t"><link name="a"/><link name="b"/>
  <joint name="j" type="{ty}"><parent link="a"/><child link="b"/>{inner}</joint></robot>"#
    )
}

const LIM: &str = r#"<limit lower="-1" upper="1" effort="1" velocity="1"/>"#;

#[test]
fn the_reference_arm_parses() {
    // The base case of most tests below is valid; each error comes from the change made.
    let r = parse(&arm(""), &opts(None, None)).unwrap();
    assert_eq!(r.chain.dof(), 2);
    assert_eq!(r.chain.name, "t");
    assert!(parse(&one_joint("revolute", LIM), &opts(None, None)).is_ok());
    assert!(parse(&one_joint("continuous", ""), &opts(None, None)).unwrap().chain.joints[0].limits.is_none());
}

#[test]
fn malformed_xml_is_a_urdf_error() {
    for text in [
        "",
        "not xml at all",
        "<robot name=\"t\"><link name=\"a\"></robot>",
        "<robot name=\"t\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>",
        "<robot name=\"t\"><link/></robot>",
        "<robot name=\"t\"></robot>",
    ] {
        match parse(text, &opts(None, None)) {
            Err(KinematicsError::UrdfXml { path, .. })
            | Err(KinematicsError::Urdf {
                path,
                problem:
                    UrdfProblem::NoLinks
                    | UrdfProblem::Empty
                    | UrdfProblem::NotXml { .. }
                    | UrdfProblem::Truncated { .. }
                    | UrdfProblem::RootNotRobot { .. },
            }) => {
                assert_eq!(path, PathBuf::from("/nonexistent/test.urdf"))
            }
            other => panic!("{text:?}: expected UrdfXml, got {other:?}"),
        }
    }
}

#[test]
fn unknown_joint_type_or_missing_attribute_is_a_urdf_error() {
    assert!(matches!(
        parse(&one_joint("hinge", ""), &opts(None, None)),
        Err(KinematicsError::UrdfXml { .. })
    ));
    let no_type = r#"<robot name="t"><link name="a"/><link name="b"/>
      <joint name="j"><parent link="a"/><child link="b"/></joint></robot>"#;
    assert!(matches!(parse(no_type, &opts(None, None)), Err(KinematicsError::UrdfXml { .. })));
}

#[test]
fn missing_joint_child_is_a_urdf_error() {
    let no_child = r#"<robot name="t"><link name="a"/><link name="b"/>
      <joint name="j" type="fixed"><parent link="a"/></joint></robot>"#;
    assert!(matches!(parse(no_child, &opts(None, None)), Err(KinematicsError::UrdfXml { .. })));
    let missing = arm(r#"<joint name="j3" type="fixed"><parent link="c"/><child link="nowhere"/></joint>"#);
    match parse(&missing, &opts(None, None)) {
        Err(KinematicsError::Urdf { problem: UrdfProblem::MissingLink { joint, role, link }, .. }) => {
            assert_eq!((joint.as_str(), role, link.as_str()), ("j3", LinkRole::Child, "nowhere"))
        }
        other => panic!("expected Urdf, got {other:?}"),
    }
    let missing_parent =
        arm(r#"<link name="d"/><joint name="j3" type="fixed"><parent link="x"/><child link="d"/></joint>"#);
    assert!(matches!(
        parse(&missing_parent, &opts(None, None)),
        Err(KinematicsError::Urdf { problem: UrdfProblem::MissingLink { role: LinkRole::Parent, link, .. }, .. }) if link == "x"
    ));
}

#[test]
fn duplicate_names_and_two_parents_are_urdf_errors() {
    let dup_link = arm(r#"<link name="b"/>"#);
    assert!(
        matches!(parse(&dup_link, &opts(None, None)), Err(KinematicsError::Urdf { problem: UrdfProblem::DuplicateLink { link }, .. }) if link == "b")
    );
    let dup_joint =
        arm(r#"<link name="d"/><joint name="j1" type="fixed"><parent link="c"/><child link="d"/></joint>"#);
    assert!(
        matches!(parse(&dup_joint, &opts(None, None)), Err(KinematicsError::Urdf { problem: UrdfProblem::DuplicateJoint { joint }, .. }) if joint == "j1")
    );
    let two_parents = arm(r#"<joint name="j3" type="fixed"><parent link="a"/><child link="c"/></joint>"#);
    assert!(
        matches!(parse(&two_parents, &opts(None, None)), Err(KinematicsError::Urdf { problem: UrdfProblem::TwoParents { link, first, second }, .. })
            if (link.as_str(), first.as_str(), second.as_str()) == ("c", "j2", "j3"))
    );
}

#[test]
fn cycles_and_two_roots_are_rejected() {
    // a → b → c → a: every link has a parent.
    let cycle = arm(r#"<joint name="j3" type="fixed"><parent link="c"/><child link="a"/></joint>"#);
    assert!(matches!(
        parse(&cycle, &opts(None, None)),
        Err(KinematicsError::Urdf { problem: UrdfProblem::NoRoot, .. })
    ));
    // a root plus a separate cycle d → e → d.
    let side_cycle = arm(r#"<link name="d"/><link name="e"/>
        <joint name="j3" type="fixed"><parent link="d"/><child link="e"/></joint>
        <joint name="j4" type="fixed"><parent link="e"/><child link="d"/></joint>"#);
    assert!(
        matches!(parse(&side_cycle, &opts(None, None)), Err(KinematicsError::Urdf { problem: UrdfProblem::Cycle { links }, .. }) if links == ["d", "e"])
    );
    let self_loop = arm(r#"<joint name="j3" type="fixed"><parent link="c"/><child link="c"/></joint>"#);
    assert!(matches!(
        parse(&self_loop, &opts(None, None)),
        Err(KinematicsError::Urdf { problem: UrdfProblem::SelfLoop { joint, link }, .. }) if joint == "j3" && link == "c"
    ));
    // Two roots: the base is ambiguous unless named.
    let two_roots = arm(r#"<link name="z"/>"#);
    match parse(&two_roots, &opts(None, None)) {
        Err(KinematicsError::Ambiguous { which: "base", candidates, .. }) => assert_eq!(candidates, "a, z"),
        other => panic!("expected Ambiguous base, got {other:?}"),
    }
    let named = parse(&two_roots, &opts(Some("a"), None)).unwrap();
    assert_eq!(named.chain.dof(), 2);
    assert!(named
        .chain
        .notices
        .iter()
        .any(|n| matches!(n, Notice::IgnoredLinks { base, links } if base == "a" && *links == ["z"])));
}

#[test]
fn unknown_base_or_tip_lists_the_links() {
    for o in [opts(None, Some("d")), opts(Some("d"), None)] {
        match parse(&arm(""), &o) {
            Err(KinematicsError::UnknownLink { link, candidates, .. }) => {
                assert_eq!(link, "d");
                assert_eq!(candidates, "a, b, c");
            }
            other => panic!("expected UnknownLink, got {other:?}"),
        }
    }
}

#[test]
fn tip_not_below_base_is_not_a_chain() {
    match parse(&arm(""), &opts(Some("c"), Some("a"))) {
        Err(KinematicsError::NotAChain { base, tip, .. }) => {
            assert_eq!((base.as_str(), tip.as_str()), ("c", "a"))
        }
        other => panic!("expected NotAChain, got {other:?}"),
    }
    // A sibling branch is not below either.
    let branch = arm(r#"<link name="d"/><joint name="j3" type="revolute"><parent link="b"/><child link="d"/>
        <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#);
    assert!(matches!(parse(&branch, &opts(Some("c"), Some("d"))), Err(KinematicsError::NotAChain { .. })));
}

#[test]
fn ambiguous_default_tip_lists_the_candidates() {
    let branch =
        arm(r#"<link name="d"/><joint name="j3" type="prismatic"><parent link="b"/><child link="d"/>
        <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#);
    match parse(&branch, &opts(None, None)) {
        Err(KinematicsError::Ambiguous { which: "tip", candidates, .. }) => assert_eq!(candidates, "c, d"),
        other => panic!("expected Ambiguous tip, got {other:?}"),
    }
    // Naming the tip resolves it; the other branch is held at 0 and merged.
    let r = parse(&branch, &opts(None, Some("d"))).unwrap();
    assert_eq!(r.chain.joints.iter().map(|j| j.name.as_str()).collect::<Vec<_>>(), ["j1", "j3"]);
    assert_eq!(r.chain.bodies[1].merged, ["c"]);
    // Two fixed leaves on the last link tie too; a fixed leaf on an earlier link does not.
    let two_leaves =
        arm(r#"<link name="cam"/><joint name="jc" type="fixed"><parent link="c"/><child link="cam"/></joint>
        <link name="tcp"/><joint name="jt" type="fixed"><parent link="c"/><child link="tcp"/></joint>"#);
    assert!(matches!(
        parse(&two_leaves, &opts(None, None)),
        Err(KinematicsError::Ambiguous { which: "tip", candidates, .. }) if candidates == "cam, tcp"
    ));
    let early_leaf = arm(
        r#"<link name="cam"/><joint name="jc" type="fixed"><parent link="b"/><child link="cam"/></joint>"#,
    );
    let r = parse(&early_leaf, &opts(None, None)).unwrap();
    assert_eq!(r.chain.bodies[2].name, "c");
    assert_eq!(r.chain.bodies[1].merged, ["cam"]);
    // But a mimic branch does not count.
    let mimic = arm(r#"<link name="d"/><joint name="j3" type="revolute"><parent link="b"/><child link="d"/>
        <mimic joint="j2"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#);
    assert_eq!(parse(&mimic, &opts(None, None)).unwrap().chain.bodies[2].name, "c");
}

#[test]
fn floating_planar_spherical_on_the_chain_are_unsupported() {
    for ty in ["floating", "planar", "spherical"] {
        match parse(&one_joint(ty, ""), &opts(None, Some("b"))) {
            Err(KinematicsError::UnsupportedJoint { joint, kind, .. }) => {
                assert_eq!((joint.as_str(), kind.as_str()), ("j", ty))
            }
            other => panic!("{ty}: expected UnsupportedJoint, got {other:?}"),
        }
    }
    // Off the chain, a floating joint is held at its origin with a notice.
    let side = arm(
        r#"<link name="d"/><joint name="jf" type="floating"><parent link="b"/><child link="d"/></joint>"#,
    );
    let r = parse(&side, &opts(None, None)).unwrap();
    assert_eq!(r.chain.bodies[1].merged, ["d"]);
    assert!(r.chain.notices.iter().any(|n| matches!(n,
        Notice::HeldAtOrigin { joint, kind: "floating", link, into } if joint == "jf" && link == "d" && into == "b")));
}

#[test]
fn mimic_on_the_chain_is_rejected() {
    let text = arm(r#"<link name="d"/><joint name="j3" type="revolute"><parent link="c"/><child link="d"/>
        <mimic joint="j2" multiplier="2"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#);
    match parse(&text, &opts(None, Some("d"))) {
        Err(KinematicsError::MimicOnChain { joint, mimicked, .. }) => {
            assert_eq!((joint.as_str(), mimicked.as_str()), ("j3", "j2"))
        }
        other => panic!("expected MimicOnChain, got {other:?}"),
    }
}

fn assert_invalid(text: &str, item: Item, name: &str, problem: impl Fn(&P) -> bool) {
    match parse(text, &opts(None, None)) {
        Err(KinematicsError::InvalidParameter { item: i, name: n, path, problem: p }) => {
            assert_eq!((i, n.as_str()), (item, name));
            assert_eq!(path, PathBuf::from("/nonexistent/test.urdf"));
            assert!(problem(&p), "unexpected problem {p:?}");
        }
        other => panic!("expected InvalidParameter {item} {name}, got {other:?}"),
    }
}

#[test]
fn lower_above_upper_is_invalid() {
    assert_invalid(
        &one_joint("revolute", r#"<limit lower="1" upper="-1" effort="1" velocity="1"/>"#),
        Item::Joint,
        "j",
        |p| matches!(p, P::LimitReversed { lower, upper } if (*lower, *upper) == (1.0, -1.0)),
    );
    assert_invalid(
        &one_joint("prismatic", r#"<limit lower="0.2" upper="0.1" effort="1" velocity="1"/>"#),
        Item::Joint,
        "j",
        |p| matches!(p, P::LimitReversed { .. }),
    );
    assert_invalid(
        &one_joint("revolute", r#"<limit lower="nan" upper="1" effort="1" velocity="1"/>"#),
        Item::Joint,
        "j",
        |p| matches!(p, P::LimitNotANumber { .. }),
    );
    assert_invalid(
        &one_joint("revolute", r#"<limit lower="-inf" upper="1" effort="1" velocity="1"/>"#),
        Item::Joint,
        "j",
        |p| matches!(p, P::LimitOneSided { .. }),
    );
    // URDF 1.2: omitted bounds mean no limit; bounds on one side only are refused.
    let v12 = |inner: &str| {
        one_joint("prismatic", inner).replacen("<robot name=\"t\">", "<robot name=\"t\" version=\"1.2\">", 1)
    };
    let r = parse(&v12(r#"<limit effort="1" velocity="1"/>"#), &opts(None, None)).unwrap();
    assert!(r.chain.joints[0].limits.is_none());
    assert_invalid(&v12(r#"<limit lower="0" effort="1" velocity="1"/>"#), Item::Joint, "j", |p| {
        matches!(p, P::LimitOneSided { .. })
    });
    // lower == upper == 0 (a missing <limit> in URDF 1.0) is kept, with a notice.
    let r = parse(&one_joint("revolute", ""), &opts(None, None)).unwrap();
    let l = r.chain.joints[0].limits.unwrap();
    assert_eq!((l.lower, l.upper), (0.0, 0.0));
    assert!(r
        .chain
        .notices
        .iter()
        .any(|n| matches!(n, Notice::ImmovableJoint { joint, .. } if joint == "j")));
    assert!(r.chain.notices.iter().any(|n| n.to_string().contains("cannot move")));
}

#[test]
fn nan_or_infinite_numbers_are_invalid() {
    let origin = |p: &P| matches!(p, P::OriginNotFinite { element: Element::Joint, .. });
    assert_invalid(
        &one_joint("revolute", &format!(r#"<origin xyz="0 nan 0"/>{LIM}"#)),
        Item::Joint,
        "j",
        origin,
    );
    assert_invalid(&one_joint("fixed", r#"<origin xyz="0 0 0" rpy="inf 0 0"/>"#), Item::Joint, "j", origin);
    // (amax skips the NaN: the normalized axis is caught by the chain's unit-axis check)
    assert_invalid(
        &one_joint("revolute", &format!(r#"<axis xyz="0 NaN 1"/>{LIM}"#)),
        Item::Joint,
        "j",
        |p| matches!(p, P::AxisZero { .. } | P::AxisNotUnit),
    );
    let bad_inertial = r#"<robot name="t"><link name="a"><inertial><origin xyz="nan 0 0"/><mass value="1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#;
    assert_invalid(bad_inertial, Item::Link, "a", |p| {
        matches!(p, P::OriginNotFinite { element: Element::Inertial, .. })
    });
    let bad_mass = r#"<robot name="t"><link name="a"><inertial><mass value="-1"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>"#;
    assert_invalid(bad_mass, Item::Link, "a", |p| matches!(p, P::NegativeMass { mass } if *mass == -1.0));
    let bad_shape = r#"<robot name="t"><link name="a"><collision><origin xyz="0 0 nan"/>
      <geometry><sphere radius="1"/></geometry></collision></link></robot>"#;
    assert_invalid(bad_shape, Item::Link, "a", |p| {
        matches!(p, P::OriginNotFinite { element: Element::Collision, .. })
    });
    // Finite numbers whose composition overflows.
    let overflow = r#"<robot name="t"><link name="a"/><link name="b"/><link name="c"><visual>
      <geometry><sphere radius="1"/></geometry></visual></link>
      <joint name="f1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="1e308 0 0"/><axis xyz="0 0 1"/></joint>
      <joint name="f2" type="fixed"><parent link="b"/><child link="c"/><origin xyz="1e308 0 0"/></joint></robot>"#;
    assert!(matches!(
        parse(overflow, &opts(None, None)),
        Err(KinematicsError::InvalidParameter {
            problem: P::MergedPlacementNotFinite | P::ToolOrBaseNotFinite | P::TooLarge { .. },
            ..
        })
    ));
    assert!(matches!(
        parse(overflow, &opts(None, Some("b"))),
        Err(KinematicsError::InvalidParameter { item: Item::Joint, name, problem: P::TooLarge { .. }, .. }) if name == "f1"
    ));
    let bad_radius = r#"<robot name="t"><link name="a"><visual>
      <geometry><cylinder radius="-1" length="1"/></geometry></visual></link></robot>"#;
    assert_invalid(bad_radius, Item::Link, "a", |p| {
        matches!(p, P::GeometryInvalid { element: Element::Visual, geometry: "<cylinder> radius/length", .. })
    });
}

#[test]
fn zero_axis_is_invalid() {
    let zero = |p: &P| matches!(p, P::AxisZero { .. });
    assert_invalid(&one_joint("revolute", &format!(r#"<axis xyz="0 0 0"/>{LIM}"#)), Item::Joint, "j", zero);
    assert_invalid(
        &one_joint("prismatic", &format!(r#"<axis xyz="0 0 1e-300"/>{LIM}"#)),
        Item::Joint,
        "j",
        zero,
    );
    assert_invalid(&one_joint("continuous", r#"<axis xyz="0 0 0"/>"#), Item::Joint, "j", zero);
    // Without <axis> the axis is x (URDF spec); a huge axis is fine.
    let r = parse(&one_joint("revolute", LIM), &opts(None, None)).unwrap();
    assert_eq!(r.chain.joints[0].axis.into_inner(), nalgebra::Vector3::x());
    let r = parse(&one_joint("revolute", &format!(r#"<axis xyz="0 1e300 1e300"/>{LIM}"#)), &opts(None, None))
        .unwrap();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((r.chain.joints[0].axis.into_inner() - nalgebra::Vector3::new(0.0, h, h)).norm() < 1e-15);
    // A fixed joint's axis is irrelevant; a non-unit axis is normalized.
    let fixed_zero_axis = arm(
        r#"<link name="d"/><joint name="f" type="fixed"><parent link="c"/><child link="d"/><axis xyz="0 0 0"/></joint>"#,
    );
    assert!(parse(&fixed_zero_axis, &opts(None, Some("d"))).is_ok());
    let r =
        parse(&one_joint("revolute", &format!(r#"<axis xyz="0 3 4"/>{LIM}"#)), &opts(None, None)).unwrap();
    assert!((r.chain.joints[0].axis.into_inner() - nalgebra::Vector3::new(0.0, 0.6, 0.8)).norm() < 1e-15);
}

#[test]
fn unknown_package_is_package_not_found() {
    let text = r#"<robot name="t"><link name="a"><visual><geometry>
      <mesh filename="package://faultline_no_such_package_xyz/meshes/a.stl"/></geometry></visual></link></robot>"#;
    match parse(
        text,
        &LoadOptions { package_paths: vec![PathBuf::from("/nonexistent/pkgs")], ..opts(None, None) },
    ) {
        Err(KinematicsError::PackageNotFound { path, uri, package, searched }) => {
            assert_eq!(path, PathBuf::from("/nonexistent/test.urdf"));
            assert_eq!(uri, "package://faultline_no_such_package_xyz/meshes/a.stl");
            assert_eq!(package, "faultline_no_such_package_xyz");
            assert!(searched.starts_with("/nonexistent/pkgs, "), "{searched}");
            assert!(searched.contains("/nonexistent"), "{searched}");
        }
        other => panic!("expected PackageNotFound, got {other:?}"),
    }
    // A missing mesh file in a relative path is not an error here.
    let rel = r#"<robot name="t"><link name="a"><visual><geometry>
      <mesh filename="meshes/missing.stl"/></geometry></visual></link><link name="b"/>
      <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>"#;
    assert!(parse(rel, &opts(None, None)).is_ok());
}

#[test]
fn a_missing_file_is_an_io_error() {
    assert!(matches!(
        load_urdf(Path::new("/nonexistent/robot.urdf"), &opts(None, None)),
        Err(KinematicsError::Io { .. })
    ));
}

#[test]
fn deep_nesting_is_rejected_without_recursion() {
    let deep = format!("<robot name=\"t\">{}{}</robot>", "<a>".repeat(100_000), "</a>".repeat(100_000));
    assert!(matches!(
        parse(&deep, &opts(None, None)),
        Err(KinematicsError::Urdf { problem: UrdfProblem::TooDeep { max: 256 }, .. })
    ));
}

fn panda_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf")
}

fn panda_text() -> String {
    std::fs::read_to_string(panda_path()).unwrap()
}

/// Whether `text`, read as the Panda's file (so its `package://` meshes resolve), parses
/// to the chain ending at the hand.
fn parses_as_panda(text: &str) -> bool {
    parse_urdf(text, &panda_path(), &opts(None, Some("panda_hand"))).is_ok()
}

fn fuzz_config() -> ProptestConfig {
    ProptestConfig { source_file: Some(file!()), ..ProptestConfig::with_cases(256) }
}

/// Random bytes (bare, and inside a `<robot>` element) and the Panda URDF with one to three
/// bytes flipped, inserted or deleted never panic the parser; the mutated files (half the
/// cases) parse to the hand about a quarter of the time, and at least a sixteenth of all
/// cases must.
#[test]
fn random_or_mutated_bytes_never_panic() {
    let config = fuzz_config();
    let min = (config.cases as usize).div_ceil(16);
    let strategy = prop_oneof![
        prop::collection::vec(any::<u8>(), 0..400).prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
        mutated(panda_text()),
    ];
    run_counted("random_or_mutated_bytes_never_panic", config, strategy, min, |text| {
        let _ = parse(&format!("<robot name=\"r\">{text}</robot>"), &opts(None, None));
        let _ = parse(&text, &opts(None, None));
        Ok(usize::from(parses_as_panda(&text)))
    });
}

/// Truncations of the Panda URDF and single-byte overwrites never panic, with the full
/// chain or a sub-chain; about three in eight overwritten files still parse to the hand
/// (a byte in a comment, a name, a digit), and at least a quarter of them must.
#[test]
fn truncated_or_mutated_urdf_never_panics() {
    let config = fuzz_config();
    let min = (config.cases as usize).div_ceil(4);
    let text = panda_text();
    let strategy = (0usize..20_000, 0usize..20_000, any::<u8>());
    run_counted("truncated_or_mutated_urdf_never_panics", config, strategy, min, |(cut, at, byte)| {
        let mut end = cut.min(text.len());
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        let _ = parse(&text[..end], &opts(None, Some("panda_hand")));
        let mut bytes = text.clone().into_bytes();
        let i = at % bytes.len();
        bytes[i] = byte;
        let mutated = String::from_utf8_lossy(&bytes);
        let _ = parse(&mutated, &opts(None, None));
        let _ = parse(&mutated, &opts(Some("panda_link3"), Some("panda_link7")));
        Ok(usize::from(parses_as_panda(&mutated)))
    });
}

proptest! {
    #![proptest_config(fuzz_config())]

    #[test]
    fn random_trees_never_panic(parents in prop::collection::vec((0usize..8, 0usize..7), 0..10), base in 0usize..9, tip in 0usize..9) {
        let types = ["fixed", "revolute", "continuous", "prismatic", "floating", "planar", "spherical"];
        let mut s = String::from("<robot name=\"r\">");
        for l in 0..8 {
            s.push_str(&format!("<link name=\"l{l}\"/>"));
        }
        for (i, (p, ty)) in parents.iter().enumerate() {
            let mimic = if i % 3 == 2 { "<mimic joint=\"j0\"/>" } else { "" };
            s.push_str(&format!(
                "<joint name=\"j{i}\" type=\"{}\"><parent link=\"l{p}\"/><child link=\"l{}\"/>{mimic}{LIM}</joint>",
                types[*ty], (p + i + 1) % 8
            ));
        }
        s.push_str("</robot>");
        let name = |k: usize| (k < 8).then(|| format!("l{k}"));
        let _ = parse(&s, &LoadOptions { base: name(base), tip: name(tip), package_paths: vec![], xacro_args: vec![] });
    }
}

/// Regression: a chain with no movable joint (only fixed joints, or base = tip) printed an
/// empty table; it is a typed error naming base and tip.
#[test]
fn chain_without_movable_joints_is_an_error() {
    let fixed = r#"<robot name="t"><link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#;
    let e = parse(fixed, &opts(None, Some("b"))).unwrap_err();
    assert!(
        matches!(&e, KinematicsError::NoMovableJoints { base, tip, .. } if base == "a" && tip == "b"),
        "{e}"
    );
    let e = parse(&arm(""), &opts(Some("b"), Some("b"))).unwrap_err();
    assert!(matches!(&e, KinematicsError::NoMovableJoints { .. }), "{e}");
}

/// Regression: `<mimic>` naming a missing joint, itself, or a cycle was accepted.
#[test]
fn mimic_missing_self_or_cycle_is_an_error() {
    let extra = |m: &str| {
        arm(&format!(
            r#"<link name="d"/><link name="e"/>
  <joint name="m1" type="revolute"><parent link="a"/><child link="d"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="{m}"/></joint>
  <joint name="m2" type="revolute"><parent link="a"/><child link="e"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="m1"/></joint>"#
        ))
    };
    let e = parse(&extra("nope"), &opts(None, Some("c"))).unwrap_err();
    assert!(matches!(&e, KinematicsError::Urdf { problem: UrdfProblem::MimicMissing { .. }, .. }), "{e}");
    let e = parse(&extra("m1"), &opts(None, Some("c"))).unwrap_err();
    assert!(matches!(&e, KinematicsError::Urdf { problem: UrdfProblem::MimicSelf { .. }, .. }), "{e}");
    let e = parse(&extra("m2"), &opts(None, Some("c"))).unwrap_err();
    assert!(matches!(&e, KinematicsError::Urdf { problem: UrdfProblem::MimicCycle { .. }, .. }), "{e}");
    // A mimic of a real joint is fine (held off the chain).
    parse(&extra("j1"), &opts(None, Some("c"))).unwrap();
}

/// Regression: truncated XML, non-XML and TOML in a .urdf all said "No elements found";
/// each now says what it is.
#[test]
fn empty_truncated_non_xml_and_wrong_root_say_what_they_are() {
    let problem = |text: &str| match parse(text, &opts(None, None)).unwrap_err() {
        KinematicsError::Urdf { problem, .. } => problem,
        other => panic!("{text:?}: {other}"),
    };
    assert_eq!(problem("  \n"), UrdfProblem::Empty);
    assert_eq!(problem("name = \"toml\"\n[[link]]\n"), UrdfProblem::NotXml { first: 'n' });
    assert_eq!(problem("<html><body/></html>"), UrdfProblem::RootNotRobot { root: "html".into() });
    let full = arm("");
    let cut = &full[..full.len() / 2];
    assert!(matches!(problem(cut), UrdfProblem::Truncated { open } if open >= 1), "{cut}");
}

/// Regression: a URDF reader message could run to tens of kilobytes on one line; what an
/// error echoes is capped.
#[test]
fn long_reader_messages_are_capped() {
    let name = "x".repeat(20_000);
    let text =
        format!(r#"<robot name="t"><link name="a"/><joint name="{name}" type="bogus"></joint></robot>"#);
    let e = parse(&text, &opts(None, None)).unwrap_err();
    assert!(e.to_string().chars().count() < 600, "{} characters", e.to_string().len());
}

/// Regression: 10⁴ tip candidates were all listed in one message (hundreds of kB).
#[test]
fn many_tip_candidates_are_capped_in_the_message() {
    let mut text = String::from(r#"<robot name="t"><link name="a"/>"#);
    for k in 0..2000 {
        text += &format!(
            r#"<link name="leaf{k}"/><joint name="j{k}" type="revolute"><parent link="a"/><child link="leaf{k}"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
        );
    }
    text += "</robot>";
    let e = parse(&text, &opts(None, None)).unwrap_err();
    assert!(matches!(e, KinematicsError::Ambiguous { .. }), "{e}");
    assert!(e.to_string().chars().count() < 600, "{} characters", e.to_string().chars().count());
}

/// Regression (found by the `urdf` fuzz target): `xmlns:xmlns` made urdf-rs's XML reader
/// panic ("No namespace prefix bound"); the CLI printed the panic. It is a typed error.
#[test]
fn xmlns_xmlns_prefix_is_an_error_not_a_panic() {
    for text in [
        r#"<robot xmlns:xmlns="t"/>"#,
        &arm("").replace("<robot name=\"t\">", "<robot name=\"t\" xmlns:xmlns=\"t\">"),
    ] {
        let e = parse(text, &opts(None, None)).unwrap_err();
        assert!(
            matches!(e, KinematicsError::UrdfReaderPanicked { .. } | KinematicsError::UrdfXml { .. }),
            "{e}"
        );
    }
}

/// Regression: `<geometry/>` was urdf-rs's "Expected token &XmlEvent::Characters(ref name)
/// | …, found EndElement(geometry)", and a shape without its attribute or an unknown shape
/// named no link; each is now a problem naming the link and the element.
#[test]
fn regression_empty_or_unknown_geometry_named_no_link() {
    type Expect = fn(&UrdfProblem) -> bool;
    let cases: [(&str, Expect); 6] = [
        (
            r#"<link name="g"><collision><geometry/></collision></link>"#,
            |p| matches!(p, UrdfProblem::EmptyGeometry { link, element: "collision" } if link == "g"),
        ),
        (
            r#"<link name="g"><visual><geometry>  </geometry></visual></link>"#,
            |p| matches!(p, UrdfProblem::EmptyGeometry { link, element: "visual" } if link == "g"),
        ),
        (
            r#"<link name="g"><visual><geometry><cube size="1 1 1"/></geometry></visual></link>"#,
            |p| matches!(p, UrdfProblem::UnknownShape { link, shape, .. } if link == "g" && shape == "cube"),
        ),
        (
            r#"<link name='g'><collision><geometry><box/></geometry></collision></link>"#,
            |p| matches!(p, UrdfProblem::ShapeAttributeMissing { link, attribute: "size", .. } if link == "g"),
        ),
        (
            r#"<link name="g"><collision><geometry><cylinder radius="1"/></geometry></collision></link>"#,
            |p| matches!(p, UrdfProblem::ShapeAttributeMissing { shape, attribute: "length", .. } if shape == "cylinder"),
        ),
        (r#"<link name="g"><collision><geometry><mesh scale="1 1 1"/></geometry></collision></link>"#, |p| {
            matches!(p, UrdfProblem::ShapeAttributeMissing { attribute: "filename", .. })
        }),
    ];
    for (extra, expected) in cases {
        match parse(&arm(extra), &opts(None, Some("c"))) {
            Err(KinematicsError::Urdf { problem, .. }) => assert!(expected(&problem), "{extra}: {problem:?}"),
            other => panic!("{extra}: {other:?}"),
        }
    }
    // a well-formed geometry is not blamed (the file fails for its unconnected link only)
    let r = parse(
        &arm(r#"<link name="g"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>"#),
        &opts(None, Some("c")),
    );
    assert!(
        !matches!(
            r,
            Err(KinematicsError::Urdf {
                problem: UrdfProblem::EmptyGeometry { .. }
                    | UrdfProblem::UnknownShape { .. }
                    | UrdfProblem::ShapeAttributeMissing { .. },
                ..
            })
        ),
        "{r:?}"
    );
}
