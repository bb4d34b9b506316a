# Every dependency comes from a Debian 12 package (scripts/install-deps.sh).
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Boost.Math (header-only: distributions and quantiles for the analysis statistics).
find_package(Boost REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio ml)
# Debian's BulletConfig.cmake has a relative include path; pkg-config is exact.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
if(DCABOT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(DCABOT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Optional: ROS 1 bags (`dcabot export --rosbag`), from Debian 12's librosbag-storage-dev and
# the message packages (scripts/install-deps.sh --tests). Debian's rosbag_storage.pc and its
# CMake config both require pluginlib, which Debian 12 ships only as ROS 2's ament package
# (no .pc; its CMake config runs ament's Python), so rosbag is found by header and library
# name; the message packages' .pc files work. ROS 1's messages need C++17 (they use
# std::allocator<void>::rebind, gone in C++20): only experiment/bag's ros1_*.cpp include them.
pkg_check_modules(ROS1_MSGS QUIET IMPORTED_TARGET sensor_msgs nav_msgs geometry_msgs tf2_msgs
                  visualization_msgs std_msgs)
find_path(ROS1_ROSBAG_INCLUDE_DIR rosbag/bag.h)
# bag.h includes pluginlib/class_loader.hpp: ament's layout, include/<package>/<package>/.
foreach(header pluginlib/class_loader.hpp class_loader/class_loader.hpp
               rcpputils/shared_library.hpp rcutils/types.h ament_index_cpp/get_resource.hpp)
  string(REGEX REPLACE "/.*" "" pkg ${header})
  find_path(ROS1_${pkg}_INCLUDE_DIR ${header} PATH_SUFFIXES ${pkg})
endforeach()
find_library(ROS1_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_library(ROS1_CONSOLE_BRIDGE_LIBRARY console_bridge)
set(DCABOT_HAVE_ROSBAG OFF)
if(NOT DCABOT_ROSBAG)
  message(STATUS "ROS 1 bags: off (-DDCABOT_ROSBAG=OFF)")
elseif(ROS1_MSGS_FOUND AND ROS1_ROSBAG_INCLUDE_DIR AND ROS1_pluginlib_INCLUDE_DIR
   AND ROS1_class_loader_INCLUDE_DIR AND ROS1_rcpputils_INCLUDE_DIR AND ROS1_rcutils_INCLUDE_DIR
   AND ROS1_ament_index_cpp_INCLUDE_DIR AND ROS1_ROSBAG_STORAGE_LIBRARY
   AND ROS1_CONSOLE_BRIDGE_LIBRARY)
  set(DCABOT_HAVE_ROSBAG ON)
  add_library(ros1_bag INTERFACE IMPORTED)
  target_include_directories(ros1_bag SYSTEM INTERFACE ${ROS1_ROSBAG_INCLUDE_DIR}
    ${ROS1_pluginlib_INCLUDE_DIR} ${ROS1_class_loader_INCLUDE_DIR} ${ROS1_rcpputils_INCLUDE_DIR}
    ${ROS1_rcutils_INCLUDE_DIR} ${ROS1_ament_index_cpp_INCLUDE_DIR})
  target_link_libraries(ros1_bag INTERFACE ${ROS1_ROSBAG_STORAGE_LIBRARY}
                                           ${ROS1_CONSOLE_BRIDGE_LIBRARY} PkgConfig::ROS1_MSGS)
  message(STATUS "ROS 1 bags: found (dcabot export --rosbag)")
else()
  message(STATUS "ROS 1 bags: not found, `dcabot export --rosbag` says how to install them")
endif()
