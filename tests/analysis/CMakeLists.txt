file(GLOB DCABOT_ANALYSIS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_analysis_tests SOURCES ${DCABOT_ANALYSIS_TEST_SOURCES}
                LIBS dcabot::analysis)
target_include_directories(dcabot_analysis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
