# The simulated world: Bullet physics, the P3-DX body, laser, sonar, encoders,
# the OSMesa camera (through dcabot_render) and the `sim` robot::Device.
file(GLOB DCABOT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_sim ${DCABOT_SIM_SOURCES})
add_library(dcabot::sim ALIAS dcabot_sim)
target_include_directories(dcabot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# robot_io for the Device interface. No OpenCV: draw/ makes the pictures.
target_link_libraries(dcabot_sim PUBLIC dcabot::config dcabot::common dcabot::motion dcabot::robot_io dcabot_render
                                        Eigen3::Eigen
                                 PRIVATE PkgConfig::BULLET)
dcabot_set_warnings(dcabot_sim)
