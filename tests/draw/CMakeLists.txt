file(GLOB DCABOT_DRAW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# dcabot_run: video_test makes a short run to draw.
dcabot_add_test(dcabot_draw_tests SOURCES ${DCABOT_DRAW_TEST_SOURCES}
                LIBS dcabot_draw dcabot_run dcabot_media dcabot_stream)
target_link_libraries(dcabot_draw_tests PRIVATE opencv_core opencv_imgcodecs)  # decodes the PNGs
