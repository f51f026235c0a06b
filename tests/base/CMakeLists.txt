# The shared input layer itself (seahop::base): the file reader, strict YAML, number and count parsing,
# the number format of messages.
file(GLOB SEAHOP_TEST_BASE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(seahop_tests_base ${SEAHOP_TEST_BASE})
seahop_driver_code(seahop_tests_base)
target_link_libraries(seahop_tests_base PRIVATE seahop::base GTest::gtest_main)
seahop_add_gtests(seahop_tests_base)
