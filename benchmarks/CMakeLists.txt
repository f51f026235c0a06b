# Each benchmarks/bench_*.cpp is one Google Benchmark executable linked against every seahop library.
file(GLOB SEAHOP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SEAHOP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE seahop::seahop benchmark::benchmark)
endforeach()
