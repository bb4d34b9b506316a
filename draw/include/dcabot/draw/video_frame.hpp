#pragma once
// One frame of `dcabot video`, side by side: the top view of the pen (true,
// dead-reckoned and estimated poses, the trails, every antigen segment in its
// class against the theoretical class), the camera image with the largest
// pink region outlined, and a strip chart (PAMP, danger, safe, the behaviour
// in control, the FP and FN rates so far).
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "dcabot/analysis/theory.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::draw {

/// One control cycle as the strip chart and the trails draw it.
struct ChartSample {
  double t_s{0};
  cv::Point2d true_m, dead_reckoned_m;  ///< positions in the pen, m
  double pamp{0}, danger{0}, safe{0};   ///< 0..100
  int behaviour{0};                     ///< robot::BehaviourId
  std::optional<double> fp_rate;        ///< so far; none while undefined
  std::optional<double> fn_rate;
};

/// What one frame shows. The canvas only reads it.
struct FrameState {
  double t_s{0};
  config::Pose2 true_pose{};
  config::Pose2 dead_reckoned{};
  std::optional<config::Pose2> estimate;      ///< the localiser's, when not dead reckoning
  bool ground_truth{true};                    ///< false: true_pose repeats the dead-reckoned one
  const dca::McavTable* mcav{nullptr};        ///< every presentation up to t_s
  const robot::CameraImage* camera{nullptr};  ///< null or empty: no image
  const cv::Mat* region{nullptr};          ///< CV_8U mask of the largest pink region (camera size)
  double area_px{0};                       ///< the re-render's, as vision measured it
  std::optional<double> recorded_area_px;  ///< the run's, when this image is checked against it
  /// The last chart_window_s of cycles, oldest first: the strip chart and the trails.
  const std::deque<ChartSample>* chart{nullptr};
  double chart_window_s{60};
  /// A changing world (scenario events): the model of the truth epoch of t_s
  /// and the scenario as it stands at t_s; null: the canvas's model and the
  /// configuration's scenario.
  const analysis::TheoreticalModel* theory{nullptr};
  const config::ScenarioSpec* scenario{nullptr};
};

/// Where the panels are in a frame of width x height pixels.
struct FrameLayout {
  cv::Rect top_view, camera, chart;
};
FrameLayout frame_layout(int width_px, int height_px, int camera_width_px, int camera_height_px);

/// Draws frames of one run: the fixed parts (pen, obstacles, sector shapes)
/// are computed once.
class VideoCanvas {
 public:
  /// `theory` must outlive the canvas; its entries' `anomalous` are the classes.
  VideoCanvas(const config::Config& config, const analysis::TheoreticalModel& theory, int width_px,
              int height_px);
  /// The frame (BGR, width x height); the canvas's buffer, valid until the next call.
  const cv::Mat& draw(const FrameState& state);
  /// The frame pixel of pen point (x_m, y_m) in the top view (sub-pixel).
  cv::Point2d top_view_px(double x_m, double y_m) const;
  const FrameLayout& layout() const { return layout_; }

 private:
  void draw_top_view(const FrameState& s);
  void draw_camera(const FrameState& s);
  void draw_chart(const FrameState& s);

  const config::Config* config_;
  const analysis::TheoreticalModel* theory_;
  FrameLayout layout_;
  double min_x_m_, max_y_m_, px_per_m_;
  cv::Mat background_;                           ///< the top view without the run
  std::vector<std::vector<cv::Point>> sectors_;  ///< per theory entry, frame pixels
  cv::Mat frame_;
};

}  // namespace dcabot::draw
