#pragma once
// The functions the media plugin exports (C names, C++ types: the plugin is
// built with the same compiler and standard library as dcabot itself).
#include "dcabot/media/media.hpp"

extern "C" {
using DcabotReadImage = bool (*)(const char* path, cv::Mat& out);
using DcabotEncodeImage = bool (*)(const char* extension, const cv::Mat& image,
                                   const std::vector<int>& params, std::vector<std::uint8_t>& out);
using DcabotDecodeImage = bool (*)(const std::vector<std::uint8_t>& bytes, cv::Mat& out);
using DcabotOpenSource = dcabot::media::FrameSource* (*)(const char* source, bool ffmpeg);
using DcabotOpenFfv1Sink = dcabot::media::FrameSink* (*)(const char* file, double fps, int width_px,
                                                         int height_px);
using DcabotOpenMp4Sink = dcabot::media::FrameSink* (*)(const char* file, double fps, int width_px,
                                                        int height_px);
}
