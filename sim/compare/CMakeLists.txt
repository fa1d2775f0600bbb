# Regression comparison of trajectories and metrics with per-column tolerances.
mocaman_sim_library(mocaman_compare SOURCES compare.cc LINKS mocaman_io mocaman_controller nlohmann_json::nlohmann_json)
