# seahop::symmetry: the enforced-symmetry stance (paper Sec. II-C).
file(GLOB SEAHOP_SYMMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_symmetry ${SEAHOP_SYMMETRY_SOURCES})
add_library(seahop::symmetry ALIAS seahop_symmetry)
seahop_install_module(symmetry)
target_link_libraries(seahop_symmetry PUBLIC seahop::models seahop::plot)  # plot: FigureOptions in its header
