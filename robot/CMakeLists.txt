# The controller that would run on the real robot: vision, signals, dead
# reckoning, behaviours, and the classifier (classify/: the DCA by default)
# beside them. It sees only robot::Device (robot/io); no Bullet, OpenGL or
# protocol code here.
file(GLOB DCABOT_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_robot ${DCABOT_ROBOT_SOURCES})
add_library(dcabot::robot ALIAS dcabot_robot)
target_include_directories(dcabot_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OpenCV is private: no header of robot's includes it (tests/robot/
# opencv_private_test.cpp). core and imgproc for the vision; media reads the
# training image (without loading imgcodecs).
target_link_libraries(dcabot_robot PUBLIC dcabot::classify dcabot::config dcabot::dca
                                          dcabot::robot_io
                                   PRIVATE opencv_core opencv_imgproc dcabot_media)
target_include_directories(dcabot_robot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
dcabot_set_warnings(dcabot_robot)
