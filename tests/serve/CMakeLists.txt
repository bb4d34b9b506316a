dcabot_add_test(dcabot_serve_tests SOURCES mjpeg_test.cpp serve_motion_test.cpp serve_fleet_test.cpp
                LIBS dcabot::serve dcabot::p3dx dcabot::config)
# mjpeg_test reaches the server's private MjpegServer.
target_include_directories(dcabot_serve_tests PRIVATE ${PROJECT_SOURCE_DIR}/serve/src)
