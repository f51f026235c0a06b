# seahop::viability: robust viability kernels and capture basins of the hopper over unsensed terrain, on a
# grid of apex states (the kernel engine is generic over the transition map).
file(GLOB SEAHOP_VIABILITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_viability ${SEAHOP_VIABILITY_SOURCES})
add_library(seahop::viability ALIAS seahop_viability)
seahop_install_module(viability)
find_package(Threads REQUIRED)
target_link_libraries(seahop_viability PUBLIC seahop::models seahop::parallel seahop::plot PRIVATE Threads::Threads)  # plot: FigureOptions in its header
