# seahop::reach: reachable apex sets: sampled actuator families, true boundaries by optimal control (the
# tracer in src/boundary/), and the comparison of the two.
file(GLOB_RECURSE SEAHOP_REACH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_reach ${SEAHOP_REACH_SOURCES})
add_library(seahop::reach ALIAS seahop_reach)
seahop_install_module(reach)
target_link_libraries(seahop_reach PUBLIC seahop::models seahop::region seahop::ocp seahop::plot PRIVATE seahop::parallel)
