<mujoco model="missing-mesh">
  <asset><mesh name="shell" file="not-there.stl"/></asset>
  <worldbody>
    <body name="l1"><joint name="j1"/><inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/><geom type="mesh" mesh="shell"/></body>
  </worldbody>
</mujoco>
