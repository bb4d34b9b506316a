# tests/<module>/ mirrors each module; each folder adds its own executable.
foreach(module IN LISTS DCABOT_MODULES ITEMS p3dx e2e)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
