dcabot_add_test(dcabot_serve_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/serve_motion_test.cpp
                LIBS dcabot::serve dcabot::p3dx dcabot::config)
