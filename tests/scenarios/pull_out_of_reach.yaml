# The worker pulls the handle up and away with the admittance on, far past what the arm reaches:
# the Panda must stop on one of its reflexes.
name: pull_out_of_reach
model: ../../sim/tasks/painting/painting_cell.xml
duration_s: 9.0
controller:
  gains: ../../scenarios/gains/default.yaml
human:
  script:
    - press: {button: 1}
    - push: {force_N: [-25, -25, 40], duration_s: 8.0}
