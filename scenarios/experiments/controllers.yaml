# A controller study: the six subjects, three trials each (trial k: seed k, so the worker's pace
# draws and the sensors' noise differ from trial to trial), paint the task under the paper's law,
# the steering preset (gains/steering.yaml) and each admittance stabiliser (docs/stability.md).
# Each run ends 1 s after the worker's script, so duration_s is the task time.
# `mocaman experiment scenarios/experiments/controllers.yaml -j 2` (README, "A controller study").
name: controllers
conditions:
  paper: {scenario: ../painting.yaml, set: {end_after_script_s: 1.0}}
  steering: {scenario: ../painting.yaml, gains: ../gains/steering.yaml, set: {end_after_script_s: 1.0}}
  passivity_observer:
    scenario: ../painting.yaml
    set: {end_after_script_s: 1.0, controller.admittance.stabilizer: passivity_observer}
  energy_tank:
    scenario: ../painting.yaml
    set: {end_after_script_s: 1.0, controller.admittance.stabilizer: energy_tank}
  variable_damping:
    scenario: ../painting.yaml
    set: {end_after_script_s: 1.0, controller.admittance.stabilizer: variable_damping}
subjects: [../subjects/s1.yaml, ../subjects/s2.yaml, ../subjects/s3.yaml, ../subjects/s4.yaml,
           ../subjects/s5.yaml, ../subjects/s6.yaml]
trials: 3
metrics: [duration_s, paint.path1.coverage, paint.path2.coverage, human.max_force_N, human.mean_force_N,
          worker.shoulder_flex_pct_mvc.mean, worker.elbow_flex_pct_mvc.mean]
pairs: [[paper, steering], [paper, passivity_observer], [paper, energy_tank], [paper, variable_damping]]
