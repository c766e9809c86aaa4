<?xml version="1.0"?>
<!-- faultline URDF loader test fixture (tests/urdf_merge.rs hand-computes every pose).
     Chain (default tip tool0): base_link -fixed- plate -shoulder(revolute z)- upper
     -fixed- elbow_block -elbow(continuous y)- fore -slide(prismatic x)- carriage -fixed- tool0.
     Side branches: sensor (fixed) and fan (continuous) on base_link, camera (fixed) on
     upper, finger_left (prismatic, mimics slide, limits [0.01, 0.04]) with fixed
     fingertip_left, and finger_right (prismatic, mimics finger_left) on carriage. -->
<robot name="merge_demo">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://merge_description/meshes/base.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><mesh filename="package://merge_demo/meshes/base.stl"/></geometry>
    </collision>
  </link>
  <link name="sensor">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <link name="fan">
    <collision><geometry><cylinder radius="0.03" length="0.01"/></geometry></collision>
  </link>
  <link name="plate">
    <inertial>
      <origin xyz="0.01 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry><box size="0.2 0.2 0.02"/></geometry>
    </collision>
  </link>
  <link name="upper">
    <visual><geometry><mesh filename="./meshes/upper.stl"/></geometry></visual>
  </link>
  <link name="elbow_block">
    <collision>
      <origin xyz="0 0 0.02" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="camera">
    <visual><geometry><mesh filename="../meshes/camera.dae"/></geometry></visual>
  </link>
  <link name="fore">
    <collision>
      <geometry><mesh filename="package://urdf-tests/merge_description/meshes/fore.stl" scale="0.001 0.001 0.001"/></geometry>
    </collision>
  </link>
  <link name="carriage">
    <collision><geometry><capsule radius="0.02" length="0.1"/></geometry></collision>
  </link>
  <link name="tool0">
    <visual><geometry><sphere radius="0.005"/></geometry></visual>
  </link>
  <link name="finger_left">
    <visual><geometry><mesh filename="finger.stl"/></geometry></visual>
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry><box size="0.01 0.01 0.02"/></geometry>
    </collision>
  </link>
  <link name="fingertip_left">
    <inertial>
      <origin xyz="0 0 0.005" rpy="1.5707963267948966 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="3e-6"/>
    </inertial>
    <collision><geometry><sphere radius="0.005"/></geometry></collision>
  </link>
  <link name="finger_right">
    <visual><geometry><mesh filename="./meshes/finger.stl" scale="1 -1 1"/></geometry></visual>
  </link>

  <joint name="base_to_sensor" type="fixed">
    <parent link="base_link"/><child link="sensor"/>
    <origin xyz="0.1 0 0"/>
  </joint>
  <joint name="base_to_plate" type="fixed">
    <parent link="base_link"/><child link="plate"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="fan_spin" type="continuous">
    <parent link="base_link"/><child link="fan"/>
    <origin xyz="0 0.1 0.02"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="plate"/><child link="upper"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="upper_to_camera" type="fixed">
    <parent link="upper"/><child link="camera"/>
    <origin xyz="0 0.1 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="upper_to_elbow_block" type="fixed">
    <parent link="upper"/><child link="elbow_block"/>
    <origin xyz="0.3 0 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="elbow_block"/><child link="fore"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="fore"/><child link="carriage"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.1" upper="0.3" effort="10" velocity="1"/>
  </joint>
  <joint name="carriage_to_tool" type="fixed">
    <parent link="carriage"/><child link="tool0"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="carriage"/><child link="finger_left"/>
    <origin xyz="0 0.02 0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.01" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="slide" multiplier="0.5"/>
  </joint>
  <joint name="finger_left_tip" type="fixed">
    <parent link="finger_left"/><child link="fingertip_left"/>
    <origin xyz="0 0 0.03"/>
  </joint>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="carriage"/><child link="finger_right"/>
    <origin xyz="0 -0.02 0.05"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="finger_left_joint" multiplier="-1"/>
  </joint>
</robot>
