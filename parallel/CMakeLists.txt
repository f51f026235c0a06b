# seahop::parallel: the execution layer (batches of independent tasks on threads or worker processes).
file(GLOB SEAHOP_PARALLEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_parallel ${SEAHOP_PARALLEL_SOURCES})
add_library(seahop::parallel ALIAS seahop_parallel)
seahop_install_module(parallel)
target_link_libraries(seahop_parallel PUBLIC seahop::base)
