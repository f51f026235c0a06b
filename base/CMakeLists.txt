# seahop::base: what every module shares and no model needs to know about: errors, input files and strict
# YAML, number validation, atomic output files and JSON helpers, provenance, the Progress interface, the
# point type of the apex plane.
file(GLOB SEAHOP_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_base ${SEAHOP_BASE_SOURCES})
add_library(seahop::base ALIAS seahop_base)
seahop_install_module(base)  # public headers, install rules, export as seahop::base (cmake/SeahopInstall.cmake)
target_link_libraries(seahop_base PUBLIC nlohmann_json::nlohmann_json yaml-cpp)
# Provenance of every JSON result (base/provenance.h): the version and the commit at configure time, on one
# source file only so that a new commit recompiles nothing else (and that file outside the unity units).
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE SEAHOP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/provenance.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            COMPILE_DEFINITIONS "SEAHOP_VERSION=\"${PROJECT_VERSION}\";SEAHOP_GIT_COMMIT=\"${SEAHOP_GIT_COMMIT}\"")
