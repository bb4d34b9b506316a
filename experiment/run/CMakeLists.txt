# One run: the device (simulated or real), the controller and the recorder in one loop, and
# the RunModel every run of a configuration shares.
file(GLOB DCABOT_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_run ${DCABOT_RUN_SOURCES})
add_library(dcabot::run ALIAS dcabot_run)
target_include_directories(dcabot_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_run PUBLIC dcabot::record dcabot::stream dcabot::analysis dcabot::classify dcabot::robot dcabot::config
                                 PRIVATE dcabot_sim dcabot_p3dx dcabot_media dcabot::patrol fmt::fmt opencv_core)
dcabot_set_warnings(dcabot_run)
