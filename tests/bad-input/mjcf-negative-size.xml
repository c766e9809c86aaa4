<mujoco model="negative-size">
  <worldbody>
    <body name="l1"><joint name="j1"/><geom name="rod" type="cylinder" size="0.05 -0.2"/></body>
  </worldbody>
</mujoco>
