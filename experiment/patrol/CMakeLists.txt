# A fleet's radio and what its robots share over it (patrol.sharing): messages
# sent, lost, out of range and delivered, and each robot's merged MCAV view.
file(GLOB DCABOT_PATROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_patrol ${DCABOT_PATROL_SOURCES})
add_library(dcabot::patrol ALIAS dcabot_patrol)
target_include_directories(dcabot_patrol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_patrol PUBLIC dcabot::config dcabot::dca)
dcabot_set_warnings(dcabot_patrol)
