<!--
  Painting cell of the paper's experiment: MOCA starts at the origin facing +x, the 1.5 kg paint
  sprayer (models/props) waits on a stand at its front-left where the gripper reaches it in the start pose, and a
  wall 2.6 m ahead carries two marked paths. The robot has to be walked to the floor target in
  front of the wall (1.55 m of base travel) and the two paths sprayed back and forth.

  The room (floor, wall, paths): painting_room.xml.
-->
<mujoco model="moca_painting_cell">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <size njmax="400" nconmax="100"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>

  <include file="../../../models/moca/moca.xml"/>
  <include file="../../../models/props/sprayer_on_stand.xml"/>
  <include file="../../../models/props/sprayer_grasp.xml"/>
  <include file="painting_room.xml"/>

  <keyframe>
    <!-- base x y yaw | 7 arm joints | fingers (open) | sprayer free joint -->
    <key name="start"
         qpos="0 0 0  0.278 -0.075 0.435 -1.859 -0.643 2.318 1.826  0.04 0.04  0.7501 0.3797 1.0092 1 0 0 0"
         ctrl="0 0 0  0 0 0 0 0 0 0  0.04"/>
  </keyframe>
</mujoco>
