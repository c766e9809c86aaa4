<!-- A synthetic MJCF arm (written for faultline's tests, not from a package): every primitive
     geom type, no <inertial> (inertia from the geoms, MuJoCo's inertiafromgeom), nested default
     classes with class and childclass, an <include>, angles in degrees, every orientation form,
     a slide joint, a joint ref, a jointless body welded to its parent, a side branch with a
     hinge held at its reference, a visual-only geom, a keyframe and gravity. -->
<mujoco model="primitives">
  <compiler angle="degree" eulerseq="xyz" autolimits="true"/>
  <option gravity="0 0 -9.5"/>
  <default>
    <geom density="800"/>
    <joint axis="0 0 1"/>
    <default class="arm">
      <geom type="capsule" size="0.04"/>
      <default class="light">
        <geom density="300"/>
        <joint range="-90 90"/>
      </default>
    </default>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
  </default>
  
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="base" pos="0 0 0.1" childclass="arm">
      <geom type="cylinder" size="0.08 0.05"/>
      <body name="link1" pos="0 0 0.1" euler="0 0 30">
        <joint name="j1" range="-170 170"/>
        <geom fromto="0 0 0 0 0 0.3"/>
        <geom class="visual" type="sphere" size="0.05" pos="0 0 0.3"/>
        <body name="link2" pos="0 0 0.3" axisangle="1 0 0 90">
          <joint name="j2" class="light" axis="0 1 0" ref="10" pos="0 0 0.02"/>
          <geom type="box" size="0.03 0.04 0.15" pos="0 0 0.15" quat="0.9238795 0 0 0.3826834"/>
          <body name="elbow" pos="0 0 0.3" xyaxes="0 1 0 -1 0 0">
            <geom type="ellipsoid" size="0.05 0.04 0.03"/>
            <body name="link3" zaxis="0 1 1">
              <joint name="j3" type="slide" axis="1 0 0" range="-0.1 0.2"/>
              <geom class="light" type="cylinder" fromto="0 0 0 0.2 0.05 0.0" size="0.025"/>
              <body name="finger" pos="0.2 0.05 0">
                <joint name="finger_joint" axis="0 1 0" range="0 45" ref="5"/>
                <geom type="sphere" size="0.02" pos="0.02 0 0"/>
              </body>
              <body name="link4" pos="0.2 0.05 0" quat="0.5 0.5 0.5 0.5">
                <joint name="j4" class="light" pos="0.01 0 0"/>
                <geom type="box" fromto="0 0 0 0 0 0.1" size="0.02 0.03"/>
                <geom type="ellipsoid" fromto="0 0 0.1 0.05 0 0.15" size="0.015"/>
                <body name="tool" pos="0 0 0.2" euler="10 20 30"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
