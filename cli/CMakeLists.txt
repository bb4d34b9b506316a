# The dcabot executable: main.cpp plus one cmd_*.cpp per subcommand, each
# registering itself (see command.hpp). Commands only parse and call libraries.
file(GLOB DCABOT_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(dcabot main.cpp process.cpp ${DCABOT_CLI_COMMANDS})
target_include_directories(dcabot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# opencv_core: main sets OpenCV's thread count (process.cpp), a process-wide setting.
target_link_libraries(dcabot PRIVATE CLI11::CLI11 fmt::fmt opencv_core)
foreach(lib dca config robot_io robot sim draw analysis record run replay study tools p3dx serve cluster
            bag)
  if(TARGET dcabot_${lib})
    target_link_libraries(dcabot PRIVATE dcabot_${lib})
  endif()
endforeach()
# `dcabot export --rosbag` only when experiment/bag was built (ROS 1 found).
if(TARGET dcabot_bag)
  target_compile_definitions(dcabot PRIVATE DCABOT_HAVE_ROSBAG)
endif()
dcabot_set_warnings(dcabot)
# CLI11 is header-only and slow to compile: every cmd_*.cpp includes it, so
# parse it once (this cut the target's compile time most in CI).
target_precompile_headers(dcabot PRIVATE <CLI/CLI.hpp> <fmt/format.h>)
