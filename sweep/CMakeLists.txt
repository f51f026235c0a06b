# seahop::sweep: design sweeps (spec, metrics, journal, output). Each metric calls the library function of
# its command, so this module sits above all of them.
file(GLOB SEAHOP_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_sweep ${SEAHOP_SWEEP_SOURCES})
add_library(seahop::sweep ALIAS seahop_sweep)
seahop_install_module(sweep)
target_link_libraries(seahop_sweep PUBLIC seahop::models seahop::parallel seahop::plot  # plot: FigureOptions in sweep.h
                      PRIVATE seahop::reach seahop::deadbeat seahop::symmetry yaml-cpp)
target_compile_definitions(seahop_sweep PRIVATE SEAHOP_VERSION="${PROJECT_VERSION}")
