# The hostile-input corpus (issue 12): one ctest per file in cases/, each run
# against the built dcabot by run_case.sh (exit status, message, < 5 s, < 500 MB).
if(TARGET dcabot)
  file(GLOB hostile_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*)
  foreach(case IN LISTS hostile_cases)
    get_filename_component(name ${case} NAME)
    add_test(NAME hostile.${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:dcabot> ${case})
    set_tests_properties(hostile.${name} PROPERTIES LABELS hostile TIMEOUT 60)
  endforeach()
endif()
# Issue 24 (classes 1, 2, 10) end to end: labels with every printable character
# and backquoted commands through truth, a study's sweep and plot; the user's
# files, links, the folder lock and the errors that name their key (about 20 s).
if(TARGET dcabot)
  add_test(NAME hostile.labels_and_files
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/labels_and_files.sh $<TARGET_FILE:dcabot>)
  set_tests_properties(hostile.labels_and_files PROPERTIES LABELS hostile TIMEOUT 120)
endif()
