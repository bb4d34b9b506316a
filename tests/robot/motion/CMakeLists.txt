dcabot_add_test(dcabot_motion_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/arcos_motion_test.cpp
                LIBS dcabot::motion)
