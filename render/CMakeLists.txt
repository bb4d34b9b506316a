# The renderer: a Scene drawn offscreen by OSMesa (llvmpipe). No OpenCV here;
# only the training-image tool links it (and media, to write the PNG).
file(GLOB DCABOT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_render ${DCABOT_RENDER_SOURCES})
add_library(dcabot::render ALIAS dcabot_render)
target_include_directories(dcabot_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dcabot_render PUBLIC dcabot::common PRIVATE PkgConfig::OSMESA Threads::Threads)
dcabot_set_warnings(dcabot_render)

# Renders the pink cylinder close up and writes a crop of its surface as the
# vision's training image (scenarios/pink_training.png).
add_executable(dcabot_make_training_image tools/make_training_image.cpp)
target_link_libraries(dcabot_make_training_image PRIVATE dcabot_render dcabot_media opencv_core
                                                         opencv_imgproc)
dcabot_set_warnings(dcabot_make_training_image)
