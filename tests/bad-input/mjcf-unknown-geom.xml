<mujoco model="unknown-geom">
  <worldbody>
    <body name="l1"><joint name="j1"/><geom name="ring" type="torus" size="0.1 0.02"/></body>
  </worldbody>
</mujoco>
