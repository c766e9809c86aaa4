<mujoco model="include-cycle">
  <include file="mjcf-include-cycle.xml"/>
  <worldbody>
    <body name="l1"><joint name="j1"/><geom size="0.05"/></body>
  </worldbody>
</mujoco>
