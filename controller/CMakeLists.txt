# mocaman_controller: the code that would run on the robot. Eigen, urdfdom, KDL, yaml-cpp only.
add_library(mocaman_controller STATIC
  admittance.cc
  base_admittance.cc
  button_board.cc
  chain_kernels.cc
  controller_config.cc
  moca_man_controller.cc
  modes.cc
  robot_model.cc
  urdf_to_kdl.cc
  whole_body_impedance.cc
  wrench_estimator.cc
  yaml_reader.cc
)
target_include_directories(mocaman_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(mocaman_controller SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(mocaman_controller PUBLIC Eigen3::Eigen ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES} yaml-cpp)
target_compile_options(mocaman_controller PRIVATE ${MOCAMAN_WARNINGS})
