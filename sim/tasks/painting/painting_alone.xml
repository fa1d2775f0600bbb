<!--
  The painting cell without MOCA (the paper's "without" condition): the same room, wall and paths
  (painting_room.xml) and the same sprayer on its stand (models/props/sprayer_on_stand.xml), and
  no robot. A scenario with `robot: none` adds the worker's arm, which holds the sprayer at its grip
  (sim/world/world.h, "Without a robot"). The worker walks itself to the floor mark
  "worker_target", where its trunk stands to paint.
-->
<mujoco model="painting_alone">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <size njmax="400" nconmax="100"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>

  <include file="../../../models/props/sprayer_on_stand.xml"/>
  <include file="painting_room.xml"/>

  <worldbody>
    <!-- where the worker's trunk stands to paint: its grip then reaches the paths' start -->
    <site name="worker_target" type="cylinder" pos="2.0 -0.55 0.001" size="0.2 0.001" rgba="0.9 0.6 0.2 0.6"/>
  </worldbody>

  <keyframe>
    <!-- sprayer free joint (as in painting_cell.xml) -->
    <key name="start" qpos="0.7501 0.3797 1.0092 1 0 0 0"/>
  </keyframe>
</mujoco>
