# The sweep and studies: the design, the plan of runs, the sweep, merge, the results, their
# comparisons and the report.
file(GLOB DCABOT_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_study ${DCABOT_STUDY_SOURCES})
add_library(dcabot::study ALIAS dcabot_study)
target_include_directories(dcabot_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_study PUBLIC dcabot::run dcabot::config
                                 PRIVATE dcabot::replay dcabot::tools dcabot::pool dcabot::record dcabot::stream dcabot::analysis fmt::fmt)
target_compile_definitions(dcabot_study PRIVATE DCABOT_VERSION="${PROJECT_VERSION}")
dcabot_set_warnings(dcabot_study)
