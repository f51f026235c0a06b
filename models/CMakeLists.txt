# seahop::models: parameters and presets, the templated ALSLIP equations, actuator motions, the
# event-located simulator, the spring sizing of eq. 8, and Hopper B (models/*/hopper_b/). Sources are globbed
# so that new files need no edit here.
file(GLOB_RECURSE SEAHOP_MODELS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_models ${SEAHOP_MODELS_SOURCES})
add_library(seahop::models ALIAS seahop_models)
seahop_install_module(models)
target_link_libraries(seahop_models PUBLIC seahop::base Eigen3::Eigen nlohmann_json::nlohmann_json)
