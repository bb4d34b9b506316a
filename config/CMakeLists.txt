# Typed configuration (spec.hpp, scenario.hpp) and its strict YAML binding.
file(GLOB DCABOT_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_config ${DCABOT_CONFIG_SOURCES})
add_library(dcabot::config ALIAS dcabot_config)
target_include_directories(dcabot_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_config PUBLIC dcabot::common dcabot::dca PRIVATE yaml-cpp fmt::fmt)
dcabot_set_warnings(dcabot_config)
target_compile_definitions(dcabot_config PRIVATE DCABOT_DATA_DIR="${PROJECT_SOURCE_DIR}")
