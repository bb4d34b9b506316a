# Slurm job arrays for the sweep: sbatch script text (pure) and a thin sbatch
# submit layer (posix_spawn). Depends only on the typed configuration.
add_library(dcabot_cluster src/sbatch.cpp src/submit.cpp)
add_library(dcabot::cluster ALIAS dcabot_cluster)
target_include_directories(dcabot_cluster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_cluster PUBLIC dcabot::config PRIVATE fmt::fmt)
dcabot_set_warnings(dcabot_cluster)
