<mujoco model="class-cycle">
  <default>
    <default class="arm">
      <geom size="0.05"/>
      <default class="arm">
        <joint damping="1"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="l1" childclass="arm"><joint name="j1"/><geom/></body>
  </worldbody>
</mujoco>
