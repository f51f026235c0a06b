# seahop::plot: the one plotting layer, a small SVG writer used by every figure; PDF and PNG are rendered from
# the SVG by librsvg and cairo (in src/export.cpp only, outside the unity units: glib's macros stay there).
file(GLOB SEAHOP_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_plot ${SEAHOP_PLOT_SOURCES})
add_library(seahop::plot ALIAS seahop_plot)
seahop_install_module(plot)
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo cairo-pdf cairo-png)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/export.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# Private: only export.cpp includes them; a user of the static library links them (the package finds them).
target_link_libraries(seahop_plot PUBLIC seahop::base PRIVATE PkgConfig::RSVG)
