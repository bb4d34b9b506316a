# Classifiers of the robot's antigen behind one interface: the DCA and dDCA
# (dca/), a threshold baseline, a Mamdani fuzzy system (fuzzylite) and a
# multilayer perceptron (OpenCV's ml module).
file(GLOB DCABOT_CLASSIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dcabot_classify ${DCABOT_CLASSIFY_SOURCES})
add_library(dcabot::classify ALIAS dcabot_classify)
target_include_directories(dcabot_classify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcabot_classify PUBLIC dcabot::dca dcabot::config dcabot::common
                                      PRIVATE PkgConfig::FUZZYLITE opencv_core opencv_ml yaml-cpp)
target_include_directories(dcabot_classify SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
dcabot_set_warnings(dcabot_classify)
