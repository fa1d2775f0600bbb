# Gain sweeps: many runs on a shared compiled model, results appended as they finish.
mocaman_sim_library(mocaman_sweep SOURCES sweep_spec.cc sweep_manifest.cc sweep_run.cc progress_line.cc slurm_shard.cc LINKS mocaman_runner Threads::Threads)
