<!--
  The weld with which MOCA's gripper grasps the sprayer (sprayer_on_stand.xml). Includable (root
  <mujocoinclude>), after moca.xml and sprayer_on_stand.xml.
  Grasp (sim/world/grasp.h): weld "grasp" gripper -> tool body, tool grip geom "<tool>_grip".
-->
<mujocoinclude>
  <equality>
    <!-- grasp: sim/world writes the relative pose at closing time and toggles m->eq_active -->
    <weld name="grasp" body1="gripper" body2="sprayer" active="false" solref="0.01 1"/>
  </equality>
</mujocoinclude>
