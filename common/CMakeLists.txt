# Header-only helpers shared by every module; standard library only.
add_library(dcabot_common INTERFACE)
add_library(dcabot::common ALIAS dcabot_common)
target_include_directories(dcabot_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(dcabot_common INTERFACE cxx_std_20)
