# The paper's law against the default law on the scorecard's population (docs/stability.md, "The
# default law"): the two terms the default changes, paired worker by worker on both tasks.
#   mocaman scorecard scenarios/scorecards/paper_law.yaml -j 2
name: paper_law
baseline: paper
controllers:
  default: {gains: ../gains/default.yaml}
  paper: {gains: ../gains/paper.yaml}
population: {count: 100, seed: 1}
tasks:
  # as stabilizers.yaml's, without the worker alone (its runs do not depend on the controller)
  painting:
    scenario: ../painting.yaml
    set: {human.subject_speeds: true, duration_s: 200, end_after_script_s: 0.0}
  carry:
    scenario: ../carry.yaml
    set: {human.subject_speeds: true, duration_s: 120, end_after_script_s: 0.0}
