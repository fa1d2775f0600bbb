# Exports of runs to the formats robotics tools read (MCAP).
find_package(PkgConfig REQUIRED)
pkg_check_modules(AVUTIL REQUIRED IMPORTED_TARGET libavutil)
mocaman_sim_library(mocaman_export SOURCES mcap_writer.cc run_export.cc replay_export.cc
  LINKS mocaman_io PkgConfig::AVUTIL yaml-cpp)
