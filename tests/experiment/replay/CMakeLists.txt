file(GLOB DCABOT_REPLAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_replay_tests SOURCES ${DCABOT_REPLAY_TEST_SOURCES} LIBS dcabot::replay dcabot::run)
