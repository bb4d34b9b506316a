# The P3-DX's onboard motion control (what ARCOS does with VEL, HEAD, MOVE, ...):
# pure C++, no physics and no protocol, so the simulated device, `dcabot serve`
# and the controller's aria_wander behaviour all drive through the same model.
file(GLOB DCABOT_MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_motion ${DCABOT_MOTION_SOURCES})
add_library(dcabot::motion ALIAS dcabot_motion)
target_include_directories(dcabot_motion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_motion PUBLIC dcabot::common)
dcabot_set_warnings(dcabot_motion)
