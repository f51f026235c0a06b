# Sources are globbed so that parallel work on the module adds files without touching this list.
file(GLOB SEAHOP_MODELS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_models ${SEAHOP_MODELS_SOURCES})
add_library(seahop::models ALIAS seahop_models)
target_include_directories(seahop_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seahop_models PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
# Provenance of every JSON result (models/provenance.h): the version and the commit at configure time, on
# one source file only so a new commit recompiles nothing else.
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE SEAHOP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/provenance.cpp PROPERTIES COMPILE_DEFINITIONS
                            "SEAHOP_VERSION=\"${PROJECT_VERSION}\";SEAHOP_GIT_COMMIT=\"${SEAHOP_GIT_COMMIT}\"")
