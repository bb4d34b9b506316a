dcabot_add_test(dcabot_dca_tests
  SOURCES dca_test.cpp assignment_test.cpp ddca_test.cpp mcav_test.cpp stream_test.cpp
          replay_test.cpp
  LIBS dcabot_dca)
