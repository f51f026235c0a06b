# seahop::region: planar regions of apex states (hulls, Booleans, Hausdorff distance) and their files. CGAL
# stays private to this module: only src/boolean.cpp and src/hull.cpp include it, and the public headers
# are CGAL-free (compile time everywhere else).
find_package(CGAL REQUIRED)  # Debian 12: header-only CGAL 5.5, brings GMP and MPFR
file(GLOB SEAHOP_REGION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_region ${SEAHOP_REGION_SOURCES})
add_library(seahop::region ALIAS seahop_region)
seahop_install_module(region)
target_link_libraries(seahop_region PUBLIC seahop::base PRIVATE CGAL::CGAL)
# The two CGAL files form their own unity unit (CGAL parsed once), the CGAL-free ones another.
set_source_files_properties(src/boolean.cpp src/hull.cpp PROPERTIES UNITY_GROUP cgal)
set_source_files_properties(src/region.cpp src/region_io.cpp PROPERTIES UNITY_GROUP plain)
set_target_properties(seahop_region PROPERTIES UNITY_BUILD_MODE GROUP)
# Under the sanitizers: CGAL 5.5's arrangement iterators (Arrangement_2_iterators.h, used by the Boolean
# operations here) downcast the halfedge structure's base pointers to the derived Face type, which UBSan's
# vptr check reports ("downcast of address ... which does not point to an object of type 'Face'") on valid
# input. That check is left out for the CGAL unit of third-party header code; every other check stays, and
# the vptr check stays on everywhere else.
if(SEAHOP_SANITIZE)
  set_source_files_properties(src/boolean.cpp src/hull.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
