<mujoco model="ball">
  <worldbody>
    <body name="l1"><joint name="shoulder" type="ball"/><geom size="0.05"/></body>
  </worldbody>
</mujoco>
