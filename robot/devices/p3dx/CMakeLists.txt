# The real Pioneer 3-DX behind robot::Device, and the ARCOS protocol engine
# (codec, client, server) that `dcabot serve` reuses.
file(GLOB DCABOT_P3DX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_p3dx ${DCABOT_P3DX_SOURCES})
add_library(dcabot::p3dx ALIAS dcabot_p3dx)
target_include_directories(dcabot_p3dx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_p3dx PUBLIC dcabot::config dcabot::motion dcabot::robot_io Threads::Threads
                                  PRIVATE opencv_core opencv_imgproc dcabot_media)
dcabot_set_warnings(dcabot_p3dx)
