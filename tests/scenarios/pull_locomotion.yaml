# Admittance on, locomotion: a pure 20 N forward pull at the grip for 3 s (a torque_Nm override
# makes it a pure twist instead). Gains by --set or by the scenario's controller.gains.
name: pull_locomotion
model: ../../sim/tasks/painting/painting_cell.xml
duration_s: 3.5
controller:
  gains: ../../scenarios/gains/default.yaml
  modes: {initial_priority: locomotion, initial_admittance: true}
human:
  script:
    - wait: {duration_s: 0.5}
    - push: {force_N: [20, 0, 0], duration_s: 3.0}
