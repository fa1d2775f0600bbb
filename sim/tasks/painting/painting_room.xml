<!--
  The painting cell's room without the robot: the floor, the lights and cameras, the wall 2.6 m
  ahead of the origin and its two marked paths. Includable (root <mujocoinclude>): the cell with
  MOCA (painting_cell.xml) and the worker alone (painting_alone.xml) include it.

  Paths for the painter (painter.h): sites named <path>_<k> (k = 0, 1, ...) on the wall face form a polyline;
  the wall geom is in geom group 3 so the nozzle ray sees only the wall.
-->
<mujocoinclude>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.62 0.62 0.6" rgb2="0.55 0.55 0.53" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0.05"/>
    <material name="wall_mat" rgba="0.93 0.92 0.88 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="0.5 -2 4" dir="0.2 0.5 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <light name="fill" pos="2 3 3" dir="0 -0.5 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="floor_mat" contype="1" conaffinity="1"/>

    <camera name="overview" pos="-0.6 1.9 2.2" xyaxes="-0.587 -0.810 0 0.276 -0.200 0.940"/>
    <camera name="side" pos="1.7 -3.6 1.4" xyaxes="1 0 0 0 0.138 0.990"/>

    <!-- floor markers: start (origin) and target base position in front of the wall -->
    <site name="floor_start" type="cylinder" pos="0 0 0.001" size="0.25 0.001" rgba="0.2 0.6 0.9 0.6"/>
    <site name="floor_target" type="cylinder" pos="1.55 0 0.001" size="0.25 0.001" rgba="0.2 0.8 0.3 0.6"/>

    <!-- wall: face at x = 2.6 m -->
    <geom name="wall" type="box" pos="2.65 0 1.25" size="0.05 2.0 1.25" material="wall_mat" group="3"
          contype="1" conaffinity="1"/>
    <!-- path 1: horizontal stripe at 1.00 m; path 2: horizontal stripe at 1.20 m (0.5 m long) -->
    <geom name="path1_mark" type="box" pos="2.5995 0.0 1.00" size="0.0005 0.25 0.004" rgba="0.85 0.1 0.1 1" contype="0" conaffinity="0" group="2"/>
    <geom name="path2_mark" type="box" pos="2.5995 0.0 1.20" size="0.0005 0.25 0.004" rgba="0.1 0.2 0.85 1" contype="0" conaffinity="0" group="2"/>
    <site name="path1_0" pos="2.6 -0.25 1.00" size="0.01" rgba="0.85 0.1 0.1 1"/>
    <site name="path1_1" pos="2.6 0.25 1.00" size="0.01" rgba="0.85 0.1 0.1 1"/>
    <site name="path2_0" pos="2.6 -0.25 1.20" size="0.01" rgba="0.1 0.2 0.85 1"/>
    <site name="path2_1" pos="2.6 0.25 1.20" size="0.01" rgba="0.1 0.2 0.85 1"/>
  </worldbody>
</mujocoinclude>
