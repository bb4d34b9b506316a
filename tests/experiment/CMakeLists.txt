dcabot_add_test(dcabot_experiment_tests
  SOURCES run_test.cpp sweep_test.cpp vision_render_test.cpp calibrate_test.cpp recorder_test.cpp
  LIBS dcabot::experiment dcabot_sim dcabot_robot dcabot_render)
target_sources(dcabot_experiment_tests PRIVATE replay_test.cpp plan_test.cpp process_pool_test.cpp
                                               train_test.cpp compare_test.cpp study_results_test.cpp
                                               run_coverage_test.cpp run_identity_test.cpp
                                               own_files_test.cpp design_test.cpp)
target_include_directories(dcabot_experiment_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiment/src)
# vision_render_test measures the rendered cylinder with OpenCV (robot's headers do not include it).
target_link_libraries(dcabot_experiment_tests PRIVATE opencv_core opencv_imgproc)
# The localisation runs (two of 600 s) in their own binary, so they run beside the others.
dcabot_add_test(dcabot_localisation_tests
  SOURCES localisation_test.cpp localisation_log_test.cpp
  LIBS dcabot::experiment dcabot_sim dcabot_robot)
target_include_directories(dcabot_localisation_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiment/src)
# Behaviour aria_wander closing the loop with the simulated robot and its firmware (600 s, no camera).
dcabot_add_test(dcabot_aria_wander_tests SOURCES aria_wander_loop_test.cpp
                LIBS dcabot_sim dcabot_robot dcabot::config)
