# mocaman_controller: the code that would run on the robot. Eigen, urdfdom, KDL, yaml-cpp only.
include(GNUInstallDirs)
add_library(mocaman_controller STATIC
  admittance.cc
  admittance_stabilizer.cc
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
target_include_directories(mocaman_controller PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(mocaman_controller SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(mocaman_controller PUBLIC Eigen3::Eigen ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES} yaml-cpp)
target_compile_options(mocaman_controller PRIVATE ${MOCAMAN_WARNINGS})

# The controller as a CMake package: `cmake --install` puts the library, its headers (as
# <controller/...>) and an exported target mocaman::mocaman_controller where
# find_package(mocaman_controller) finds them (tests/package builds a consumer against it).
include(CMakePackageConfigHelpers)
set_target_properties(mocaman_controller PROPERTIES EXPORT_NAME mocaman_controller)
add_library(mocaman::mocaman_controller ALIAS mocaman_controller)
file(GLOB MOCAMAN_CONTROLLER_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
install(TARGETS mocaman_controller EXPORT mocaman_controllerTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${MOCAMAN_CONTROLLER_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/controller)
set(MOCAMAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mocaman_controller)
install(EXPORT mocaman_controllerTargets NAMESPACE mocaman:: DESTINATION ${MOCAMAN_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/mocaman_controllerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mocaman_controllerConfig.cmake INSTALL_DESTINATION ${MOCAMAN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mocaman_controllerConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mocaman_controllerConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mocaman_controllerConfigVersion.cmake DESTINATION ${MOCAMAN_CMAKE_DIR})
