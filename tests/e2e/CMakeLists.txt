# End-to-end tests: shell scripts that drive the built dcabot binary, serial,
# since a loaded machine would disturb their real-time pacing.
if(TARGET dcabot)
  # The p3dx device against `dcabot serve --model p3dx`, about 25 s of wall
  # time (a real-time run): motion, sensors, units, replay.
  add_test(NAME p3dx_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/p3dx_e2e.sh $<TARGET_FILE:dcabot>)
  set_tests_properties(p3dx_e2e PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
  # MCL on the p3dx path: the estimate beside the SIP pose, and localised again
  # offline from sensors.bin; about 15 s.
  add_test(NAME p3dx_mcl_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/p3dx_mcl_e2e.sh
                                     $<TARGET_FILE:dcabot>)
  set_tests_properties(p3dx_mcl_e2e PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
  # How a p3dx run ends: sync timeout, 20 stop sequences, SIGTERM, silent laser;
  # about 60 s.
  add_test(NAME p3dx_stop_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/p3dx_stop_e2e.sh
                                      $<TARGET_FILE:dcabot>)
  set_tests_properties(p3dx_stop_e2e PROPERTIES LABELS e2e TIMEOUT 180 RUN_SERIAL TRUE)
  # `dcabot serve --robots 2`: refused overlapping ports, a port and a camera
  # per robot, a p3dx run driving robot 1 alone, a fleet of two device: p3dx
  # robots driving both; about 20 s.
  add_test(NAME serve_fleet_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_fleet_e2e.sh
                                        $<TARGET_FILE:dcabot>)
  set_tests_properties(serve_fleet_e2e PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
  # A fleet of two device: p3dx robots, one lost (a silent laser): it is stopped,
  # the other goes on to the end, the run is not marked complete; about 10 s.
  add_test(NAME fleet_lost_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fleet_lost_e2e.sh
                                       $<TARGET_FILE:dcabot>)
  set_tests_properties(fleet_lost_e2e PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
  # A sim run stopped by SIGTERM (and one killed by SIGKILL) keeps its recording;
  # `dcabot replay --partial` reads it and refuses a damaged block by its offset
  # (simulated time: no pacing to disturb, so not serial).
  add_test(NAME partial_run_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/partial_run_e2e.sh
                                        $<TARGET_FILE:dcabot>)
  set_tests_properties(partial_run_e2e PROPERTIES LABELS e2e TIMEOUT 300)
  # The command line's conventions: --help in 80 columns, defaults that agree
  # between the reference, --help and config.yaml, old spellings kept; about 10 s.
  add_test(NAME cli_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_e2e.sh $<TARGET_FILE:dcabot>)
  set_tests_properties(cli_e2e PROPERTIES LABELS e2e TIMEOUT 120)
  # Settings that were accepted and ignored now take effect: sense --config's
  # sensors.noise, run's dca.migration.median without --median, a file's study
  # left out of a run's config.yaml; about 5 s.
  add_test(NAME settings_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/settings_e2e.sh
                                     $<TARGET_FILE:dcabot>)
  set_tests_properties(settings_e2e PROPERTIES LABELS e2e TIMEOUT 120)
  # `dcabot video`: refusals by name (exit 2), a 5 s run drawn with every
  # re-rendered frame checked, stills; about 10 s.
  add_test(NAME video_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video_e2e.sh $<TARGET_FILE:dcabot>)
  set_tests_properties(video_e2e PROPERTIES LABELS e2e TIMEOUT 120)
endif()
# `dcabot export --rosbag` read by ROS's own Python reader (python3-rosbag): `rosbag info`
# and every message of a 5 s run's bag; about 5 s. Skipped without ROS 1 (exit 77).
if(TARGET dcabot)
  add_test(NAME rosbag_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rosbag_e2e.sh $<TARGET_FILE:dcabot>)
  set_tests_properties(rosbag_e2e PROPERTIES LABELS e2e TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
