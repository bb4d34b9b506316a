# Google Benchmark targets (speed is measured here, never asserted in tests).
add_executable(dcabot_sim_bench sim_bench.cpp)
target_link_libraries(dcabot_sim_bench PRIVATE dcabot_sim benchmark::benchmark)
dcabot_set_warnings(dcabot_sim_bench)
