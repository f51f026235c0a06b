# Links the umbrella seahop::seahop: the usage requirements of every module (GMP/MPFR for CGAL, Ceres,
# Ipopt) must come with the installed targets.
cmake_minimum_required(VERSION 3.18)
project(seahop_umbrella LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(seahop 0.1 CONFIG REQUIRED)  # every module
add_executable(umbrella main.cpp)
target_link_libraries(umbrella PRIVATE seahop::seahop)
