dcabot_add_test(dcabot_render_tests
  SOURCES project_test.cpp silhouette_test.cpp renderer_test.cpp
  LIBS dcabot_render opencv_core opencv_imgproc Threads::Threads)
