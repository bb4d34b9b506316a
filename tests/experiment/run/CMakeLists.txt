file(GLOB DCABOT_RUN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_run_tests SOURCES ${DCABOT_RUN_TEST_SOURCES} LIBS dcabot::run dcabot::replay dcabot_sim dcabot_robot dcabot_render)
# vision_render_test measures the rendered cylinder with OpenCV (robot's headers do not include it).
target_link_libraries(dcabot_run_tests PRIVATE opencv_core opencv_imgproc)
