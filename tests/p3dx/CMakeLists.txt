file(GLOB DCABOT_P3DX_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_p3dx_tests SOURCES ${DCABOT_P3DX_TEST_SOURCES}
                LIBS dcabot::p3dx opencv_core opencv_imgcodecs)
# sensor_watch_test reaches the device's private SensorWatch.
target_include_directories(dcabot_p3dx_tests PRIVATE ${PROJECT_SOURCE_DIR}/robot/devices/p3dx/src)
