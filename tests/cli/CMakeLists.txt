# Command-line contract tests: run the real `seahop` binary, check JSON keys, files and exit codes.
file(GLOB SEAHOP_TEST_CLI CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(seahop_tests_cli ${SEAHOP_TEST_CLI})
seahop_driver_code(seahop_tests_cli)
target_link_libraries(seahop_tests_cli PRIVATE seahop::models GTest::gtest_main)
target_link_libraries(seahop_tests_cli PRIVATE seahop_cli seahop_parallel_no_mpi)  # test_cli_output.cpp: the output session itself
target_compile_definitions(seahop_tests_cli PRIVATE SEAHOP_BIN="$<TARGET_FILE:seahop>"
                                                    SEAHOP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
add_dependencies(seahop_tests_cli seahop)
gtest_discover_tests(seahop_tests_cli DISCOVERY_TIMEOUT 60)
