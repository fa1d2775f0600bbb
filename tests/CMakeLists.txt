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
mocaman_test(test_whole_body unit controller/test_whole_body.cc)
mocaman_test(test_admittance unit controller/test_admittance.cc)
mocaman_test(test_wrench_estimator unit controller/test_wrench_estimator.cc)
mocaman_test(test_base_admittance unit controller/test_base_admittance.cc)
mocaman_test(test_buttons_modes unit controller/test_buttons_modes.cc)
mocaman_test(test_config unit controller/test_config.cc)
mocaman_test(test_controller unit controller/test_controller.cc)
mocaman_test(test_controller_alloc unit controller/test_controller_alloc.cc)

# Benchmarks (not ctest tests): Google Benchmark, Debian's libbenchmark-dev.
find_package(benchmark REQUIRED CONFIG)
add_executable(bench_controller bench/bench_controller.cc)
target_link_libraries(bench_controller PRIVATE mocaman_sim benchmark::benchmark)
target_include_directories(bench_controller PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_controller PRIVATE MOCAMAN_SOURCE_DIR="${MOCAMAN_SOURCE_DIR}" MOCAMAN_BINARY="$<TARGET_FILE:mocaman>")
set_target_properties(bench_controller PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)

mocaman_test(test_closed_loop integration integration/test_closed_loop.cc)
mocaman_test(test_cli_run integration integration/test_cli_run.cc)
mocaman_test(test_painting integration integration/test_painting.cc)
mocaman_test(test_golden integration sim/test_golden.cc)
mocaman_test(test_sweep integration integration/test_sweep.cc)
mocaman_test(test_video integration integration/test_video.cc)
target_link_libraries(test_video PRIVATE mocaman_render)
mocaman_test(test_chain_kernels unit controller/test_chain_kernels.cc)
