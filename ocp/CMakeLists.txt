# seahop::ocp: direct collocation of the stance, the Ipopt TNLP adapter, AD derivatives, re-simulation.
# Sources are globbed so that new files need no edit here.
find_package(Ceres REQUIRED)
file(GLOB SEAHOP_OCP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_ocp ${SEAHOP_OCP_SOURCES})
add_library(seahop::ocp ALIAS seahop_ocp)
seahop_install_module(ocp)  # public headers, install rules, export as seahop::ocp (cmake/SeahopInstall.cmake)
# Ceres is public only for its header-only ceres/jet.h, which autodiff_block.h needs so that users (and the
# tests) can build their own AD blocks; Ipopt stays private to src/ (the solve and its TNLP adapter).
# seahop::parallel for the byte codec of a stance motion (trajectory_bytes.h), used by the modules that
# solve in worker processes.
target_link_libraries(seahop_ocp PUBLIC seahop::models seahop::parallel Ceres::ceres PRIVATE PkgConfig::IPOPT)
