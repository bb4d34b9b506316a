include(GoogleTest)
# dcabot_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2): one GoogleTest
# executable whose tests ctest discovers; run from the source tree so tests
# can read shipped files (scenarios/, dca/examples/). Its tests carry the
# labels `unit` and the module's, its folder's name (`ctest -L record`).
function(dcabot_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  # tests/support/process_defaults.cpp: main's process-wide settings (fork-safe rendering).
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/process_defaults.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
                                        opencv_core)
  target_compile_definitions(${name} PRIVATE DCABOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dcabot_set_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit)
  # The module's label too, set by a script ctest reads after the discovered
  # tests (a list given in PROPERTIES above would be split into two properties).
  get_filename_component(module ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  string(CONFIGURE [=[foreach(test IN LISTS @name@_TESTS)
  set_tests_properties("${test}" PROPERTIES LABELS "unit;@module@")
endforeach()
]=] labels @ONLY)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake "${labels}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()
