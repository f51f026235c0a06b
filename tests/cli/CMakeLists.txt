# Command-line contract tests: run the real `seahop` binary, check JSON keys, files and exit codes.
file(GLOB SEAHOP_TEST_CLI CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(SEAHOP_SANITIZE)
  # The sanitizer pass builds the tests of the command's own code: option and input checks, the output
  # session and its commit, the small tools, and the farm on MPI ranks (viability's, the one place where
  # Open MPI runs under the sanitizers). The tests that run a workload through the command (sweeps, OCP
  # boundaries, progress lines, figures, chains) spend their time in library code that the module tests run
  # under the sanitizers, and start the instrumented binary hundreds of times; the Release pass runs them.
  set(sanitizer_pass_files apex hardening input_files input_numbers mistakes output output_commit reach
                           sysid_plausible tools viability viability_farm)
  list(TRANSFORM sanitizer_pass_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_)
  list(TRANSFORM sanitizer_pass_files APPEND .cpp)
  set(SEAHOP_TEST_CLI ${sanitizer_pass_files})
endif()
add_executable(seahop_tests_cli ${SEAHOP_TEST_CLI})
seahop_driver_code(seahop_tests_cli)
target_link_libraries(seahop_tests_cli PRIVATE seahop::models GTest::gtest_main)
target_link_libraries(seahop_tests_cli PRIVATE seahop_cli seahop_parallel_no_mpi)  # test_cli_output.cpp: the output session itself
target_compile_definitions(seahop_tests_cli PRIVATE SEAHOP_BIN="$<TARGET_FILE:seahop>"
                                                    SEAHOP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
add_dependencies(seahop_tests_cli seahop)
seahop_add_gtests(seahop_tests_cli SHARDS 4)
