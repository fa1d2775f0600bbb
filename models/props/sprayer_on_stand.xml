<!--
  The paper's 1.5 kg paint sprayer (siphon-cup spray gun) waiting on its stand at MOCA's
  front-left, where the gripper reaches it in the start pose. Includable (root <mujocoinclude>);
  the scene's keyframe places the sprayer (its free joint's qpos) as in
  sim/tasks/painting/painting_cell.xml. A scene with the robot also includes sprayer_grasp.xml
  (the weld that grasps it); the worker alone (sim/tasks/painting/painting_alone.xml) does not.
-->
<mujocoinclude>
  <worldbody>
    <geom name="stand" type="box" pos="0.78 0.38 0.4796" size="0.09 0.07 0.4796" rgba="0.45 0.3 0.2 1"
          contype="1" conaffinity="1"/>

    <!-- Frame: x along the spray axis, z up, origin at the grip centre where the gripper closes. -->
    <body name="sprayer" pos="0.7501 0.3797 1.0092">
      <freejoint name="sprayer_free"/>
      <inertial pos="0.05 0 0.005" mass="1.5" diaginertia="0.0045 0.0050 0.0030"/>
      <geom name="sprayer_grip" type="box" pos="0 0 0" size="0.016 0.014 0.05" rgba="0.2 0.2 0.22 1"
            contype="2" conaffinity="1" friction="1 0.01 0.001"/>
      <geom name="sprayer_cup" type="cylinder" pos="0.09 0 0.0" size="0.045 0.05" rgba="0.75 0.75 0.8 1"
            contype="2" conaffinity="1"/>
      <geom name="sprayer_barrel" type="cylinder" fromto="-0.04 0 0.065 0.17 0 0.065" size="0.018" rgba="0.1 0.45 0.8 1"
            contype="0" conaffinity="0"/>
      <geom name="sprayer_tip" type="cylinder" fromto="0.17 0 0.065 0.19 0 0.065" size="0.008" rgba="0.8 0.7 0.2 1"
            contype="0" conaffinity="0"/>
      <site name="nozzle" pos="0.19 0 0.065" zaxis="1 0 0" size="0.006" rgba="1 0.8 0 1"/>
    </body>
  </worldbody>
</mujocoinclude>
