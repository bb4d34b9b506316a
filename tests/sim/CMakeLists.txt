file(GLOB DCABOT_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
dcabot_add_test(dcabot_sim_tests SOURCES ${DCABOT_SIM_TEST_SOURCES} LIBS dcabot_sim)
target_link_libraries(dcabot_sim_tests PRIVATE dcabot_config)
