# A project outside this repository that uses the installed controller package.
cmake_minimum_required(VERSION 3.22)
project(mocaman_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mocaman_controller 0.1 REQUIRED CONFIG)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE mocaman::mocaman_controller)
