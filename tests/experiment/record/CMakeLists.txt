file(GLOB DCABOT_RECORD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_record_tests SOURCES ${DCABOT_RECORD_TEST_SOURCES} LIBS dcabot::record dcabot_sim)
target_include_directories(dcabot_record_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiment/record/src)
