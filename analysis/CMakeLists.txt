# Analysis: the theoretical model, FP/FN over time, across-run aggregates and
# the gnuplot figures. Depends on the scenario/config types, the DCA's types and
# the antigen encoding of robot_io (not the controller, which pulls OpenCV).
file(GLOB DCABOT_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_analysis ${DCABOT_ANALYSIS_SOURCES})
add_library(dcabot::analysis ALIAS dcabot_analysis)
target_include_directories(dcabot_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_analysis PUBLIC dcabot::config dcabot::dca dcabot::common
                                             dcabot::robot_io
                                      PRIVATE Boost::headers)
dcabot_set_warnings(dcabot_analysis)
