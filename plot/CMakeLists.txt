# seahop::plot: the one plotting layer, a small dependency-free SVG writer used by every figure.
file(GLOB SEAHOP_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_plot ${SEAHOP_PLOT_SOURCES})
add_library(seahop::plot ALIAS seahop_plot)
seahop_install_module(plot)
target_link_libraries(seahop_plot PUBLIC seahop::base)
