//! MJCF rules not covered by the MuJoCo reference, each against a hand-derived answer, and
//! the typed errors of malformed models (each naming the element, body, joint or class).

use std::f64::consts::FRAC_PI_2;

use faultline_kinematics::{parse_mjcf, Frames, KinematicsError, LoadOptions, MjcfProblem, Notice};
use nalgebra::{Point3, Vector3};

fn parse(text: &str) -> Result<faultline_kinematics::RobotDescription, KinematicsError> {
    parse_mjcf(text, "t.xml".as_ref(), &LoadOptions::default())
}

fn problem(text: &str) -> MjcfProblem {
    match parse(text) {
        Err(KinematicsError::Mjcf { problem, .. }) => *problem,
        other => panic!("expected an MJCF problem, got {other:?}"),
    }
}

fn model(body: &str) -> String {
    format!("<mujoco><worldbody>{body}</worldbody></mujoco>")
}

#[test]
fn a_free_base_is_fixed_with_a_notice_and_two_joints_make_two_links() {
    let d = parse(&model(
        r#"<body name="torso" pos="0 0 1"><freejoint name="root"/>
             <body name="arm" pos="1 0 0"><joint name="a" axis="0 0 1"/><joint name="b" axis="0 1 0" pos="0.5 0 0"/>
               <geom size="0.1"/></body></body>"#,
    ))
    .unwrap();
    let c = &d.chain;
    assert!(c
        .notices
        .iter()
        .any(|n| matches!(n, Notice::FreeBaseFixed { joint, body } if joint == "root" && body == "torso")));
    let names: Vec<&str> = c.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["world", "arm:a", "arm"]);
    // joint a turns about z through (1, 0, 1); then b about y through the anchor 0.5 m along the turned x
    let f = Frames::at(c, &[FRAC_PI_2, 0.3]).unwrap();
    assert!((f.axes()[0].point - Point3::new(1.0, 0.0, 1.0)).norm() < 1e-15);
    assert!((f.axes()[1].point - Point3::new(1.0, 0.5, 1.0)).norm() < 1e-15);
    assert!((f.axes()[1].direction.into_inner() - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-15);
}

#[test]
fn childclass_class_and_nested_defaults_apply_in_order() {
    let d = parse(
        r#"<mujoco><compiler angle="radian"/>
        <default><joint axis="1 0 0"/>
          <default class="a"><joint range="-1 1"/><default class="b"><joint axis="0 1 0"/></default></default>
        </default>
        <worldbody><body name="l1" childclass="a"><joint name="j1"/><geom size="0.1"/>
          <body name="l2"><joint name="j2" class="b"/><geom size="0.1"/>
          <body name="l3" childclass="b"><joint name="j3" range="-2 2"/><geom size="0.1"/></body></body></body>
        </worldbody></mujoco>"#,
    )
    .unwrap();
    let j = &d.chain.joints;
    assert_eq!(j[0].axis.into_inner(), Vector3::x());
    assert_eq!(j[1].axis.into_inner(), Vector3::y());
    assert_eq!(j[2].axis.into_inner(), Vector3::y());
    let limits: Vec<(f64, f64)> = j.iter().map(|j| j.limits.map(|l| (l.lower, l.upper)).unwrap()).collect();
    assert_eq!(limits, [(-1.0, 1.0), (-1.0, 1.0), (-2.0, 2.0)]);
}

#[test]
fn limited_false_and_autolimits_off_leave_a_joint_unlimited() {
    let d = parse(&model(
        r#"<body name="l1"><joint name="j1" range="-30 30" limited="false"/><geom size="0.1"/></body>"#,
    ))
    .unwrap();
    assert!(d.chain.joints[0].limits.is_none());
    let d = parse(r#"<mujoco><compiler autolimits="false"/><worldbody><body name="l1"><joint name="j1" range="-30 30"/><geom size="0.1"/></body></worldbody></mujoco>"#).unwrap();
    assert!(d.chain.joints[0].limits.is_none());
}

#[test]
fn euler_sequences_intrinsic_and_extrinsic() {
    // intrinsic xyz: Rx(90°) then about the new y; extrinsic XYZ: Ry(90°)·Rx(90°) applied fixed
    for seq in ["xyz", "XYZ"] {
        let text = format!(
            r#"<mujoco><compiler eulerseq="{seq}"/><worldbody><body name="l1" euler="90 90 0"><joint name="j1" axis="1 0 0"/><geom size="0.1"/></body></worldbody></mujoco>"#
        );
        let d = parse(&text).unwrap();
        let f = Frames::at(&d.chain, &[0.0]).unwrap();
        let got = f.axes()[0].direction.into_inner();
        // hand-derived: Rx(90)·Ry(90)·x = Rx(90)·(0,0,-1) = (0,1,0); Ry(90)·Rx(90)·x = Ry(90)·x = (0,0,-1)
        let want = if seq == "xyz" { Vector3::new(0.0, 1.0, 0.0) } else { Vector3::new(0.0, 0.0, -1.0) };
        assert!((got - want).norm() < 1e-15, "{seq}: {got:?} vs {want:?}");
    }
}

#[test]
fn malformed_models_are_typed_errors_naming_what_is_wrong() {
    assert!(matches!(problem("<mujoco><worldbody><body></worldbody></mujoco>"), MjcfProblem::Xml { .. }));
    assert!(matches!(problem("<robot/>"), MjcfProblem::RootNotMujoco { root } if root == "robot"));
    assert!(matches!(problem("<mujoco/>"), MjcfProblem::NoWorldbody));
    assert!(
        matches!(problem(&model(r#"<body name="l1"><joint name="j1"/><geom name="g" type="torus"/></body>"#)),
        MjcfProblem::UnknownGeomType { element, kind } if element.contains("\"g\"") && kind == "torus")
    );
    assert!(matches!(
        problem(&model(r#"<body name="l1"><joint name="j1"/><geom type="box" size="0.1 -1 0.1"/></body>"#)),
        MjcfProblem::BadSize { .. }
    ));
    assert!(matches!(problem(&model(r#"<body name="l1"><joint name="j1" axis="0 0 0"/></body>"#)),
        MjcfProblem::ZeroAxis { joint, body, .. } if joint == "j1" && body == "l1"));
    assert!(matches!(problem(&model(r#"<body name="l1"><joint name="j1" type="screw"/></body>"#)),
        MjcfProblem::UnknownJointType { kind, .. } if kind == "screw"));
    assert!(matches!(problem(&model(r#"<body name="l1"><joint name="j1" range="1 -1"/></body>"#)),
        MjcfProblem::RangeReversed { joint, .. } if joint == "j1"));
    assert!(
        matches!(problem(&model(r#"<body name="l1"><joint name="j1"/><geom class="nope" size="0.1"/></body>"#)),
        MjcfProblem::UnknownClass { class, .. } if class == "nope")
    );
    assert!(
        matches!(problem(&model(r#"<body name="l1"><joint name="j1"/><geom type="mesh" mesh="m"/></body>"#)),
        MjcfProblem::UnknownMesh { mesh, .. } if mesh == "m")
    );
    assert!(
        matches!(problem(&model(r#"<body name="l1"><joint name="j1"/><geom pos="0 nan 0" size="0.1"/></body>"#)),
        MjcfProblem::BadAttribute { attribute, .. } if attribute == "pos")
    );
    assert!(
        matches!(problem(&model(r#"<body name="l1"><joint name="j1"/><frame><body name="x"/></frame></body>"#)),
        MjcfProblem::UnsupportedElement { element, .. } if element == "frame")
    );
    assert!(matches!(problem(&model(r#"<body name="a"><joint name="j1"/></body><body name="a"/>"#)),
        MjcfProblem::DuplicateBody { body } if body == "a"));
    assert!(
        matches!(problem(&model(r#"<body name="a"><joint name="j1"/><body name="b"><freejoint name="f"/></body></body>"#)),
        MjcfProblem::FreeJointInside { joint, .. } if joint == "f")
    );
    assert!(matches!(
        problem(
            r#"<mujoco><worldbody><body name="a"><joint name="j1"/><geom size="0.1"/></body></worldbody><keyframe><key name="k" qpos="1 2"/></keyframe></mujoco>"#
        ),
        MjcfProblem::KeyLength { got: 2, expected: 1, .. }
    ));
    assert!(
        matches!(problem(r#"<mujoco><asset><mesh name="m" file="m.stl"/></asset><worldbody><body name="a"><joint name="j1"/><geom type="mesh" mesh="m"/></body></worldbody></mujoco>"#),
        MjcfProblem::MissingMeshFile { mesh, .. } if mesh == "m")
    );
    let deep = format!("<mujoco>{}{}</mujoco>", "<a>".repeat(300), "</a>".repeat(300));
    assert!(matches!(problem(&deep), MjcfProblem::TooDeep { .. }));
    // a ball on the chain, two tips
    let e = parse(&model(
        r#"<body name="l1"><joint name="b" type="ball"/><joint name="j"/><geom size="0.1"/></body>"#,
    ))
    .unwrap_err();
    assert!(
        matches!(&e, KinematicsError::UnsupportedJoint { joint, kind, .. } if joint == "b" && kind == "ball"),
        "{e}"
    );
    let e = parse(&model(r#"<body name="l1"><joint name="j"/><body name="x"><joint name="jx"/></body><body name="y"><joint name="jy"/></body></body>"#)).unwrap_err();
    assert!(matches!(&e, KinematicsError::Ambiguous { candidates, .. } if candidates == "x, y"), "{e}");
}

#[test]
fn include_cycles_through_two_files_and_depth_across_files_are_refused() {
    let dir = std::env::temp_dir().join(format!("faultline-mjcf-include-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("a.xml"), r#"<mujoco><include file="b.xml"/><worldbody/></mujoco>"#).unwrap();
    std::fs::write(dir.join("b.xml"), r#"<mujoco><include file="a.xml"/></mujoco>"#).unwrap();
    let e = faultline_kinematics::load_mjcf(&dir.join("a.xml"), &LoadOptions::default()).unwrap_err();
    assert!(
        matches!(&e, KinematicsError::Mjcf { problem, .. } if matches!(**problem, MjcfProblem::IncludeCycle { ref file, .. } if file == "a.xml")),
        "{e}"
    );
    // 200 levels here and 200 in the included file: deeper than 256 together
    let nest = |inner: &str| format!("<mujoco>{}{inner}{}</mujoco>", "<x>".repeat(200), "</x>".repeat(200));
    std::fs::write(dir.join("c.xml"), nest(r#"<include file="d.xml"/>"#)).unwrap();
    std::fs::write(dir.join("d.xml"), nest("")).unwrap();
    let e = faultline_kinematics::load_mjcf(&dir.join("c.xml"), &LoadOptions::default()).unwrap_err();
    assert!(
        matches!(&e, KinematicsError::Mjcf { problem, .. } if matches!(**problem, MjcfProblem::TooDeep { .. })),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
