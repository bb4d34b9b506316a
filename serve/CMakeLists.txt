# `dcabot serve`: the simulated robot behind the ARCOS protocol, camera as MJPEG.
file(GLOB DCABOT_SERVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_serve ${DCABOT_SERVE_SOURCES})
add_library(dcabot::serve ALIAS dcabot_serve)
target_include_directories(dcabot_serve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_serve PUBLIC dcabot::sim dcabot::p3dx dcabot::motion PRIVATE opencv_core opencv_imgproc dcabot_media)
dcabot_set_warnings(dcabot_serve)
