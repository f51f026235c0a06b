# Sources are globbed so that parallel work on the module adds files without touching this list.
file(GLOB SEAHOP_MODELS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_models ${SEAHOP_MODELS_SOURCES})
add_library(seahop::models ALIAS seahop_models)
target_include_directories(seahop_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seahop_models PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
