# mocaman_controller: the code that would run on the robot. Eigen, urdfdom, KDL, yaml-cpp only.
add_library(mocaman_controller STATIC
  robot_model.cc
  urdf_to_kdl.cc
)
target_include_directories(mocaman_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(mocaman_controller SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(mocaman_controller PUBLIC Eigen3::Eigen ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES} yaml-cpp)
target_compile_options(mocaman_controller PRIVATE ${MOCAMAN_WARNINGS})
