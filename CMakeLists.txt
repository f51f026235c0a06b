cmake_minimum_required(VERSION 3.18)
project(seahop VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEAHOP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SEAHOP_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(SEAHOP_BUILD_EXAMPLES "Build the example programs" ON)
option(SEAHOP_PYTHON "Build the Python module (pybind11)" ON)
# CI's second pass (scripts/sanitize.sh): everything under GCC's AddressSanitizer (leaks included) and
# UndefinedBehaviorSanitizer, every UB report fatal. The install test is left out of such a tree: it builds a
# downstream project against the installed libraries, which would need the sanitizer runtime too.
option(SEAHOP_SANITIZE "Build with -fsanitize=address,undefined (UB reports fatal)" OFF)
if(SEAHOP_SANITIZE)
  # Every UBSan check but null and alignment: with ASan in the same build, a null or misaligned SIMD access
  # faults and ASan reports it with its stack, and these two checks (one per pointer use) doubled the compile
  # time, which is what decides whether this pass fits CI. For the same reason ASan does not poison each
  # local's stack slot outside its scope (use-after-scope: 16-22 % of a TU's compile time); heap, stack and
  # global overflows, use after free and leaks are all still caught.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment -fno-sanitize-recover=undefined
                      -fno-sanitize-address-use-after-scope -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SeahopInstall)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's Ipopt 3.11 needs the pkg-config cflags (they carry -DHAVE_CSTDDEF).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_compile_options(-Wall -Wextra)

# Build time (docs/architecture.md has the measurements). Unity builds: each target's sources are compiled as
# a few combined translation units, so the heavy headers every file needs (CLI11, nlohmann-json, Eigen,
# GoogleTest) are parsed and their inline code generated once per unit rather than once per file.
# -DSEAHOP_UNITY_BUILD=OFF for quick rebuilds of one file while editing.
option(SEAHOP_UNITY_BUILD "Compile each target as a few combined translation units (faster clean builds)" ON)
if(SEAHOP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()
# Code that only drives the libraries (the command line, the Python bindings, tests, examples) is compiled
# at -O1 in optimised builds: it spends no measurable time of its own, and its heavy header-only
# dependencies (CLI11, GoogleTest, pybind11) cost a third less to compile. The libraries keep the build
# type's flags (-O3 for Release). In the sanitizer tree it is compiled at -O0: instrumented and optimised,
# the tests and the command took 175 s of CPU to compile against 115 s at -O0, for 4 s more of tests.
function(seahop_driver_code target)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)
  elseif(SEAHOP_SANITIZE)
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()

option(SEAHOP_WITH_MPI "Build the MPI engine of the farmed commands (seahop sweep) when MPI (Open MPI) is found" ON)
if(SEAHOP_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (no deprecated C++ bindings)
  find_package(MPI COMPONENTS CXX)
endif()
# Modules, each one capability with its own library target; dependencies only point down, in this order
# (docs/architecture.md): base -> plot, models, region, parallel -> ocp -> reach, deadbeat, symmetry, sysid,
# viability -> sweep -> cli, python.
foreach(module base plot models region parallel ocp reach deadbeat symmetry sysid viability sweep)
  add_subdirectory(${module})
endforeach()
# Every module at once (examples, benchmarks): seahop::seahop, as the installed package's umbrella target.
add_library(seahop_all INTERFACE)
add_library(seahop::seahop ALIAS seahop_all)
target_link_libraries(seahop_all INTERFACE seahop::base seahop::plot seahop::models seahop::region seahop::parallel
                      seahop::ocp seahop::reach seahop::deadbeat seahop::symmetry seahop::sysid seahop::viability
                      seahop::sweep)
add_subdirectory(cli)
if(SEAHOP_PYTHON)
  add_subdirectory(python)
endif()
seahop_install_package()

if(SEAHOP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SEAHOP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SEAHOP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
