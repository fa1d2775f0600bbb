# Mode switches only: every button of the paper's Table I with the hand at rest. The expected
# event sequence (events.csv, kind "mode"): admittance_on, behaviour_high, behaviour_low,
# behaviour_medium, locomotion, gripper_close, gripper_open, manipulation, admittance_off.
name: buttons
model: ../sim/tasks/painting/painting_cell.xml
duration_s: 6.0
controller:
  gains: gains/default.yaml
human:
  script:
    - press: {button: 1}
    - press: {button: 2, after_s: 0.2}
    - press: {button: 2, after_s: 0.2}
    - press: {button: 2, after_s: 0.2}
    - press: {button: 4, after_s: 0.2}
    - press: {button: 3, after_s: 0.2}
    - press: {button: 3, after_s: 0.6}
    - press: {button: 4, after_s: 0.2}
    - press: {button: 1, at_s: 5.0}
expect:
  limits.joint_violations: {max: 0}
  limits.torque_violations: {max: 0}
  controller.ignored_messages: {max: 0}
