file(GLOB DCABOT_STUDY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_study_tests SOURCES ${DCABOT_STUDY_TEST_SOURCES} LIBS dcabot::study dcabot::record dcabot::stream dcabot::replay dcabot::tools)
target_include_directories(dcabot_study_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiment/study/src)
