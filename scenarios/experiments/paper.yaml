# The paper's experiment (Sec. IV-V, Table I, Figs. 4-5): each of the six subjects paints the wall
# with MOCA-MAN (the guided painting scenario) and without it (the same worker alone in the same
# room: painting_alone.yaml). `mocaman experiment` writes each run's directory, table1.csv,
# table1.md, hand_and_load.png and xcorr.png (README, "Reproducing the paper").
name: paper
with: ../painting.yaml
without: ../painting_alone.yaml
subjects: [../subjects/s1.yaml, ../subjects/s2.yaml, ../subjects/s3.yaml, ../subjects/s4.yaml,
           ../subjects/s5.yaml, ../subjects/s6.yaml]
