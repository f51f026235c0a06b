# libFuzzer targets for every parser of user files. A separate small build (not part of the main tree, so
# the normal build needs no clang): scripts/fuzz.sh TARGET SECONDS configures it with clang++ and
# -fsanitize=address,undefined,fuzzer and compiles only the parser sources each target needs.
cmake_minimum_required(VERSION 3.18)
project(seahop_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/: configure with CXX=clang++ (libFuzzer)")
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CGAL REQUIRED)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
# -fno-sanitize=vptr: CGAL 5.5's arrangement iterators (region compare) downcast in a way the vptr check reports
# inside CGAL's headers on the first valid square; every other UBSan check stays on and fatal.
set(SAN -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
add_compile_options(${SAN} -fsanitize=fuzzer-no-link)
add_link_options(${SAN})

# The parsers and what they pull in (parameter tables, validation, strict YAML, regions).
add_library(fuzz_parsers STATIC
  ${ROOT}/base/src/input_file.cpp ${ROOT}/base/src/validate.cpp ${ROOT}/base/src/yaml_strict.cpp ${ROOT}/base/src/io.cpp
  ${ROOT}/models/src/config.cpp ${ROOT}/models/src/params.cpp
  ${ROOT}/models/src/hopper_b/params.cpp ${ROOT}/models/src/hopper_b/limits.cpp
  ${ROOT}/sysid/src/drop_log.cpp
  ${ROOT}/deadbeat/src/terrain.cpp
  ${ROOT}/region/src/region_io.cpp ${ROOT}/region/src/region.cpp ${ROOT}/region/src/hull.cpp
  ${ROOT}/region/src/boolean.cpp)
target_include_directories(fuzz_parsers PUBLIC ${ROOT}/base/include ${ROOT}/models/include ${ROOT}/sysid/include
                           ${ROOT}/region/include ${ROOT}/deadbeat/include ${ROOT}/plot/include
                           ${ROOT}/ocp/include ${ROOT}/parallel/include)
target_link_libraries(fuzz_parsers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp CGAL::CGAL)

foreach(t drop_log manifest yaml_config terrain region)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fuzz_parsers)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
