# The virtual worker: script, hand impedance, perception delay, mannequin.
mocaman_sim_library(mocaman_human SOURCES human.cc mannequin.cc anthropometry.cc worker_arm.cc subject.cc
  worker_scene.cc worker.cc LINKS mocaman_tasks)
