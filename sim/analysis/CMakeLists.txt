# Analyses of finished runs: the with/without cross-correlation of the paper's experiment.
mocaman_sim_library(mocaman_analysis SOURCES xcorr.cc LINKS mocaman_io)
