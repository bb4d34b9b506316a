cmake_minimum_required(VERSION 3.25)
project(dcabot VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(DCABOT_WERROR "Treat warnings as errors" OFF)
option(DCABOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DCABOT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DCABOT_BUILD_BENCH "Build the Google Benchmark targets" ON)
# Each library's sources compiled in unity batches (CMAKE_UNITY_BUILD): the
# headers are parsed once per batch, not once per file (README, How it is built).
option(DCABOT_UNITY "Compile the libraries in unity batches" OFF)
# `dcabot export --rosbag` when ROS 1's bag library is found (OFF: without it even then).
option(DCABOT_ROSBAG "Build the ROS 1 bag export when its packages are found" ON)

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Testing.cmake)

# One library per folder; the arrows point one way (the README draws the graph,
# and the module_graph test fails on an include outside a module's dependencies).
set(DCABOT_MODULES common media dca classify config robot/motion robot/io robot robot/devices/p3dx render sim draw serve
                   analysis experiment/stream experiment/record experiment/patrol experiment/run experiment/replay
                   experiment/pool experiment/study experiment/tools experiment/bag cluster cli)
# tests/<name>/ folders for modules whose folder name differs, and end-to-end tests
set(DCABOT_TEST_FOLDERS p3dx e2e hostile)
# Developers may build a subset while other folders are mid-change.
set(DCABOT_ONLY "" CACHE STRING "Build only these modules (;-list, empty: all)")
if(DCABOT_ONLY)
  set(DCABOT_MODULES ${DCABOT_ONLY})
endif()
foreach(module IN LISTS DCABOT_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

include(cmake/ModuleGraph.cmake)
dcabot_check_module_links()
if(DCABOT_UNITY)
  include(cmake/Unity.cmake)
endif()

if(DCABOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DCABOT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
