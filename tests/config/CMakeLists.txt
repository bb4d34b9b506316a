dcabot_add_test(dcabot_config_tests
  SOURCES config_load_test.cpp config_reject_test.cpp scenario_test.cpp
  LIBS dcabot::config)
