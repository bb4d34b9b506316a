dcabot_add_test(dcabot_render_tests
  SOURCES project_test.cpp silhouette_test.cpp renderer_test.cpp mesh_test.cpp pixels_test.cpp
          floor_cull_test.cpp gl_draw_test.cpp
  LIBS dcabot_render opencv_core opencv_imgproc Threads::Threads)
# mesh, pixels, floor_cull and gl_draw tests test render/src internals.
target_include_directories(dcabot_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
