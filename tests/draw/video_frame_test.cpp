// The layout of a video frame (draw/video_frame.hpp), against hand-computed pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dcabot/analysis/outcome_colours.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/draw/video_frame.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::draw {
namespace {

config::Config shipped() {
  config::Config c;
  c.scenario = config::load_scenario(std::string(DCABOT_SOURCE_DIR) + "/scenarios/oates2007.yaml");
  return c;
}

cv::Vec3b pixel(const cv::Mat& img, double x, double y) {
  return img.at<cv::Vec3b>(int(std::lround(y)), int(std::lround(x)));
}

cv::Vec3b bgr_of(long rgb) {
  return {std::uint8_t(rgb & 0xff), std::uint8_t((rgb >> 8) & 0xff),
          std::uint8_t((rgb >> 16) & 0xff)};
}

// 1280 x 720: the top view is the left 720 x 720 square; the 3.0 m pen with
// 0.1 m about it spans 3.2 m in 720 - 2 x 24 px, so 210 px per metre, and pen
// (x, y) is at pixel (24 + (x + 0.1) x 210, 24 + (3.1 - y) x 210).
TEST(VideoFrame, TopViewMapsThePenByHand) {
  const config::Config c = shipped();
  const analysis::TheoreticalModel theory;
  const VideoCanvas canvas(c, theory, 1280, 720);
  EXPECT_EQ(canvas.layout().top_view, cv::Rect(0, 0, 720, 720));
  const cv::Point2d p = canvas.top_view_px(0.75, 1.05);
  EXPECT_NEAR(p.x, 24 + 0.85 * 210, 1e-9);
  EXPECT_NEAR(p.y, 24 + 2.05 * 210, 1e-9);
  EXPECT_GE(canvas.layout().camera.x, 720);
  EXPECT_LE(canvas.layout().chart.br().x, 1280);
  EXPECT_LE(canvas.layout().chart.br().y, 720);
}

// Square (2, 3) segment 0 (0..30 deg) is anomalous in theory; the MCAV of two
// mature presentations is 1 > 0.6, so it is a TP. Square (7, 7) segment 6
// (180..210 deg) is normal and never presented. The sector of square (2, 3)
// has its centre at (0.75, 1.05) m and a radius of 0.46 x 0.3 = 0.138 m: the
// point half-way out at 15 deg, (0.75 + 0.069 cos 15, 1.05 + 0.069 sin 15),
// is at pixel (24 + 0.91665 x 210, 24 + 2.03214 x 210) = (216.5, 450.7).
TEST(VideoFrame, AKnownTpSquareHasTheTpColourAtItsPixel) {
  const config::Config c = shipped();
  analysis::TheoreticalModel theory;
  const auto tp_id = robot::encode_antigen({2, 3, 0});
  const auto unseen_id = robot::encode_antigen({7, 7, 6});
  theory.entries.push_back({tp_id, 2, 3, 0, 0.9, 1, 100});
  theory.entries.push_back({unseen_id, 7, 7, 6, 0.0, 0, 100});
  dca::McavTable mcav;
  mcav.add(tp_id, 1);
  mcav.add(tp_id, 1);
  VideoCanvas canvas(c, theory, 1280, 720);
  FrameState s;
  s.t_s = 1;
  s.true_pose = s.dead_reckoned = {0.5, 2.6, 90};  // the body clear of both points
  s.mcav = &mcav;
  const cv::Mat& frame = canvas.draw(s);
  EXPECT_EQ(pixel(frame, 216.5, 450.7), bgr_of(analysis::kTpColour));
  // Square (7, 7) spans 2.1..2.4 m: centre (2.25, 2.25), the point half-way out at 195 deg.
  const double x = 2.25 + 0.069 * std::cos(195 * std::numbers::pi / 180),
               y = 2.25 + 0.069 * std::sin(195 * std::numbers::pi / 180);
  EXPECT_EQ(pixel(frame, 24 + (x + 0.1) * 210, 24 + (3.1 - y) * 210),
            bgr_of(analysis::kUnseenColour));
  // The same square once presented semi-mature only: MCAV 0, a TN.
  mcav.add(unseen_id, 0);
  const cv::Mat& again = canvas.draw(s);
  EXPECT_EQ(pixel(again, 24 + (x + 0.1) * 210, 24 + (3.1 - y) * 210), bgr_of(analysis::kTnColour));
}

// A changing world: the frame's epoch model decides the class (the square of
// the test above, normal in the canvas's model, anomalous in the epoch's: FP
// becomes TP), and the frame's scenario decides what is drawn (a cylinder
// that has appeared at (2.25, 2.25) covers the square (7, 7) point above).
TEST(VideoFrame, AFramesEpochModelAndScenarioOverrideTheRunsFirst) {
  config::Config c = shipped();
  analysis::TheoreticalModel theory;
  const auto id = robot::encode_antigen({2, 3, 0});
  theory.entries.push_back({id, 2, 3, 0, 0.1, 0, 100});
  analysis::TheoreticalModel epoch = theory;
  epoch.entries[0].mcav = 0.9;
  epoch.entries[0].anomalous = 1;
  dca::McavTable mcav;
  mcav.add(id, 1);
  VideoCanvas canvas(c, theory, 1280, 720);
  FrameState s;
  s.true_pose = s.dead_reckoned = {0.5, 2.6, 90};
  s.mcav = &mcav;
  EXPECT_EQ(pixel(canvas.draw(s), 216.5, 450.7), bgr_of(analysis::kFpColour));
  s.theory = &epoch;
  EXPECT_EQ(pixel(canvas.draw(s), 216.5, 450.7), bgr_of(analysis::kTpColour));
  config::ScenarioSpec now = c.scenario;
  config::CylinderSpec intruder = now.cylinders[0];
  intruder.x_m = intruder.y_m = 2.25;
  intruder.colour = {0, 0, 1};  // pure blue, drawn as BGR (255, 0, 0)
  now.cylinders.push_back(intruder);
  const cv::Point2d centre(24 + 2.35 * 210, 24 + 0.85 * 210);
  EXPECT_NE(pixel(canvas.draw(s), centre.x, centre.y), cv::Vec3b(255, 0, 0));
  s.scenario = &now;
  EXPECT_EQ(pixel(canvas.draw(s), centre.x, centre.y), cv::Vec3b(255, 0, 0));
}

// Without a camera image the camera panel says so (grey), and the frame has its size.
TEST(VideoFrame, FrameHasItsSizeWithoutACamera) {
  const config::Config c = shipped();
  const analysis::TheoreticalModel theory;
  VideoCanvas canvas(c, theory, 640, 360);
  const cv::Mat& frame = canvas.draw(FrameState{});
  EXPECT_EQ(frame.cols, 640);
  EXPECT_EQ(frame.rows, 360);
  const cv::Rect cam = canvas.layout().camera;
  EXPECT_EQ(pixel(frame, cam.x + 2, cam.y + 2), cv::Vec3b(120, 120, 120));
}

}  // namespace
}  // namespace dcabot::draw
