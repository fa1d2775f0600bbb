<!--
  MOCA: Franka Emika Panda on a Robotnik SUMMIT-XL STEEL, with the MOCA-MAN end effector.
  Includable robot (root <mujocoinclude>); the scene adds <compiler>, <option>, world and keyframe.

  Sources (docs/modelling.md): Panda DH chain, limits and inertias from Franka's docs and franka_ros
  inertial.yaml (= menagerie panda.xml). Base: the SUMMIT-XL STEEL URDF (125 kg base_link,
  4 x 6.5 kg wheels). The same robot for the controller is moca.urdf; tests/sim/test_model_pair
  proves that the two agree.

  Modelling choices (documented, known to the controller as configuration, not read from here):
  - Base: planar joints (x, y, yaw) with velocity actuators standing in for the platform's own
    velocity loop (Robotnik's Gazebo planar_move plugin does the same). kv gives a lag of about
    m/kv = 0.05 s. Wheels are visual only (no wheel contact).
  - Panda mount: link0 on the top plate at (0.20, 0, 0.382) in base_link, 0.509 m above the floor.
    [estimate: no public figure]
  - Arm joints: armature 0.1 kg m^2, damping 1 Nm s/rad (as mujoco_menagerie's Panda).
  - End effector: flange -> adapter (-45 deg about z, like the Franka Hand) with two branches:
    gripper (SoftHand stand-in, 0.5 kg with fingers) and F/T sensor (0.3 kg, FT300-class) whose
    only child is the handle (0.2 kg) with 4 buttons. Force/torque sensors sit on site
    ft_sensor at the handle's origin, so they read the handle subtree only.
  - Collisions (docs/modelling.md), capsules and boxes only: robot geoms touch the environment
    (contype 1: floor, wall, stand, table) but not the sprayer (contype 2, conaffinity 1), which
    the grasp welds between the fingers. Self-collision is checked between two groups, so
    that neighbouring links are skipped by their bitmasks before any geometry test: the base and
    the proximal arm (links 0-3: contype 4, conaffinity 9) against the distal arm and end
    effector (link 4 on: contype 8, conaffinity 5). The joint housings (cylinders), wheels, top
    plate and buttons are visual.
  - <contact><exclude>: body pairs that cannot make a contact, so that mj_collision skips them before
    looping over their geoms: pairs the bitmasks or the parent filter already reject, bodies with
    no colliding geom against the world, and the cross-group pairs the joint limits keep at least
    6 cm apart (link0/link1 - link4, link3 - link6/link7). tests/sim/test_contact_filter proves each
    one; tests/integration/test_contact_equivalence runs the reference set with and without them
    (byte-identical). Every other pair is kept.
-->
<mujocoinclude>
  <default>
    <default class="moca">
      <geom contype="4" conaffinity="9" group="1"/>
      <default class="visual">
        <geom contype="0" conaffinity="0"/>
      </default>

      <default class="panda">
        <joint armature="0.1" damping="1" axis="0 0 1"/>
        <geom type="capsule" rgba="0.95 0.95 0.95 1"/>
        <default class="panda_dark">
          <geom rgba="0.25 0.25 0.27 1" contype="0" conaffinity="0"/>
        </default>
        <default class="panda_distal">
          <geom contype="8" conaffinity="5"/>
        </default>
      </default>
      <default class="base_geom">
        <geom type="box" rgba="0.35 0.36 0.38 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_link" pos="0 0 0.127" childclass="moca">
      <joint name="base_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="0"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="0"/>
      <inertial pos="0 0 0" mass="125.0" fullinertia="1.391 6.853 6.125 0.004 0 0"/>
      <!-- chassis: lower body between the wheels, upper deck over them (0.72 x 0.58 x 0.44 m) -->
      <geom name="chassis_lower" class="base_geom" pos="0 0 0.07" size="0.36 0.15 0.13"/>
      <geom name="chassis_upper" class="base_geom" pos="0 0 0.29" size="0.36 0.29 0.09"/>
      <geom name="top_plate" class="visual" type="box" pos="0 0 0.3814" size="0.3375 0.269 0.00075" rgba="0.75 0.75 0.78 1"/>
      <geom name="bumper_front" type="box" pos="0.355 0 0.12" size="0.01 0.2 0.04" rgba="0.9 0.55 0.1 1"/>
      <geom name="bumper_rear" type="box" pos="-0.355 0 0.12" size="0.01 0.2 0.04" rgba="0.9 0.55 0.1 1"/>
      <camera name="follow" mode="track" pos="-1.8 -2.2 1.8" xyaxes="0.774 -0.633 0 0.30 0.37 0.88"/>

      <body name="wheel_fl" pos="0.2225 0.2045 0">
        <inertial pos="0 0 0" mass="6.5" diaginertia="0.0303095 0.05241925 0.0303095"/>
        <geom class="visual" type="cylinder" size="0.127 0.0435" zaxis="0 1 0" rgba="0.1 0.1 0.1 1"/>
        <geom class="visual" type="cylinder" size="0.06 0.045" zaxis="0 1 0" rgba="0.6 0.6 0.6 1"/>
      </body>
      <body name="wheel_fr" pos="0.2225 -0.2045 0">
        <inertial pos="0 0 0" mass="6.5" diaginertia="0.0303095 0.05241925 0.0303095"/>
        <geom class="visual" type="cylinder" size="0.127 0.0435" zaxis="0 1 0" rgba="0.1 0.1 0.1 1"/>
        <geom class="visual" type="cylinder" size="0.06 0.045" zaxis="0 1 0" rgba="0.6 0.6 0.6 1"/>
      </body>
      <body name="wheel_rl" pos="-0.2225 0.2045 0">
        <inertial pos="0 0 0" mass="6.5" diaginertia="0.0303095 0.05241925 0.0303095"/>
        <geom class="visual" type="cylinder" size="0.127 0.0435" zaxis="0 1 0" rgba="0.1 0.1 0.1 1"/>
        <geom class="visual" type="cylinder" size="0.06 0.045" zaxis="0 1 0" rgba="0.6 0.6 0.6 1"/>
      </body>
      <body name="wheel_rr" pos="-0.2225 -0.2045 0">
        <inertial pos="0 0 0" mass="6.5" diaginertia="0.0303095 0.05241925 0.0303095"/>
        <geom class="visual" type="cylinder" size="0.127 0.0435" zaxis="0 1 0" rgba="0.1 0.1 0.1 1"/>
        <geom class="visual" type="cylinder" size="0.06 0.045" zaxis="0 1 0" rgba="0.6 0.6 0.6 1"/>
      </body>

      <!-- Panda (FER): Franka's modified-DH chain (docs/modelling.md) -->
      <body name="panda_link0" pos="0.2 0 0.38212" childclass="panda">
        <inertial pos="-0.041018 -0.00014 0.049974" mass="0.629769"
                  fullinertia="0.00315 0.00388 0.004285 8.2904e-7 0.00015 8.2299e-6"/>
        <geom fromto="0 0 0.03 0 0 0.11" size="0.075"/>
        <body name="panda_link1" pos="0 0 0.333">
          <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684"
                    fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
          <joint name="panda_joint1" range="-2.8973 2.8973"/>
          <geom fromto="0 0 -0.19 0 0 -0.06" size="0.06"/>
          <geom class="panda_dark" type="cylinder" fromto="0 -0.065 0 0 0.065 0" size="0.06"/>
          <body name="panda_link2" quat="0.7071068 -0.7071068 0 0">
            <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926"
                      fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
            <joint name="panda_joint2" range="-1.7628 1.7628"/>
            <geom fromto="0 0 0 0 -0.2 0" size="0.06"/>
            <body name="panda_link3" pos="0 -0.316 0" quat="0.7071068 0.7071068 0 0">
              <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604"
                        fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
              <joint name="panda_joint3" range="-2.8973 2.8973"/>
              <geom fromto="0 0 -0.12 0 0 -0.03" size="0.055"/>
              <geom fromto="0 0 -0.03 0.0825 0 -0.03" size="0.055"/>
              <body name="panda_link4" pos="0.0825 0 0" quat="0.7071068 0.7071068 0 0" childclass="panda_distal">
                <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895"
                          fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
                <joint name="panda_joint4" range="-3.0718 -0.0698"/>
                <geom class="panda_dark" type="cylinder" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
                <geom fromto="0 0 0.03 -0.0825 0.09 0.03" size="0.055"/>
                <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.7071068 -0.7071068 0 0">
                  <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946"
                            fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
                  <joint name="panda_joint5" range="-2.8973 2.8973"/>
                  <geom fromto="0 0 -0.26 0 0 -0.05" size="0.055"/>
                  <geom fromto="0 0.08 -0.12 0 0.08 -0.02" size="0.035"/>
                  <body name="panda_link6" quat="0.7071068 0.7071068 0 0">
                    <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555"
                              fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                    <joint name="panda_joint6" range="-0.0175 3.7525"/>
                    <geom class="panda_dark" type="cylinder" fromto="0 0 -0.06 0 0 0.04" size="0.055"/>
                    <geom fromto="0 0 0 0.088 0 0" size="0.05"/>
                    <body name="panda_link7" pos="0.088 0 0" quat="0.7071068 0.7071068 0 0">
                      <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522"
                                fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                      <joint name="panda_joint7" range="-2.8973 2.8973"/>
                      <geom fromto="0 0 -0.03 0 0 0.09" size="0.045"/>
                      <geom class="panda_dark" type="cylinder" fromto="0 0 0.09 0 0 0.107" size="0.04"/>
                      <site name="flange" pos="0 0 0.107" size="0.005" group="4"/>

                      <!-- MOCA-MAN end effector: adapter plate, -45 deg about the flange axis -->
                      <body name="ee_adapter" pos="0 0 0.107" quat="0.92387953251128674 0 0 -0.38268343236508978">
                        <inertial pos="0 0 0.005" mass="0.1" diaginertia="6.0e-5 6.0e-5 1.1e-4"/>
                        <geom class="visual" type="cylinder" pos="0 0 0.005" size="0.05 0.005" rgba="0.2 0.2 0.2 1"/>

                        <!-- branch 1: gripper (SoftHand stand-in), tcp between the fingertips -->
                        <body name="gripper" pos="0 0 0.01">
                          <inertial pos="0 0 0.035" mass="0.48" diaginertia="6.0e-4 4.5e-4 3.5e-4"/>
                          <geom type="box" pos="0 0 0.035" size="0.03 0.05 0.035" rgba="0.15 0.15 0.17 1"/>
                          <site name="tcp" pos="0 0 0.14" size="0.008" rgba="1 0 0 0.6" group="4"/>
                          <body name="finger_left" pos="0 0 0.07">
                            <inertial pos="0 0.022 0.05" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                            <joint name="finger_left" type="slide" axis="0 1 0" range="0 0.04" damping="2" armature="0.01"/>
                            <geom type="box" pos="0 0.022 0.05" size="0.012 0.008 0.05" rgba="0.15 0.15 0.17 1"/>
                            <geom type="box" pos="0 0.016 0.085" size="0.011 0.003 0.015" rgba="0.8 0.3 0.1 1"/>
                          </body>
                          <body name="finger_right" pos="0 0 0.07">
                            <inertial pos="0 -0.022 0.05" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
                            <joint name="finger_right" type="slide" axis="0 -1 0" range="0 0.04" damping="2" armature="0.01"/>
                            <geom type="box" pos="0 -0.022 0.05" size="0.012 0.008 0.05" rgba="0.15 0.15 0.17 1"/>
                            <geom type="box" pos="0 -0.016 0.085" size="0.011 0.003 0.015" rgba="0.8 0.3 0.1 1"/>
                          </body>
                        </body>

                        <!-- branch 2: F/T sensor pointing along the adapter's +y, handle as its only child -->
                        <body name="ft_sensor_body" pos="0 0.05 0.04" quat="0.7071068 -0.7071068 0 0">
                          <inertial pos="0 0 0.017" mass="0.3" diaginertia="1.4e-4 1.4e-4 2.2e-4"/>
                          <geom class="visual" type="cylinder" pos="0 0 0.01875" size="0.038 0.01875" rgba="0.55 0.57 0.6 1"/>
                          <body name="handle" pos="0 0 0.0375">
                            <inertial pos="0 0 0.07" mass="0.2" diaginertia="3.0e-4 3.0e-4 3.0e-5"/>
                            <site name="ft_sensor" pos="0 0 0" size="0.01" group="4"/>
                            <site name="handle_grip" pos="0 0 0.07" size="0.01" group="4"/>
                            <geom class="visual" type="cylinder" pos="0 0 0.004" size="0.03 0.004" rgba="0.1 0.3 0.7 1"/>
                            <geom type="capsule" fromto="0 0 0.012 0 0 0.13" size="0.017" rgba="0.1 0.3 0.7 1"/>
                            <geom name="button1" class="visual" type="box" pos="0.018 -0.009 0.035" size="0.004 0.006 0.006" rgba="0.9 0.1 0.1 1"/>
                            <geom name="button2" class="visual" type="box" pos="0.018 0.009 0.035" size="0.004 0.006 0.006" rgba="0.1 0.8 0.1 1"/>
                            <geom name="button3" class="visual" type="box" pos="0.018 -0.009 0.052" size="0.004 0.006 0.006" rgba="0.1 0.4 0.95 1"/>
                            <geom name="button4" class="visual" type="box" pos="0.018 0.009 0.052" size="0.004 0.006 0.006" rgba="0.95 0.85 0.1 1"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- bodies without a colliding geom: nothing for the world to test -->
    <exclude body1="world" body2="wheel_fl"/>
    <exclude body1="world" body2="wheel_fr"/>
    <exclude body1="world" body2="wheel_rl"/>
    <exclude body1="world" body2="wheel_rr"/>
    <exclude body1="world" body2="ee_adapter"/>
    <exclude body1="world" body2="ft_sensor_body"/>
    <!-- the base and the proximal arm among themselves (one bitmask group; neighbours also by filterparent) -->
    <exclude body1="base_link" body2="panda_link0"/>
    <exclude body1="base_link" body2="panda_link1"/>
    <exclude body1="base_link" body2="panda_link2"/>
    <exclude body1="base_link" body2="panda_link3"/>
    <exclude body1="panda_link0" body2="panda_link1"/>
    <exclude body1="panda_link0" body2="panda_link2"/>
    <exclude body1="panda_link0" body2="panda_link3"/>
    <exclude body1="panda_link1" body2="panda_link2"/>
    <exclude body1="panda_link1" body2="panda_link3"/>
    <exclude body1="panda_link2" body2="panda_link3"/>
    <!-- the distal arm and end effector among themselves (one bitmask group) -->
    <exclude body1="panda_link4" body2="panda_link5"/>
    <exclude body1="panda_link4" body2="panda_link6"/>
    <exclude body1="panda_link4" body2="panda_link7"/>
    <exclude body1="panda_link4" body2="gripper"/>
    <exclude body1="panda_link4" body2="finger_left"/>
    <exclude body1="panda_link4" body2="finger_right"/>
    <exclude body1="panda_link4" body2="handle"/>
    <exclude body1="panda_link5" body2="panda_link6"/>
    <exclude body1="panda_link5" body2="panda_link7"/>
    <exclude body1="panda_link5" body2="gripper"/>
    <exclude body1="panda_link5" body2="finger_left"/>
    <exclude body1="panda_link5" body2="finger_right"/>
    <exclude body1="panda_link5" body2="handle"/>
    <exclude body1="panda_link6" body2="panda_link7"/>
    <exclude body1="panda_link6" body2="gripper"/>
    <exclude body1="panda_link6" body2="finger_left"/>
    <exclude body1="panda_link6" body2="finger_right"/>
    <exclude body1="panda_link6" body2="handle"/>
    <exclude body1="panda_link7" body2="gripper"/>
    <exclude body1="panda_link7" body2="finger_left"/>
    <exclude body1="panda_link7" body2="finger_right"/>
    <exclude body1="panda_link7" body2="handle"/>
    <exclude body1="gripper" body2="finger_left"/>
    <exclude body1="gripper" body2="finger_right"/>
    <exclude body1="gripper" body2="handle"/>
    <exclude body1="finger_left" body2="finger_right"/>
    <exclude body1="finger_left" body2="handle"/>
    <exclude body1="finger_right" body2="handle"/>
    <!-- across the groups: the elbow's neighbours, and pairs the joint limits keep apart (test_contact_filter) -->
    <exclude body1="panda_link3" body2="panda_link4"/>
    <exclude body1="panda_link0" body2="panda_link4"/>
    <exclude body1="panda_link1" body2="panda_link4"/>
    <exclude body1="panda_link3" body2="panda_link6"/>
    <exclude body1="panda_link3" body2="panda_link7"/>
  </contact>

  <equality>
    <!-- the two fingers move as one (the SoftHand has one actuator) -->
    <joint name="finger_coupling" joint1="finger_left" joint2="finger_right" solimp="0.95 0.99 0.001" solref="0.005 1"/>
  </equality>

  <actuator>
    <!-- base: velocity loop of the platform (world-frame joint velocities; sim/world rotates the
         body-frame command and applies the 50 Hz ZOH, delay and acceleration limits) -->
    <velocity name="base_vx" joint="base_x" kv="3400" ctrlrange="-1.5 1.5" forcerange="-4000 4000"/>
    <velocity name="base_vy" joint="base_y" kv="3400" ctrlrange="-1.5 1.5" forcerange="-4000 4000"/>
    <velocity name="base_wz" joint="base_yaw" kv="600" ctrlrange="-3 3" forcerange="-1500 1500"/>
    <!-- arm: torque control, Panda limits (docs/modelling.md) -->
    <motor name="panda_tau1" joint="panda_joint1" ctrlrange="-87 87"/>
    <motor name="panda_tau2" joint="panda_joint2" ctrlrange="-87 87"/>
    <motor name="panda_tau3" joint="panda_joint3" ctrlrange="-87 87"/>
    <motor name="panda_tau4" joint="panda_joint4" ctrlrange="-87 87"/>
    <motor name="panda_tau5" joint="panda_joint5" ctrlrange="-12 12"/>
    <motor name="panda_tau6" joint="panda_joint6" ctrlrange="-12 12"/>
    <motor name="panda_tau7" joint="panda_joint7" ctrlrange="-12 12"/>
    <!-- gripper: one position actuator on the finger opening (0 closed, 0.04 m open) -->
    <position name="gripper" joint="finger_left" kp="300" ctrlrange="0 0.04" forcerange="-40 40"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft_sensor"/>
    <torque name="ft_torque" site="ft_sensor"/>
  </sensor>
</mujocoinclude>
