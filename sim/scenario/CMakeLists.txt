# Scenario files: strict YAML schema, gains merge, --set overrides.
mocaman_sim_library(mocaman_scenario SOURCES scenario.cc yaml_overrides.cc
  LINKS mocaman_human mocaman_io mocaman_safety mocaman_faults)
