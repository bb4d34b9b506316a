# Recording a run as it goes: the per-cycle files, the score as the presentations come
# (analysis::FpfnScorer), run.done's manifest and coverage.
file(GLOB DCABOT_RECORD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_record ${DCABOT_RECORD_SOURCES})
add_library(dcabot::record ALIAS dcabot_record)
target_include_directories(dcabot_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_record PUBLIC dcabot::stream dcabot::analysis dcabot::robot dcabot::config
                                 PRIVATE fmt::fmt)
dcabot_set_warnings(dcabot_record)
