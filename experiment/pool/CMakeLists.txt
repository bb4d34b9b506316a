# Worker processes for runs (llvmpipe renders one frame at a time per process) and their
# progress lines.
file(GLOB DCABOT_POOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_pool ${DCABOT_POOL_SOURCES})
add_library(dcabot::pool ALIAS dcabot_pool)
target_include_directories(dcabot_pool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_pool PUBLIC dcabot::common
                                 PRIVATE fmt::fmt Threads::Threads)
dcabot_set_warnings(dcabot_pool)
