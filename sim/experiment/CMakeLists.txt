# Virtual user studies (study.h): conditions x subjects x trials run by the sweep executor, their
# tables and statistics; the paper's Table I on top (experiment.h).
mocaman_sim_library(mocaman_experiment SOURCES experiment.cc study_spec.cc study_table.cc study_tables.cc study_run.cc
  LINKS mocaman_sweep mocaman_runner mocaman_analysis)
