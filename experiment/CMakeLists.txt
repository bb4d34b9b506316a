# Running one run and a sweep: the library the CLI and the tests call.
file(GLOB DCABOT_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_experiment ${DCABOT_EXPERIMENT_SOURCES})
add_library(dcabot::experiment ALIAS dcabot_experiment)
target_include_directories(dcabot_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_experiment
  PUBLIC dcabot::config dcabot::analysis dcabot::classify dcabot_robot
  PRIVATE dcabot_sim dcabot_render dcabot_p3dx dcabot_media fmt::fmt Threads::Threads opencv_core
          opencv_imgproc)
target_compile_definitions(dcabot_experiment PRIVATE DCABOT_VERSION="${PROJECT_VERSION}")
dcabot_set_warnings(dcabot_experiment)
