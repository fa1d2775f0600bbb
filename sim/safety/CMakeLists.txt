#The robot 's firmware: contact monitoring and the Panda' s reflexes.
mocaman_sim_library(mocaman_safety SOURCES contact_monitor.cc franka_reflexes.cc panda_firmware.cc LINKS mocaman_world)
