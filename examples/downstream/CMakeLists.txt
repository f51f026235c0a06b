# A project of its own that uses an installed seahop:
#   cmake -S examples/downstream -B build-downstream -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-downstream
#   ./build-downstream/apex_step
# It needs seahop::models only, so it compiles one file and links one static library (plus yaml-cpp).
cmake_minimum_required(VERSION 3.18)
project(seahop_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(seahop 0.1 CONFIG REQUIRED)

add_executable(apex_step apex_step.cpp)
target_link_libraries(apex_step PRIVATE seahop::models)
