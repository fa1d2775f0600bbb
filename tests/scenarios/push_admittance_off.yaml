# Admittance off, a steady 10 N sideways push on the handle: the robot must hold (the base parked,
# the arm at its impedance). Priority set by --set controller.modes.initial_priority.
name: push_admittance_off
model: ../../sim/tasks/painting/painting_cell.xml
duration_s: 3.5
controller:
  gains: ../../scenarios/gains/default.yaml
human:
  script:
    - wait: {duration_s: 0.5}
    - push: {force_N: [0, 10, 0], duration_s: 3.0}
