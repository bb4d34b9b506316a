# End-to-end tests: shell scripts that drive the built dcabot binary.
if(TARGET dcabot)
  # The p3dx device against `dcabot serve`, about 25 s of wall time (real-time
  # run); serial, since a loaded machine would disturb its real-time pacing.
  add_test(NAME p3dx_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/p3dx_e2e.sh $<TARGET_FILE:dcabot>)
  set_tests_properties(p3dx_e2e PROPERTIES LABELS e2e TIMEOUT 120 RUN_SERIAL TRUE)
endif()
