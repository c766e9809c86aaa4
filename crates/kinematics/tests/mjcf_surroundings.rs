//! An MJCF worldbody's geoms off the chain are the robot's surroundings (scene obstacles),
//! placed in the base frame by hand-composed transforms; the robot's own welded base stays
//! link 0, and a base body other than the world keeps everything as the robot's.

use faultline_kinematics::{parse_mjcf, Geometry, LoadOptions};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

const MODEL: &str = r#"<mujoco model="cell">
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <geom name="wall" type="box" pos="0 1 0.5" size="1 0.05 0.5"/>
    <geom type="sphere" pos="0 0 3" size="0.1" contype="0" conaffinity="0"/>
    <body name="table" pos="0.6 0 0.2" euler="0 0 90">
      <geom name="top" type="box" pos="0 0 0.1" size="0.4 0.3 0.02"/>
      <body name="mug" pos="0.1 0 0.15">
        <joint name="mug_slide" type="slide" axis="1 0 0"/>
        <geom type="cylinder" size="0.04 0.05"/>
      </body>
    </body>
    <body name="base" pos="0 0 0.1">
      <geom name="base_geom" type="cylinder" size="0.1 0.05"/>
      <body name="mount" pos="0 0 0.05"><geom name="plate" type="box" size="0.1 0.1 0.01"/></body>
      <body name="link1" pos="0 0 0.1">
        <joint name="j1" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.03"/>
        <body name="link2" pos="0.5 0 0">
          <joint name="j2" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.03"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>"#;

#[test]
fn worldbody_geoms_off_the_chain_are_the_surroundings_in_the_base_frame() {
    // the mug's slide makes it a second tip candidate: the arm's tip is named
    let options = LoadOptions { tip: Some("link2".into()), ..Default::default() };
    let d = parse_mjcf(MODEL, "cell.xml".as_ref(), &options).unwrap();
    let s = &d.settings.surroundings;
    let names: Vec<&str> = s.iter().map(|x| x.name.as_str()).collect();
    // the world's own collision geoms first (the plane is skipped, the visual sphere is no
    // obstacle), then the side bodies', in the file's order
    assert_eq!(names, ["wall", "top", "mug:geom0"]);
    assert_eq!(s[1].body, "table");
    assert_eq!(s[2].body, "mug");
    // the wall: a box of half-sizes (1, 0.05, 0.5) at (0, 1, 0.5)
    assert_eq!(s[0].shape.geometry, Geometry::Box { size: Vector3::new(2.0, 0.1, 1.0) });
    assert!((s[0].shape.pose.translation.vector - Vector3::new(0.0, 1.0, 0.5)).norm() < 1e-15);
    // the table's top: table frame (0.6, 0, 0.2) turned 90° about z, then (0, 0, 0.1) in it
    let table = Isometry3::from_parts(
        Translation3::new(0.6, 0.0, 0.2),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2),
    );
    let top = table * Isometry3::translation(0.0, 0.0, 0.1);
    assert!((s[1].shape.pose.translation.vector - top.translation.vector).norm() < 1e-12);
    assert!(s[1].shape.pose.rotation.angle_to(&top.rotation) < 1e-12);
    // the mug sits at (0.1, 0, 0.15) in the table's frame: turned, (0.6, 0.1, 0.35)
    let mug = table * Isometry3::translation(0.1, 0.0, 0.15);
    assert!((s[2].shape.pose.translation.vector - mug.translation.vector).norm() < 1e-12);
    assert!((mug.translation.vector - Vector3::new(0.6, 0.1, 0.35)).norm() < 1e-12);
    // the robot: its welded base and its mount plate stay on link 0, the surroundings do not
    let link0 = &d.chain.bodies[0];
    assert_eq!(link0.collision.len(), 2, "the base cylinder and the mount plate");
    assert!(link0.merged.contains(&"base".to_string()) && link0.merged.contains(&"mount".to_string()));
    assert!(!link0.merged.iter().any(|m| m == "table" || m == "mug"), "{:?}", link0.merged);
    assert_eq!(d.chain.dof(), 2);
}

#[test]
fn below_a_chosen_base_body_everything_is_the_robot() {
    let options = LoadOptions { base: Some("base".into()), tip: Some("link2".into()), ..Default::default() };
    let d = parse_mjcf(MODEL, "cell.xml".as_ref(), &options).unwrap();
    assert!(d.settings.surroundings.is_empty(), "{:?}", d.settings.surroundings);
    assert_eq!(d.chain.bodies[0].collision.len(), 2, "the base's own cylinder and the mount plate");
}
