# The paper's experiment: the worker alone ("without MOCA-MAN"), and the with/without comparison.
mocaman_sim_library(mocaman_experiment SOURCES solo_run.cc experiment.cc LINKS mocaman_runner mocaman_analysis)
