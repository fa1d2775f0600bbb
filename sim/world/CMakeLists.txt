# The MuJoCo plant and the robot's drivers: sensors, platform loop, gripper and grasp.
mocaman_sim_library(mocaman_world SOURCES world.cc world_alone.cc grasp.cc mj_handles.cc mujoco_guard.cc model_info.cc contact_filter.cc contact_pairs.cc
  LINKS mocaman_controller mocaman_noise mujoco::mujoco)
