# The allowed module graph, in one place. Each entry: NAME|FOLDER|MODULES|EXTERNAL
#   MODULES  the dcabot modules NAME may include (dcabot/<module>/...) and link;
#   EXTERNAL the third-party include families it may use (see check_module_graph.cmake).
# Used three ways: CMake refuses a dcabot target link outside MODULES (at configure
# time); the module_graph test refuses an #include outside MODULES or EXTERNAL; and
# that test also checks that the README's graph is the one drawn from this table
# (`cmake -DMODE=mermaid -P cmake/check_module_graph.cmake` prints it).
set(DCABOT_MODULE_GRAPH
  "common|common||"
  "media|media|common|opencv,opencv_io,png"
  "dca|dca|common|"
  "classify|classify|common,config,dca|fuzzylite,opencv,yaml-cpp"
  "config|config|common,dca|yaml-cpp,fmt"
  "motion|robot/motion|common|"
  "robot_io|robot/io|common,config|"
  "robot|robot|classify,common,config,dca,media,robot_io|opencv"
  "p3dx|robot/devices/p3dx|common,config,media,motion,robot_io|opencv"
  "render|render|common,media|gl,opencv"
  "sim|sim|common,config,motion,render,robot_io|bullet,eigen"
  "draw|draw|analysis,common,config,dca,media,robot,robot_io,sim,stream|opencv"
  "serve|serve|common,config,media,motion,p3dx,robot_io,sim|opencv"
  "analysis|analysis|common,config,dca,robot_io|boost,fmt"
  "stream|experiment/stream|common,config,dca,media,robot,robot_io|fmt,opencv"
  "record|experiment/record|analysis,common,config,dca,robot,robot_io,stream|fmt"
  "patrol|experiment/patrol|common,config,dca|"
  "run|experiment/run|analysis,classify,common,config,dca,media,p3dx,patrol,record,robot,robot_io,sim,stream|fmt,opencv"
  "replay|experiment/replay|analysis,classify,common,config,dca,record,robot,robot_io,run,stream,tools|fmt,opencv"
  "pool|experiment/pool|common|fmt"
  "study|experiment/study|analysis,common,config,dca,pool,record,replay,run,stream,tools|fmt"
  "tools|experiment/tools|analysis,classify,common,config,dca,pool,record,robot,robot_io,run,stream|fmt"
  "cluster|cluster|common,config|fmt"
  "bag|experiment/bag|analysis,common,config,dca,media,robot_io,stream|opencv,ros1"
  "cli|cli|analysis,bag,cluster,common,config,dca,draw,p3dx,record,replay,robot,robot_io,run,serve,sim,study,tools|cli11,fmt,opencv"
)

# External families a module keeps private, NAME|FAMILIES: they may appear in its
# src/ but not in its include/ folder (the module_graph test), so its users
# compile without them (tests/robot/opencv_private_test.cpp checks the headers
# they include in turn).
set(DCABOT_PRIVATE_EXTERNAL
  "robot|opencv"
)

# dcabot_check_module_links(): every dcabot_* library a module's target links
# must be one of its allowed MODULES.
function(dcabot_check_module_links)
  foreach(entry IN LISTS DCABOT_MODULE_GRAPH)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 2 allowed)
    string(REPLACE "," ";" allowed "${allowed}")
    set(target dcabot_${name})
    if(name STREQUAL "cli")
      set(target dcabot)
    endif()
    if(NOT TARGET ${target})
      continue()
    endif()
    get_target_property(links ${target} LINK_LIBRARIES)
    get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
    foreach(lib IN LISTS links interface)
      if(lib MATCHES "^dcabot(_|::)(.+)$")
        set(dep ${CMAKE_MATCH_2})
        if(NOT dep IN_LIST allowed)
          message(FATAL_ERROR "module graph: ${target} links ${lib}, but ${name} may only depend "
                              "on [${allowed}] (cmake/ModuleGraph.cmake)")
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()
