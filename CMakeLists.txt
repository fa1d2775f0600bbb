cmake_minimum_required(VERSION 3.22)
project(mocaman_sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MOCAMAN_WERROR "Treat warnings in project code as errors" ON)
set(MOCAMAN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(MOCAMAN_WERROR)
  list(APPEND MOCAMAN_WARNINGS -Werror)
endif()

find_package(mujoco 2.2.2 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED CONFIG)
find_package(orocos_kdl REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# The version `mocaman --version` prints: git describe when this is a checkout, else the project's.
set(MOCAMAN_VERSION ${PROJECT_VERSION})
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} OUTPUT_VARIABLE _describe OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _describe)
    set(MOCAMAN_VERSION "${PROJECT_VERSION} (${_describe})")
  endif()
endif()

# Paths the programs and tests use to find the shipped models and scenarios.
set(MOCAMAN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# The Python module (python/): the static libraries go into its shared object, so all code is
# position independent.
option(MOCAMAN_PYTHON "Build the Python module mocaman (pybind11)" ON)
if(MOCAMAN_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(controller)
add_subdirectory(sim)
if(MOCAMAN_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install_data.cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
