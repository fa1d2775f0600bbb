# The paper's experiment: the with/without comparison of scenarios run by the runner.
mocaman_sim_library(mocaman_experiment SOURCES experiment.cc LINKS mocaman_runner mocaman_analysis)
