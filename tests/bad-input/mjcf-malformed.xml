<mujoco model="malformed">
  <worldbody>
    <body name="l1">
      <joint name="j1"/>
  </worldbody>
</mujoco>
