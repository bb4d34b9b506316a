# Images and video (media.hpp). The library itself links only opencv_core and
# libpng; OpenCV's imgcodecs and videoio, with the ~240 shared libraries they
# pull in, are in a plugin loaded the first time they are needed.
find_package(PNG REQUIRED)

add_library(dcabot_media_plugin MODULE plugin/plugin.cpp)
target_include_directories(dcabot_media_plugin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                       ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_media_plugin PRIVATE opencv_core opencv_imgcodecs opencv_videoio)
set_target_properties(dcabot_media_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden)
dcabot_set_warnings(dcabot_media_plugin)

add_library(dcabot_media src/media.cpp src/png_read.cpp)
add_library(dcabot::media ALIAS dcabot_media)
target_include_directories(dcabot_media PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_media PUBLIC opencv_core PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
target_compile_definitions(dcabot_media
                           PRIVATE DCABOT_MEDIA_PLUGIN="$<TARGET_FILE:dcabot_media_plugin>")
add_dependencies(dcabot_media dcabot_media_plugin)
dcabot_set_warnings(dcabot_media)
