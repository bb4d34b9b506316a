# The DCA: standard library only (plus the header-only common helpers).
file(GLOB DCABOT_DCA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_dca ${DCABOT_DCA_SOURCES})
add_library(dcabot::dca ALIAS dcabot_dca)
target_include_directories(dcabot_dca PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_dca PUBLIC dcabot::common)
dcabot_set_warnings(dcabot_dca)
