add_library(seahop_models
  src/params.cpp
  src/config.cpp
  src/io.cpp
  src/svg.cpp
)
add_library(seahop::models ALIAS seahop_models)
target_include_directories(seahop_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seahop_models PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
