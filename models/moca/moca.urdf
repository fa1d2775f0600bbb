<?xml version="1.0"?>
<!--
  MOCA for the controller: the same robot as moca.xml (see its header for sources and choices),
  with three virtual base joints (x, y, yaw) in the odometry frame. Frames: tcp (grasp point),
  nozzle (the sprayer's nozzle when held in the nominal grasp), ft_sensor (measuring face of the
  F/T sensor, = MJCF site ft_sensor), handle (the grip point, = MJCF site handle_grip).
  Fingers are fixed at the open position (0.04 m). Joint armature and damping are not here: the
  controller takes them from its configuration (scenarios/gains/default.yaml).
-->
<robot name="moca">
  <link name="world"/>
  <link name="base_x_link"/>
  <link name="base_y_link"/>
  <joint name="base_x" type="prismatic">
    <parent link="world"/>
    <child link="base_x_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-100" upper="100" effort="4000" velocity="1.5"/>
  </joint>
  <joint name="base_y" type="prismatic">
    <parent link="base_x_link"/>
    <child link="base_y_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-100" upper="100" effort="4000" velocity="1.5"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="125.0"/>
      <inertia ixx="1.391" ixy="0.004" ixz="0" iyy="6.853" iyz="0" izz="6.125"/>
    </inertial>
  </link>
  <joint name="base_yaw" type="continuous">
    <parent link="base_y_link"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.127" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0" effort="1500" velocity="3.0"/>
  </joint>
  <link name="wheel_fl">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.0303095" ixy="0" ixz="0" iyy="0.05241925" iyz="0" izz="0.0303095"/>
    </inertial>
  </link>
  <joint name="wheel_fl_mount" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_fl"/>
    <origin xyz="0.2225 0.2045 0" rpy="0 0 0"/>
  </joint>
  <link name="wheel_fr">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.0303095" ixy="0" ixz="0" iyy="0.05241925" iyz="0" izz="0.0303095"/>
    </inertial>
  </link>
  <joint name="wheel_fr_mount" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_fr"/>
    <origin xyz="0.2225 -0.2045 0" rpy="0 0 0"/>
  </joint>
  <link name="wheel_rl">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.0303095" ixy="0" ixz="0" iyy="0.05241925" iyz="0" izz="0.0303095"/>
    </inertial>
  </link>
  <joint name="wheel_rl_mount" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_rl"/>
    <origin xyz="-0.2225 0.2045 0" rpy="0 0 0"/>
  </joint>
  <link name="wheel_rr">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.0303095" ixy="0" ixz="0" iyy="0.05241925" iyz="0" izz="0.0303095"/>
    </inertial>
  </link>
  <joint name="wheel_rr_mount" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_rr"/>
    <origin xyz="-0.2225 -0.2045 0" rpy="0 0 0"/>
  </joint>
  <link name="panda_link0">
    <inertial>
      <origin xyz="-0.041018 -0.00014 0.049974" rpy="0 0 0"/>
      <mass value="0.629769"/>
      <inertia ixx="0.00315" ixy="8.2904e-07" ixz="0.00015" iyy="0.00388" iyz="8.2299e-06" izz="0.004285"/>
    </inertial>
  </link>
  <joint name="panda_mount" type="fixed">
    <parent link="base_link"/>
    <child link="panda_link0"/>
    <origin xyz="0.2 0 0.38212" rpy="0 0 0"/>
  </joint>
  <link name="panda_link1">
    <inertial>
      <origin xyz="0.003875 0.002081 -0.04762" rpy="0 0 0"/>
      <mass value="4.970684"/>
      <inertia ixx="0.70337" ixy="-0.000139" ixz="0.006772" iyy="0.70661" iyz="0.019169" izz="0.009117"/>
    </inertial>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <inertial>
      <origin xyz="-0.003141 -0.02872 0.003495" rpy="0 0 0"/>
      <mass value="0.646926"/>
      <inertia ixx="0.007962" ixy="-0.003925" ixz="0.010254" iyy="0.02811" iyz="0.000704" izz="0.025995"/>
    </inertial>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <inertial>
      <origin xyz="0.027518 0.039252 -0.066502" rpy="0 0 0"/>
      <mass value="3.228604"/>
      <inertia ixx="0.037242" ixy="-0.004761" ixz="-0.011396" iyy="0.036155" iyz="-0.012805" izz="0.01083"/>
    </inertial>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <inertial>
      <origin xyz="-0.05317 0.104419 0.027454" rpy="0 0 0"/>
      <mass value="3.587895"/>
      <inertia ixx="0.025853" ixy="0.007796" ixz="-0.001332" iyy="0.019552" iyz="0.008641" izz="0.028323"/>
    </inertial>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link5">
    <inertial>
      <origin xyz="-0.011953 0.041065 -0.038437" rpy="0 0 0"/>
      <mass value="1.225946"/>
      <inertia ixx="0.035549" ixy="-0.002117" ixz="-0.004037" iyy="0.029474" iyz="0.000229" izz="0.008627"/>
    </inertial>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link6">
    <inertial>
      <origin xyz="0.060149 -0.014117 -0.010517" rpy="0 0 0"/>
      <mass value="1.666555"/>
      <inertia ixx="0.001964" ixy="0.000109" ixz="-0.001158" iyy="0.004354" iyz="0.000341" izz="0.005433"/>
    </inertial>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.61"/>
  </joint>
  <link name="panda_link7">
    <inertial>
      <origin xyz="0.010517 -0.004252 0.061597" rpy="0 0 0"/>
      <mass value="0.735522"/>
      <inertia ixx="0.012516" ixy="-0.000428" ixz="-0.001196" iyy="0.010027" iyz="-0.000741" izz="0.004815"/>
    </inertial>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.61"/>
  </joint>
  <link name="flange"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="ee_adapter">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="6e-05" iyz="0" izz="0.00011"/>
    </inertial>
  </link>
  <joint name="ee_adapter_mount" type="fixed">
    <parent link="flange"/>
    <child link="ee_adapter"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="gripper">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.48"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.00045" iyz="0" izz="0.00035"/>
    </inertial>
  </link>
  <joint name="gripper_mount" type="fixed">
    <parent link="ee_adapter"/>
    <child link="gripper"/>
    <origin xyz="0 0 0.01" rpy="0 0 0"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.022 0.05" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="finger_left_joint" type="fixed">
    <parent link="gripper"/>
    <child link="finger_left"/>
    <origin xyz="0 0.04 0.07" rpy="0 0 0"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.022 0.05" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="finger_right_joint" type="fixed">
    <parent link="gripper"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.04 0.07" rpy="0 0 0"/>
  </joint>
  <link name="tcp"/>
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="nozzle"/>
  <joint name="nozzle_joint" type="fixed">
    <parent link="tcp"/>
    <child link="nozzle"/>
    <origin xyz="0.1803 0 0.0884" rpy="0 0.7853981633974483 0"/>
  </joint>
  <link name="ft_sensor_body">
    <inertial>
      <origin xyz="0 0 0.017" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00014" ixy="0" ixz="0" iyy="0.00014" iyz="0" izz="0.00022"/>
    </inertial>
  </link>
  <joint name="ft_sensor_mount" type="fixed">
    <parent link="ee_adapter"/>
    <child link="ft_sensor_body"/>
    <origin xyz="0 0.05 0.04" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="ft_sensor"/>
  <joint name="ft_sensor_joint" type="fixed">
    <parent link="ft_sensor_body"/>
    <child link="ft_sensor"/>
    <origin xyz="0 0 0.0375" rpy="0 0 0"/>
  </joint>
  <link name="handle_link">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="3e-05"/>
    </inertial>
  </link>
  <joint name="handle_mount" type="fixed">
    <parent link="ft_sensor"/>
    <child link="handle_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="handle"/>
  <joint name="handle_grip_joint" type="fixed">
    <parent link="handle_link"/>
    <child link="handle"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
  </joint>
</robot>
