# A second task that needs no painting code: grasp the sprayer, walk it to the drop-off table,
# set it down on the mark and release it (sim/tasks/carry/).
name: carry
task: carry
model: ../sim/tasks/carry/carry_cell.xml
seed: 1
duration_s: 30.0
controller:
  gains: gains/steering.yaml   # walks straight (with the paper's default law the base yaws ~0.5 rad
                               # on the way and the sprayer misses the table by 0.27 m)
human:
  script:
    - press: {button: 1}                          # admittance on
    - press: {button: 3, after_s: 0.3}            # close the gripper on the sprayer
    - wait: {duration_s: 0.8}
    - move: {by: [0.0, 0.0, 0.08], speed_mps: 0.08}      # lift it off the stand
    - move: {by: [-0.20, -0.33, -0.08], speed_mps: 0.12}  # carry pose in front of the robot
    - press: {button: 4, after_s: 0.5}            # locomotion priority
    - walk: {target: floor_target, speed_mps: 0.3, after_s: 0.5}
    - wait: {duration_s: 2.0}
    - press: {button: 4}                          # manipulation priority
    - move: {by: [0.0, -0.05, -0.08], speed_mps: 0.08, after_s: 0.5}  # set it down on the mark
    - press: {button: 3, after_s: 0.5}            # open: release
    - move: {by: [0.0, 0.0, 0.10], speed_mps: 0.08, after_s: 0.5}
    - press: {button: 1, after_s: 0.5}            # admittance off
    - wait: {duration_s: 1.0}
metrics:
  target_site: floor_target
expect:
  carry.released: {min: 1}
  carry.dropoff_error_m: {max: 0.05}
  carry.tool_speed_end_mps: {max: 0.01}
  grasp.count: {min: 1}
  limits.joint_violations: {max: 0}
  limits.torque_violations: {max: 0}
