# Constant push in free space: the step response of the admittance through the whole loop.
# Admittance on (button 1), then a 10 N push along world +y on the handle for 1.5 s, then release.
name: push
model: ../sim/tasks/painting/painting_cell.xml
duration_s: 7.0
controller:
  gains: gains/default.yaml
human:
  script:
    - press: {button: 1}
    - wait: {duration_s: 0.5}
    - push: {force_N: [0, 10, 0], duration_s: 1.5}
    - wait: {duration_s: 2.0}
expect:
  limits.joint_violations: {max: 0}
  limits.torque_violations: {max: 0}
