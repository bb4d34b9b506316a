# Replays of a recorded run: its stream through a classifier, or its raw sensors through a
# controller, into the recorder a run uses.
file(GLOB DCABOT_REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_replay ${DCABOT_REPLAY_SOURCES})
add_library(dcabot::replay ALIAS dcabot_replay)
target_include_directories(dcabot_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_replay PUBLIC dcabot::run dcabot::stream
                                 PRIVATE dcabot::record dcabot::tools fmt::fmt opencv_core)
dcabot_set_warnings(dcabot_replay)
