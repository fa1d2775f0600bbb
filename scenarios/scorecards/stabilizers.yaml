# The controller scorecard of the default law, the steering preset and the five admittance
# stabilisers on the default (docs/experiment.md, "Scorecard"): the same seeded population of
# workers paints the wall and carries the sprayer to the table under each; painting beside the
# same worker alone. The paper's law against the default: scorecards/paper_law.yaml.
#   mocaman scorecard scenarios/scorecards/stabilizers.yaml -j 2
# Each controller names its gains file: carry.yaml's own default is the steering preset.
name: stabilizers
baseline: default
controllers:
  default: {gains: ../gains/default.yaml}
  steering: {gains: ../gains/steering.yaml}
  passivity_observer: {gains: ../gains/default.yaml, set: {controller.admittance.stabilizer: passivity_observer}}
  energy_tank: {gains: ../gains/default.yaml, set: {controller.admittance.stabilizer: energy_tank}}
  variable_damping: {gains: ../gains/default.yaml, set: {controller.admittance.stabilizer: variable_damping}}
  base_damping: {gains: ../gains/default.yaml, set: {controller.admittance.stabilizer: base_damping}}
  coupled_damping: {gains: ../gains/default.yaml, set: {controller.admittance.stabilizer: coupled_damping}}
population: {count: 100, seed: 1}
tasks:
  # each worker at its own pace (walking, painting); the run ends with its script, at 200 s at most
  painting:
    scenario: ../painting.yaml
    set: {human.subject_speeds: true, duration_s: 200, end_after_script_s: 0.0}
    alone: {scenario: ../painting_alone.yaml, set: {human.subject_speeds: true, duration_s: 200}}
  # no worker-alone carry: the runner refuses the carry task without a robot (its release is the gripper's)
  carry:
    scenario: ../carry.yaml
    set: {human.subject_speeds: true, duration_s: 120, end_after_script_s: 0.0}
