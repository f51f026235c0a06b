include(GoogleTest)
if(SEAHOP_SANITIZE)
  add_compile_definitions(SEAHOP_SANITIZER_PASS)  # tests/support/sanitizer_pass.h
endif()
# Registers a module's GoogleTest executable with CTest. The Release pass runs every test in a process of its
# own (one failure names one test). The sanitizer pass runs the executable in SHARDS shards (default 2), each
# one process for its share of the tests: an instrumented process costs a tenth of a second of CPU to start
# (shadow memory, the 10-80 MB binaries' pages), more than most tests take there, and several times more on
# slower virtual machines. The executables split into more shards are the longer ones; their shards start
# first (COST), so that no long shard is left to run alone at the end. A failing shard names its failing
# tests in its output.
function(seahop_add_gtests target)
  cmake_parse_arguments(ARG "" "SHARDS" "" ${ARGN})
  if(NOT ARG_SHARDS)
    set(ARG_SHARDS 2)
  endif()
  if(SEAHOP_SANITIZE)
    math(EXPR last "${ARG_SHARDS} - 1")
    foreach(shard RANGE ${last})
      add_test(NAME ${target}.shard${shard} COMMAND ${target})
      set_tests_properties(${target}.shard${shard} PROPERTIES
                           ENVIRONMENT "GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${shard}"
                           COST ${ARG_SHARDS})
    endforeach()
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
# One test executable per module folder (tests/<module>/CMakeLists.txt), each owned by its module.
foreach(module base plot models region parallel ocp reach deadbeat symmetry sweep sysid viability examples cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The Python module and the installed package (cmake --install, find_package(seahop), import seahop).
if(SEAHOP_PYTHON)
  add_subdirectory(python)
  if(NOT SEAHOP_SANITIZE)  # the docs' blocks (Python ones too) against the Release build
    add_subdirectory(docs)
  endif()
endif()
if(NOT SEAHOP_SANITIZE)  # see SEAHOP_SANITIZE in the top-level CMakeLists.txt
  add_subdirectory(install)
endif()
