file(GLOB DCABOT_TOOLS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_tools_tests SOURCES ${DCABOT_TOOLS_TEST_SOURCES} LIBS dcabot::tools dcabot::stream)
