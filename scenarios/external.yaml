# The painting cell with an external human: no script; the hand's wrench, buttons and spray
# trigger come from outside every tick (the Python module's mocaman.Sim, docs/python.md).
name: external
model: ../sim/tasks/painting/painting_cell.xml
duration_s: 10.0
controller:
  gains: gains/default.yaml
human:
  kind: external
expect:
  limits.joint_violations: {max: 0}
  limits.torque_violations: {max: 0}
