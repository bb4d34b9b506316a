# The bag tests need ROS 1 (experiment/bag is built only when CMake found it).
if(TARGET dcabot_bag)
  dcabot_add_test(dcabot_bag_tests SOURCES bag_test.cpp run_fixture.cpp
                  LIBS dcabot::bag dcabot::run ros1_bag)
  # ROS 1's message headers need C++17, like experiment/bag/src/ros1_writer.cpp.
  set_source_files_properties(bag_test.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
endif()
