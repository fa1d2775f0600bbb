<!--
  Carry cell: the painting cell's start (MOCA at the origin facing +x, the sprayer on its stand at
  the front-left) without the wall; instead a drop-off table 1.8 m ahead with the mark "dropoff"
  on its top. The robot is walked to the floor target, the sprayer set down on the mark and
  released (sim/tasks/carry/carry_task.h scores it).
-->
<mujoco model="moca_carry_cell">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <size njmax="400" nconmax="100"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
    <quality shadowsize="2048"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.62 0.62 0.6" rgb2="0.55 0.55 0.53" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0.05"/>
  </asset>

  <include file="../../../models/moca/moca.xml"/>
  <include file="../../../models/props/sprayer_on_stand.xml"/>
  <include file="../../../models/props/sprayer_grasp.xml"/>

  <worldbody>
    <light name="key" pos="0.5 -2 4" dir="0.2 0.5 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="floor_mat" contype="1" conaffinity="1"/>
    <camera name="overview" pos="-0.6 1.9 2.2" xyaxes="-0.587 -0.810 0 0.276 -0.200 0.940"/>
    <camera name="side" pos="1.2 -3.6 1.4" xyaxes="1 0 0 0 0.138 0.990"/>

    <site name="floor_start" type="cylinder" pos="0 0 0.001" size="0.25 0.001" rgba="0.2 0.6 0.9 0.6"/>
    <site name="floor_target" type="cylinder" pos="1.2 -0.15 0.001" size="0.25 0.001" rgba="0.2 0.8 0.3 0.6"/>

    <!-- drop-off table: top at 0.90 m, centred on the mark -->
    <geom name="table" type="box" pos="1.78 -0.1 0.45" size="0.15 0.15 0.45" rgba="0.55 0.42 0.3 1"
          contype="1" conaffinity="1"/>
    <site name="dropoff" type="cylinder" pos="1.78 -0.1 0.9005" size="0.04 0.0005" rgba="0.9 0.2 0.2 0.8"/>
  </worldbody>

  <keyframe>
    <!-- base x y yaw | 7 arm joints | fingers (open) | sprayer free joint -->
    <key name="start"
         qpos="0 0 0  0.278 -0.075 0.435 -1.859 -0.643 2.318 1.826  0.04 0.04  0.7501 0.3797 1.0092 1 0 0 0"
         ctrl="0 0 0  0 0 0 0 0 0 0  0.04"/>
  </keyframe>
</mujoco>
