# Tasks (one folder each, its scene XML beside its C++) behind the Task interface.
mocaman_sim_library(mocaman_tasks SOURCES surface_path.cc task_factory.cc
  painting/painter.cc painting/painting_task.cc carry/carry_task.cc
  LINKS mocaman_world)
