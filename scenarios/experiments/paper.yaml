# The paper's experiment (Sec. IV-V, Table I, Figs. 4-5) as a study: each of the six subjects
# paints the wall with MOCA-MAN (the guided painting scenario) and without it (the same worker
# alone in the same room: painting_alone.yaml), one trial each. `mocaman experiment` writes each
# run's directory, runs.csv, summary.csv, pairs.csv, report.md and, from them, table1.csv,
# table1.md, hand_and_load.png and xcorr.png (README, "Reproducing the paper").
name: paper
conditions:
  with: {scenario: ../painting.yaml, gains: ../gains/paper.yaml}   # the paper's controller
  without: ../painting_alone.yaml
subjects: [../subjects/s1.yaml, ../subjects/s2.yaml, ../subjects/s3.yaml, ../subjects/s4.yaml,
           ../subjects/s5.yaml, ../subjects/s6.yaml]
metrics: [phase.ad_mean, phase.ad_max, phase.bc_mean, phase.bc_max, paint.path1.coverage, paint.path2.coverage]
pairs: [[without, with]]
table1: true
