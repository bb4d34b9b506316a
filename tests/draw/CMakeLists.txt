file(GLOB DCABOT_DRAW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_draw_tests SOURCES ${DCABOT_DRAW_TEST_SOURCES} LIBS dcabot_draw)
target_link_libraries(dcabot_draw_tests PRIVATE opencv_core opencv_imgcodecs)  # decodes the PNGs
