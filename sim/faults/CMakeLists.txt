# Injected faults at the robot/controller boundary.
mocaman_sim_library(mocaman_faults SOURCES fault_schedule.cc fault_injector.cc LINKS mocaman_world)
