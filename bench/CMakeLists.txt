# Google Benchmark targets (speed is measured here, never asserted in tests).
add_executable(dcabot_sim_bench sim_bench.cpp controller_bench.cpp)
target_link_libraries(dcabot_sim_bench PRIVATE dcabot_sim dcabot_robot dcabot_config
                                               opencv_core benchmark::benchmark)
# controller_bench.cpp reads the shipped experiments.yaml and training image.
target_compile_definitions(dcabot_sim_bench PRIVATE DCABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcabot_set_warnings(dcabot_sim_bench)

# What writing a run's files costs (the recorder is private to dcabot_experiment).
add_executable(dcabot_recorder_bench recorder_bench.cpp)
target_link_libraries(dcabot_recorder_bench PRIVATE dcabot_experiment dcabot_robot benchmark::benchmark)
target_include_directories(dcabot_recorder_bench PRIVATE ${PROJECT_SOURCE_DIR}/experiment/src)
dcabot_set_warnings(dcabot_recorder_bench)

# Loading, writing and hashing a configuration.
add_executable(dcabot_config_bench config_bench.cpp)
target_link_libraries(dcabot_config_bench PRIVATE dcabot_config benchmark::benchmark)
target_compile_definitions(dcabot_config_bench PRIVATE DCABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcabot_set_warnings(dcabot_config_bench)

# Classifying a recorded run per classifier kind, and training the MLP.
add_executable(dcabot_classify_bench classify_bench.cpp)
target_link_libraries(dcabot_classify_bench PRIVATE dcabot_experiment dcabot_render benchmark::benchmark)
target_compile_definitions(dcabot_classify_bench PRIVATE DCABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcabot_set_warnings(dcabot_classify_bench)

# A run with and without MCL (robot.localisation.method), in one invocation.
add_executable(dcabot_localisation_bench localisation_bench.cpp)
target_link_libraries(dcabot_localisation_bench PRIVATE dcabot_experiment dcabot_robot dcabot_render
                                                       benchmark::benchmark)
target_compile_definitions(dcabot_localisation_bench PRIVATE DCABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dcabot_set_warnings(dcabot_localisation_bench)

# The README's comparison of dead reckoning, MCL and the true pose (bench/localisation_compare.sh).
add_executable(dcabot_localisation_compare localisation_compare.cpp)
target_link_libraries(dcabot_localisation_compare PRIVATE dcabot_analysis fmt::fmt)
dcabot_set_warnings(dcabot_localisation_compare)
