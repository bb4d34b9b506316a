# The robot boundary (ros2_control's hardware_interface in spirit): the Device
# interface and the plain value structs that cross it, the scripted device for
# tests, the antigen encoding of a place, and wheel odometry. Depends on the
# typed configuration only, so sim, p3dx and serve need no controller, OpenCV
# or DCA to implement a robot.
file(GLOB DCABOT_ROBOT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_robot_io ${DCABOT_ROBOT_IO_SOURCES})
add_library(dcabot::robot_io ALIAS dcabot_robot_io)
target_include_directories(dcabot_robot_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_robot_io PUBLIC dcabot::config)
dcabot_set_warnings(dcabot_robot_io)
