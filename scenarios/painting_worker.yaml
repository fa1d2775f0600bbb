# The paper's painting task (as painting.yaml) with a biomechanical worker (subject s1) at its own
# pace: walk steps at its walking speed, trace steps at its painting speed, force-paced (the
# worker slows down as it feels the robot lag, and re-plans; docs/modelling.md). The reference
# run of tests/golden for a force-paced subject.
name: painting_worker
model: ../sim/tasks/painting/painting_cell.xml
seed: 1
duration_s: 200.0
end_after_script_s: 1.0
controller:
  gains: gains/default.yaml
sensors:
  ft: {noise_force_N: 0.1, noise_torque_Nm: 0.005, bias_force_N: [0.3, -0.2, 0.4], bias_torque_Nm: [0.01, 0.0, -0.01]}
human:
  subject: subjects/s1.yaml
  subject_speeds: true
  pacing: force
  script:
    # phase 1: loco-motion
    - press: {button: 1}                          # admittance on (starts in manipulation)
    - press: {button: 3, after_s: 0.3}            # close the gripper on the sprayer
    - wait: {duration_s: 0.8}                     # payload ramps into the arm model
    - move: {by: [0.0, 0.0, 0.08], speed_mps: 0.08}    # lift it off the stand
    - move: {by: [-0.20, -0.33, -0.08], speed_mps: 0.12}  # carry pose in front of the robot
    - press: {button: 4, after_s: 0.5}            # locomotion priority
    - walk: {target: floor_target, speed_mps: 0.3, after_s: 0.5}
    - wait: {duration_s: 3.0}
    # phase 2: manipulation
    - press: {button: 4}                          # manipulation priority
    - trace: {path: path1, passes: 4, speed_mps: 0.1, standoff_m: 0.15, after_s: 0.5}
    - trace: {path: path2, passes: 4, speed_mps: 0.1, standoff_m: 0.15}
    - press: {button: 1, after_s: 0.5}            # admittance off
    - wait: {duration_s: 1.0}
expect:
  paint.path1.coverage: {min: 0.9}
  paint.path2.coverage: {min: 0.9}
  human.max_force_N: {max: 60}
  base.travel_m: {min: 1.5}
  limits.joint_violations: {max: 0}
  limits.torque_violations: {max: 0}
  grasp.count: {min: 1}
