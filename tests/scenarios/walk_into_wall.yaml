# The worker walks the robot toward a point behind the wall (locomotion priority, hand in the
# painting task's carry pose, sprayer left on its stand): the arm reaches the wall first, and the
# Panda's collision reflexes decide what happens. Gains: --gains, default the paper's.
name: walk_into_wall
model: ../../sim/tasks/painting/painting_cell.xml
duration_s: 16.0
controller:
  gains: ../../scenarios/gains/default.yaml
human:
  script:
    - press: {button: 1}
    - move: {by: [-0.20, -0.33, 0.0], speed_mps: 0.12}
    - press: {button: 4, after_s: 0.5}
    - walk: {target: [3.6, 0.0, 0.0], speed_mps: 0.3, after_s: 0.5}
