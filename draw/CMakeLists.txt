# Pictures drawn from what the simulation saw: `dcabot sense`'s top-down map and
# camera PNGs (OpenCV's drawing, media's PNG encoder), and `dcabot video`'s
# frames of a recorded run (its stream, its classes, its camera rendered
# again). sim itself draws nothing and links no OpenCV.
file(GLOB DCABOT_DRAW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_draw ${DCABOT_DRAW_SOURCES})
add_library(dcabot::draw ALIAS dcabot_draw)
target_include_directories(dcabot_draw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_draw PUBLIC dcabot::sim dcabot::config dcabot::common dcabot::robot_io
                                         dcabot_analysis dcabot_dca opencv_core
                                  PRIVATE opencv_imgproc dcabot_media dcabot_robot dcabot_stream)
dcabot_set_warnings(dcabot_draw)
