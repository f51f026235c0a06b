file(GLOB SEAHOP_TEST_OCP CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(seahop_tests_ocp ${SEAHOP_TEST_OCP})
target_link_libraries(seahop_tests_ocp PRIVATE seahop::ocp GTest::gtest_main)
gtest_discover_tests(seahop_tests_ocp DISCOVERY_TIMEOUT 60)
