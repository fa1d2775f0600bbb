include(GoogleTest)

# mocaman_test(NAME LABEL SOURCES...): one gtest binary, registered with ctest under LABEL.
function(mocaman_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mocaman_sim GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    MOCAMAN_SOURCE_DIR="${MOCAMAN_SOURCE_DIR}"
    MOCAMAN_BINARY="$<TARGET_FILE:mocaman>")
  target_compile_options(${name} PRIVATE ${MOCAMAN_WARNINGS})
  add_dependencies(${name} mocaman)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

mocaman_test(test_models unit sim/test_models.cc)
mocaman_test(test_model_pair unit sim/test_model_pair.cc)
mocaman_test(test_panda_dh unit controller/test_panda_dh.cc)
mocaman_test(test_cli_model_info unit sim/test_cli_model_info.cc)
