dcabot_add_test(dcabot_config_tests
  SOURCES config_load_test.cpp config_reject_test.cpp scenario_test.cpp replay_text_test.cpp
          yaml_guard_test.cpp reference_test.cpp classifier_spec_test.cpp study_test.cpp
          command_keys_test.cpp events_test.cpp fleet_test.cpp
  LIBS dcabot::config)
