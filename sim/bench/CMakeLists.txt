# mocaman bench: closed loop against bare mj_step, parts, real-time factor, video fps.
mocaman_sim_library(mocaman_bench SOURCES bench.cc bench_replay.cc LINKS mocaman_render)
