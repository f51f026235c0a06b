# Reachable apex sets. Sources are globbed so that parallel work on the module adds files without
# touching this list. CGAL stays private: only reach/src/region_hull.cpp and region_boolean.cpp include it,
# and the public headers are CGAL-free (compile time on small CI machines).
find_package(CGAL REQUIRED)  # Debian 12: header-only CGAL 5.5, brings GMP and MPFR

file(GLOB SEAHOP_REACH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_reach ${SEAHOP_REACH_SOURCES})
add_library(seahop::reach ALIAS seahop_reach)
seahop_install_module(reach)  # public headers, install rules, export as seahop::reach (cmake/SeahopInstall.cmake)
target_link_libraries(seahop_reach PUBLIC seahop::models PRIVATE CGAL::CGAL)
if(TARGET seahop_ocp)
  target_link_libraries(seahop_reach PUBLIC seahop_ocp)
endif()
