file(GLOB DCABOT_ROBOT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_robot_tests SOURCES ${DCABOT_ROBOT_TEST_SOURCES} LIBS dcabot::robot)
# The vision tests hold OpenCV images of their own (robot's headers do not include it).
target_link_libraries(dcabot_robot_tests PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
