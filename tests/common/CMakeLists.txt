dcabot_add_test(dcabot_common_tests
  SOURCES files_test.cpp schema_test.cpp schema_lines_test.cpp schema_mapping_test.cpp write_file_test.cpp stop_test.cpp
  LIBS dcabot::common)
