# DCABOT_UNITY: every dcabot library compiles in unity batches. Not the tests
# (their helpers share names file to file) and not cli (its registrars do, and
# CLI11 is precompiled there). A source whose file-local names clash with a
# neighbour's in its batch, or shadow a function its neighbours call, compiles
# alone: a shadowing helper changed trajectory.csv's last digits until
# behaviours.cpp compiled alone. Hold a unity build to the sweep's bytes.
foreach(entry IN LISTS DCABOT_MODULE_GRAPH)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  if(TARGET dcabot_${name} AND NOT name STREQUAL "cli")
    get_target_property(type dcabot_${name} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      set_target_properties(dcabot_${name} PROPERTIES UNITY_BUILD ON)
    endif()
  endif()
endforeach()
set(dcabot_unity_alone
  "dca|dca/src/dca.cpp"                             # -Wsubobject-linkage once #included
  "robot|robot/src/mcl.cpp"                         # kPi, as behaviours.cpp
  "robot|robot/src/behaviours.cpp"                  # its deg_to_rad/rad_to_deg shadow units.hpp's
  "p3dx|robot/devices/p3dx/src/arcos_server.cpp"    # seconds(), as arcos_client.cpp
  "analysis|analysis/src/plot_stats.cpp"            # field(), as aggregate.cpp
  "stream|experiment/stream/src/stream_sensors.cpp" # kMagic, as cycle_stream.cpp
)
foreach(entry IN LISTS dcabot_unity_alone)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  if(TARGET dcabot_${name} AND EXISTS ${PROJECT_SOURCE_DIR}/${file})
    set_source_files_properties(${PROJECT_SOURCE_DIR}/${file} TARGET_DIRECTORY dcabot_${name}
                                PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endforeach()
