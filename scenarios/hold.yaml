# Coupled stability: the hand holds the handle with its impedance while the admittance is on; a
# 20 N, 0.1 s impulse (docs/stability.md) excites the coupled human-robot system. Stable: the motion
# decays; unstable (low admittance damping against a stiff hand): it grows into oscillation.
name: hold
model: ../sim/tasks/painting/painting_cell.xml
duration_s: 4.0
controller:
  gains: gains/default.yaml
human:
  script:
    - press: {button: 1}
    - wait: {duration_s: 0.3}
    - push: {force_N: [0, 20, 0], duration_s: 0.1}
    - wait: {duration_s: 3.0}
expect:
  limits.torque_violations: {max: 0}
