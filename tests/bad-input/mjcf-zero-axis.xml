<mujoco model="zero-axis">
  <worldbody>
    <body name="l1"><joint name="j1" axis="0 0 0"/><geom size="0.05"/></body>
  </worldbody>
</mujoco>
