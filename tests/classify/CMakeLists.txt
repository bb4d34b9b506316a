file(GLOB DCABOT_CLASSIFY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_classify_tests SOURCES ${DCABOT_CLASSIFY_TEST_SOURCES}
                LIBS dcabot::classify dcabot::dca)
