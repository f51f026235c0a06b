# seahop::deadbeat: the deadbeat controller, its terrain tolerance (step classes and true limits) and
# multi-hop runs over unsensed terrain.
file(GLOB SEAHOP_DEADBEAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_deadbeat ${SEAHOP_DEADBEAT_SOURCES})
add_library(seahop::deadbeat ALIAS seahop_deadbeat)
seahop_install_module(deadbeat)
target_link_libraries(seahop_deadbeat PUBLIC seahop::models seahop::ocp seahop::plot PRIVATE seahop::parallel)
