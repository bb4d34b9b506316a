// dcabot video: a run's cycles, classes and re-rendered camera images as frames.
#include "dcabot/draw/video.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <deque>
#include <stdexcept>

#include "dcabot/analysis/epochs.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/analysis/theory.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/config/timeline.hpp"
#include "dcabot/draw/video_frame.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/sim/camera.hpp"
#include "dcabot/stream/camera_jpeg.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::draw {
namespace fs = std::filesystem;
namespace {

constexpr double kTimeSlackS = 1e-9;

/// What a run folder gives a video.
struct RunInputs {
  config::Config config;
  experiment::CycleStream stream;
  std::vector<analysis::PresentationRecord> presentations;
  analysis::TheoreticalModel theory;
  analysis::TruthEpochs epochs;  ///< with scenario events: the run's truth epochs
  bool changing{false};          ///< the scenario has events
};

RunInputs load_run(const fs::path& run_dir) {
  if (!fs::is_directory(run_dir)) throw InputError(run_dir.string() + ": not a folder");
  for (const char* name : {"config.yaml", experiment::kStreamFile, "presentations.csv"})
    if (!fs::is_regular_file(run_dir / name))
      throw InputError(run_dir.string() + ": not a run folder (no " + name + ")");
  RunInputs in;
  in.config = config::load_config(run_dir / "config.yaml");
  in.stream = experiment::read_cycle_stream(run_dir / experiment::kStreamFile, true);
  if (in.stream.records.empty())
    throw InputError((run_dir / experiment::kStreamFile).string() + ": holds no cycle");
  return in;
}

/// The slow part of loading, after the options were checked.
void load_classes(const fs::path& run_dir, RunInputs& in) {
  in.presentations = analysis::read_presentations(run_dir / "presentations.csv");
  in.theory =
      analysis::compute_theory(in.config.scenario, in.config.robot.antigen, in.config.analysis);
  for (auto& e : in.theory.entries) e.anomalous = e.mcav > in.config.analysis.mcav_threshold;
  in.changing = !in.config.scenario.events.empty();
  if (in.changing)  // the epochs the run was scored against (RunModel's)
    in.epochs = analysis::compute_truth_epochs(in.config.scenario, in.config.robot.antigen,
                                               in.config.analysis, in.config.experiment.duration_s);
}

void check_options(const VideoOptions& o, double last_t_s) {
  const auto bad = [](const std::string& what) { throw InputError(what); };
  if (!(o.speed > 0 && o.speed <= 1000))
    bad("--speed " + format_double(o.speed) + ": expected 0 < X <= 1000");
  if (o.fps && !(*o.fps > 0 && *o.fps <= 240))
    bad("--fps " + format_double(*o.fps) + ": expected 0 < FPS <= 240");
  if (o.width_px % 2 != 0 || o.width_px < 640 || o.width_px > 3840 || o.height_px % 2 != 0 ||
      o.height_px < 360 || o.height_px > 2160)
    bad("--size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
        ": expected even WIDTHxHEIGHT within 640x360..3840x2160");
  if (o.png_every < 0) bad("--png-every " + std::to_string(o.png_every) + ": expected N >= 0");
  if (o.out.extension() != ".mp4") bad("--out " + o.out.string() + ": expected a NAME.mp4");
  const std::string last = " (the run's last cycle is at " + format_fixed(last_t_s, 3) + " s)";
  if (!(o.from_s >= 0 && o.from_s < last_t_s))
    bad("--from " + format_double(o.from_s) + ": expected 0 <= T < the run's end" + last);
  if (o.to_s && !(*o.to_s > o.from_s && *o.to_s <= last_t_s + kTimeSlackS))
    bad("--to " + format_double(*o.to_s) + ": expected --from < T <= the run's end" + last);
}

/// Whether the camera fired at the cycle of time t_s (so the cycle's area_px
/// is of an image taken at its recorded pose): the simulator samples it on
/// its own clock, k / rate_hz.
bool camera_fired(double t_s, double rate_hz) {
  const double k = t_s * rate_hz;
  return k >= 1 - 1e-6 && std::abs(k - std::round(k)) < 1e-6;
}

/// The largest 8-connected region of `mask`, as a mask of its own.
cv::Mat largest_region(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
      best = i;
  if (best == 0) return {};
  return labels == best;
}

/// The camera image of each frame: the recorded one (camera.avi) or one
/// rendered again in the run's scene, and vision's result on it.
class FrameCamera {
 public:
  FrameCamera(const fs::path& run_dir, const RunInputs& in) {
    const auto& h = in.stream.header;
    if (!h.sensors_hash.empty() && fs::is_regular_file(run_dir / "sensors.bin")) {
      recorded_.emplace(run_dir, h.sensors_hash);
      kind_ = VideoSummary::Camera::recorded;
    } else if (experiment::JpegFrames::present(run_dir)) {
      jpegs_.emplace(run_dir);
      kind_ = VideoSummary::Camera::jpeg;
    } else if (h.ground_truth && h.source == "sim") {
      rendered_.emplace(in.config.scenario, in.config.sensors.camera);
      kind_ = VideoSummary::Camera::rerendered;
      if (!in.config.scenario.events.empty()) changing_ = in.config.scenario;
    }
    rate_hz_ = in.config.sensors.camera.rate_hz;
    if (kind_ != VideoSummary::Camera::none) vision_.emplace(robot::Vision::from_config(in.config));
  }
  VideoSummary::Camera kind() const { return kind_; }
  /// Every cycle, in order (the recorded frames are read one per cycle).
  void cycle() {
    if (!recorded_) return;
    robot::SensorFrame frame = recorded_->read();
    if (frame.camera) image_ = std::move(*frame.camera);
  }
  /// The image of the cycle `r`; true when its area is the one r.area_px
  /// recorded (a recorded image always; a re-render when the camera fired at
  /// that cycle, so at its recorded pose).
  bool at(const experiment::StreamRecord& r) {
    if (rendered_ && changing_)  // the scene as the run's camera drew it at this time
      rendered_->set_scene(sim::scene_from_scenario(config::scenario_at(*changing_, r.t_s)));
    if (rendered_) image_ = rendered_->capture({r.true_x_m, r.true_y_m, r.true_heading_deg}, r.t_s);
    if (jpegs_) show_jpeg(r.t_s);
    area_px_ = image_.rgb.empty() ? 0.0 : vision_->analyse(image_).area_px;
    region_ = area_px_ > 0 ? largest_region(vision_->mask(image_)) : cv::Mat();
    if (recorded_) return !image_.rgb.empty();
    return rendered_ && camera_fired(r.t_s, rate_hz_);
  }
  const robot::CameraImage& image() const { return image_; }
  const cv::Mat& region() const { return region_; }
  double area_px() const { return area_px_; }

 private:
  /// The latest JPEG at or before t_s (none before the first), decoded once.
  void show_jpeg(double t_s) {
    const long i = jpegs_->at_or_before(t_s + kTimeSlackS);
    if (i == shown_) return;
    shown_ = i;
    image_ = {};
    if (i < 0) return;
    const cv::Mat bgr = media::decode_image(jpegs_->bytes(static_cast<std::size_t>(i)));
    if (bgr.empty())
      throw InputError(std::string(experiment::kJpegFile) + ": frame " + std::to_string(i) +
                       " (camera_frames.csv line " + std::to_string(i + 2) + ") is not a JPEG");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    image_.stamp_s = jpegs_->index()[static_cast<std::size_t>(i)].t_s;
    image_.width_px = rgb.cols;
    image_.height_px = rgb.rows;
    image_.rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  }

  VideoSummary::Camera kind_{VideoSummary::Camera::none};
  std::optional<experiment::JpegFrames> jpegs_;
  long shown_{-1};
  std::optional<robot::Vision> vision_;
  std::optional<experiment::RecordedDevice> recorded_;
  std::optional<sim::SimCamera> rendered_;
  std::optional<config::ScenarioSpec> changing_;  ///< a scenario with events
  double rate_hz_{10};
  robot::CameraImage image_;
  cv::Mat region_;
  double area_px_{0};
};

/// The run up to a cycle: the classes and rates of the presentations so far,
/// and the chart's window of cycles.
class Timeline {
 public:
  Timeline(const RunInputs& in, double window_s)
      : in_(&in),
        tracker_(in.theory, in.config.analysis.mcav_threshold,
                 in.changing && in.epochs.models.size() > 1 ? &in.epochs : nullptr),
        window_s_(window_s) {}
  void advance(const experiment::StreamRecord& r) {
    const auto& presentations = in_->presentations;
    for (; next_ < presentations.size() && presentations[next_].t_s <= r.t_s + kTimeSlackS; ++next_)
      tracker_.add(presentations[next_].antigen, presentations[next_].context,
                   presentations[next_].t_s);
    const analysis::FpfnRow row = tracker_.row(r.t_s);
    chart_.push_back({r.t_s,
                      {r.true_x_m, r.true_y_m},
                      {r.dr_x_m, r.dr_y_m},
                      r.pamp,
                      r.danger,
                      r.safe,
                      r.behaviour,
                      row.fp_rate,
                      row.fn_rate});
    while (chart_.front().t_s < r.t_s - window_s_) chart_.pop_front();
  }
  /// The frame of cycle `r` (no camera yet).
  FrameState frame(const experiment::StreamRecord& r) {
    const auto& header = in_->stream.header;
    FrameState s;
    s.t_s = r.t_s;
    s.true_pose = {r.true_x_m, r.true_y_m, r.true_heading_deg};
    s.dead_reckoned = {r.dr_x_m, r.dr_y_m, r.dr_heading_deg};
    if (header.estimate) s.estimate = config::Pose2{r.est_x_m, r.est_y_m, r.est_heading_deg};
    s.ground_truth = header.ground_truth;
    s.mcav = &tracker_.mcav();
    s.chart = &chart_;
    s.chart_window_s = window_s_;
    if (in_->changing) {  // the truth and the objects of t_s
      s.theory = &in_->epochs.models[in_->epochs.epoch_at(r.t_s)];
      now_ = config::scenario_at(in_->config.scenario, r.t_s);
      s.scenario = &now_;
    }
    return s;
  }

 private:
  const RunInputs* in_;
  analysis::FpfnTracker tracker_;
  double window_s_;
  std::size_t next_{0};
  std::deque<ChartSample> chart_;
  config::ScenarioSpec now_;  ///< the scenario at the last frame's time
};

/// The camera panel of the frame of cycle `r`, and its check against r.area_px.
void add_camera(FrameCamera& camera, const experiment::StreamRecord& r, FrameState& s,
                VideoSummary& summary) {
  if (camera.kind() == VideoSummary::Camera::none) return;
  const bool comparable = camera.at(r);
  s.camera = &camera.image();
  s.region = &camera.region();
  s.area_px = camera.area_px();
  if (!comparable) return;
  s.recorded_area_px = r.area_px;
  ++summary.checked;
  if (camera.area_px() != r.area_px && !summary.mismatched++) summary.first_mismatch_t_s = r.t_s;
}

/// OUT_STEM_FRAME.png beside the MP4.
void write_still(const fs::path& out, long frame, const cv::Mat& image, VideoSummary& summary) {
  char name[32];
  std::snprintf(name, sizeof name, "_%06ld.png", frame);
  summary.stills.push_back(out.parent_path() / (out.stem().string() + name));
  const auto png = media::encode_image(".png", image);
  write_file_atomic(summary.stills.back(), {reinterpret_cast<const char*>(png.data()), png.size()});
}

}  // namespace

long video_frame_count(double from_s, double to_s, double step_s) {
  return static_cast<long>(std::floor((to_s - from_s) / step_s + kTimeSlackS));
}

VideoSummary make_video(const fs::path& run_dir, const VideoOptions& o) {
  RunInputs in = load_run(run_dir);
  const auto& records = in.stream.records;
  const auto& header = in.stream.header;
  check_options(o, records.back().t_s);
  const double fps = o.fps.value_or(1.0 / header.period_s);
  const double step_s = o.speed / fps, to_s = o.to_s.value_or(records.back().t_s);
  const long frames = video_frame_count(o.from_s, to_s, step_s);
  if (frames < 1)
    throw InputError("--from " + format_double(o.from_s) + " --to " + format_double(to_s) +
                     ": shorter than one frame (" + format_double(step_s) + " s of run)");
  load_classes(run_dir, in);
  VideoSummary summary;
  FrameCamera camera(run_dir, in);
  summary.camera = camera.kind();
  if (!o.out.parent_path().empty()) fs::create_directories(o.out.parent_path());
  const fs::path part = o.out.parent_path() / (o.out.stem().string() + ".part.mp4");
  auto sink = media::open_mp4_sink(part, fps, o.width_px, o.height_px);
  if (!sink) throw std::runtime_error(part.string() + ": cannot open an H.264 MP4 writer");
  VideoCanvas canvas(in.config, in.theory, o.width_px, o.height_px);
  Timeline timeline(in, o.chart_window_s);
  for (const auto& r : records) {
    camera.cycle();
    timeline.advance(r);
    if (r.t_s + kTimeSlackS < o.from_s) continue;
    // Frame k shows the first cycle at or after from + (k + 1) * step.
    while (summary.frames < frames &&
           r.t_s + kTimeSlackS >= o.from_s + double(summary.frames + 1) * step_s) {
      if (o.stop_requested && o.stop_requested()) {
        sink->release();  // a whole MP4 of the frames so far
        throw VideoStopped("stopped after " + std::to_string(summary.frames) + " of " +
                           std::to_string(frames) + " frames; " + part.string() + " holds them");
      }
      FrameState s = timeline.frame(r);
      add_camera(camera, r, s, summary);
      const cv::Mat& frame = canvas.draw(s);
      sink->write(frame);
      if (o.png_every > 0 && summary.frames % o.png_every == 0)
        write_still(o.out, summary.frames, frame, summary);
      ++summary.frames;
      if (o.progress) o.progress(summary.frames, frames);
    }
    if (summary.frames == frames) break;
  }
  sink->release();
  fs::rename(part, o.out);
  return summary;
}

}  // namespace dcabot::draw
