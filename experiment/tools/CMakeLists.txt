# The tools around runs: calibrate (the PAMP scale) and train (the MLP's training runs).
file(GLOB DCABOT_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_tools ${DCABOT_TOOLS_SOURCES})
add_library(dcabot::tools ALIAS dcabot_tools)
target_include_directories(dcabot_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_tools PUBLIC dcabot::run dcabot::analysis dcabot::classify
                                 PRIVATE dcabot::pool dcabot::record dcabot::stream dcabot::robot fmt::fmt)
dcabot_set_warnings(dcabot_tools)
