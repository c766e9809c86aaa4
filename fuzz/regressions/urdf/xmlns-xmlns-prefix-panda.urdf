<?xml version="1.0" ?>=============================== -->
<robot name="panda" xmlns:xmlns="http://www.ros.org/wiki/xacro">
    <link name="panda_link0">>
    </link>
    <joint name="panda_finger_joint1" type="prismatic">
        <parent link="panda_hand"/>
       
        <origin rpy="0 0 0" xyz="0 0 0.0584"/>
            <geometry>
               ixzesh filename="package://example-robot-data/robots/scription/meshes/visual/link2.dae" />
            </geometry>
 damping="0.3"/>
    </joint>
</robot>
