# `dcabot export --rosbag`: a run folder as a ROS 1 bag. Built only when CMake found ROS 1's
# bag library and message packages (cmake/Dependencies.cmake); nothing else links it.
if(NOT DCABOT_HAVE_ROSBAG)
  return()
endif()
add_library(dcabot_bag src/export.cpp src/ros1_writer.cpp)
add_library(dcabot::bag ALIAS dcabot_bag)
target_include_directories(dcabot_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_bag PUBLIC dcabot::config
                                 PRIVATE dcabot::analysis dcabot::dca dcabot::media
                                         dcabot::robot_io dcabot::stream ros1_bag
                                         opencv_core)
# ROS 1's message headers need C++17 (std::allocator<void>::rebind is gone in C++20); the
# later -std wins. Alone, not in a unity batch.
set_source_files_properties(src/ros1_writer.cpp PROPERTIES COMPILE_OPTIONS -std=c++17
                                                           SKIP_UNITY_BUILD_INCLUSION ON)
dcabot_set_warnings(dcabot_bag)
