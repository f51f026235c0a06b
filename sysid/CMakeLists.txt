# System identification from drop-test logs (Ceres). Sources are globbed so the module grows by adding files.
find_package(Ceres REQUIRED)
file(GLOB SEAHOP_SYSID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_sysid ${SEAHOP_SYSID_SOURCES})
add_library(seahop::sysid ALIAS seahop_sysid)
seahop_install_module(sysid)  # public headers, install rules, export as seahop::sysid (cmake/SeahopInstall.cmake)
# Ceres stays private: the public headers take plain doubles, so only sysid/src compiles Ceres templates.
target_link_libraries(seahop_sysid PUBLIC seahop::models seahop::plot PRIVATE Ceres::ceres yaml-cpp)  # plot: FigureOptions in fit.h
