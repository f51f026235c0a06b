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
# Under the sanitizers: CGAL 5.5's arrangement iterators (Arrangement_2_iterators.h, used by the Boolean
# operations here) downcast the halfedge structure's base pointers to the derived Face type, which UBSan's
# vptr check reports ("downcast of address ... which does not point to an object of type 'Face'") on valid
# input. That check is left out for this one file of third-party header code; every other check stays, and
# the vptr check stays on everywhere else.
if(SEAHOP_SANITIZE)
  set_source_files_properties(src/region_boolean.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
