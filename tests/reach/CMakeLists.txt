file(GLOB SEAHOP_TEST_REACH CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(seahop_tests_reach ${SEAHOP_TEST_REACH})
seahop_driver_code(seahop_tests_reach)
target_link_libraries(seahop_tests_reach PRIVATE seahop::reach GTest::gtest_main)
target_compile_definitions(seahop_tests_reach PRIVATE SEAHOP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
seahop_add_gtests(seahop_tests_reach SHARDS 6)  # its boundary tests are the longest
