<mujoco model="two-tips">
  <worldbody>
    <body name="l1">
      <joint name="j1"/>
      <geom size="0.05"/>
      <body name="left" pos="0 0.1 0"><joint name="jl"/><geom size="0.02"/></body>
      <body name="right" pos="0 -0.1 0"><joint name="jr"/><geom size="0.02"/></body>
    </body>
  </worldbody>
</mujoco>
