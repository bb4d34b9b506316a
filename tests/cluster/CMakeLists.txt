dcabot_add_test(dcabot_cluster_tests
  SOURCES sbatch_test.cpp submit_test.cpp
  LIBS dcabot::cluster)

# The end-to-end test on a real throwaway Slurm (tests/slurm/e2e.sh): needs
# root, installs slurm-wlm and munge if missing, so it is opt-in.
option(DCABOT_TEST_SLURM "Add the end-to-end Slurm test (root; installs slurm-wlm)" OFF)
if(DCABOT_TEST_SLURM AND TARGET dcabot)
  add_test(NAME slurm_e2e
           COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/e2e.sh $<TARGET_FILE:dcabot>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_e2e PROPERTIES LABELS slurm TIMEOUT 400 SKIP_RETURN_CODE 77
                                            RUN_SERIAL TRUE)
endif()
