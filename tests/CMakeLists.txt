# tests/<module>/ mirrors each module; each folder adds its own executable.
set(test_folders ${DCABOT_MODULES})
if(NOT DCABOT_ONLY)
  list(APPEND test_folders ${DCABOT_TEST_FOLDERS})
endif()
foreach(folder IN LISTS test_folders)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# Every module's includes stay within cmake/ModuleGraph.cmake, and the README draws that graph.
add_test(NAME module_graph
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                 ${PROJECT_SOURCE_DIR}/cmake/check_module_graph.cmake)
set_tests_properties(module_graph PROPERTIES LABELS unit)
