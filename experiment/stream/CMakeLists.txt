# The stream of a run: stream.bin's format (STREAM-FORMAT.md), its checked blocks, the raw
# sensors file, the NAME.part files a run grows, and the run's key and seeds its header names.
file(GLOB DCABOT_STREAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_stream ${DCABOT_STREAM_SOURCES})
add_library(dcabot::stream ALIAS dcabot_stream)
target_include_directories(dcabot_stream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_stream PUBLIC dcabot::config dcabot::robot dcabot::robot_io dcabot::media
                                 PRIVATE fmt::fmt opencv_imgproc)
dcabot_set_warnings(dcabot_stream)
