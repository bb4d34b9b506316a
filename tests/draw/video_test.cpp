// `dcabot video` on a whole short simulated run (draw/video.hpp): every
// re-rendered camera image gives the pink area the run recorded, the MP4 opens
// again with the expected number of frames, and bad options are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/draw/video.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/robot/vision.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/sim/camera.hpp"
#include "dcabot/stream/cycle_stream.hpp"
#include "dcabot/stream/stream_sensors.hpp"

namespace dcabot::draw {
namespace {

namespace fs = std::filesystem;

// ctest runs each case in a process of its own: each makes only the run it draws.
class ShortRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("dcabot_video_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  /// A run of `duration_s` (median 30, run 0), made on first use.
  static fs::path run(int duration_s, bool record_sensors, bool record_camera = false) {
    const fs::path dir = *dir_ / ((record_sensors  ? "sensors"
                                   : record_camera ? "jpeg"
                                                   : "run") +
                                  std::to_string(duration_s));
    if (fs::exists(dir / "run.done")) return dir;
    const experiment::RunModel model(
        config::load_config(fs::path(DCABOT_SOURCE_DIR) / "experiments.yaml",
                            {"experiment.duration_s=" + std::to_string(duration_s)}));
    experiment::RunOptions options;
    options.record_sensors = record_sensors;
    options.record_camera = record_camera;
    experiment::run_one(model, {30, 0}, dir, options);
    return dir;
  }
  static long frames_in(const fs::path& mp4) {
    auto source = media::open_frame_source(mp4.string(), true);
    if (!source) return -1;
    long n = 0;
    cv::Mat frame;
    while (source->read(frame)) {
      EXPECT_EQ(frame.cols, 640);
      EXPECT_EQ(frame.rows, 360);
      ++n;
    }
    return n;
  }
  static VideoOptions small(const std::string& name) {
    VideoOptions o;
    o.out = *dir_ / name;
    o.width_px = 640;
    o.height_px = 360;
    return o;
  }
  static fs::path* dir_;
};
fs::path* ShortRun::dir_ = nullptr;

// At --speed 1 every cycle is a frame (200 in 20 s at 10 Hz), and the camera
// fired at every cycle: each re-render is checked against its cycle's area_px.
TEST_F(ShortRun, EveryReRenderedFrameHasTheRecordedPinkArea) {
  const fs::path dir = run(20, false);
  const auto stream = experiment::read_cycle_stream(dir / "stream.bin");
  long pink = 0;
  for (const auto& r : stream.records) pink += r.area_px > 0;
  ASSERT_GT(pink, 10) << "the run must see the pink cylinders for the check to mean anything";
  const VideoSummary s = make_video(dir, small("all.mp4"));
  EXPECT_EQ(s.camera, VideoSummary::Camera::rerendered);
  EXPECT_EQ(s.frames, 200);
  EXPECT_EQ(s.checked, 200);
  EXPECT_EQ(s.mismatched, 0) << "first at " << s.first_mismatch_t_s.value_or(-1) << " s";
  EXPECT_EQ(frames_in(*dir_ / "all.mp4"), 200);
  EXPECT_FALSE(fs::exists(*dir_ / "all.part.mp4"));
}

// frames = floor((to - from) / (speed / fps)): 6 s at speed 2 and 10 fps is
// 30 frames; with --png-every 10 the stills are frames 0, 10 and 20; a second
// video of the same run is the same file. The MP4's folder need not exist.
TEST_F(ShortRun, FramesFollowSpeedAndFps) {
  VideoOptions o = small("new_folder/part.mp4");
  o.from_s = 2;
  o.to_s = 8;
  o.speed = 2;
  o.png_every = 10;
  const VideoSummary s = make_video(run(10, false), o);
  EXPECT_EQ(s.frames, 30);
  EXPECT_EQ(frames_in(o.out), 30);
  ASSERT_EQ(s.stills.size(), 3u);
  EXPECT_EQ(s.stills[2].filename(), "part_000020.png");
  EXPECT_EQ(media::read_image_bgr(s.stills[0]).cols, 640);
  // The same run and options give the same bytes (libx264 is deterministic).
  const std::string first = read_file(o.out);
  o.png_every = 0;
  make_video(run(10, false), o);
  EXPECT_EQ(read_file(o.out), first);
  EXPECT_EQ(video_frame_count(0, 600, 1.0), 600);
}

// A run that kept its raw sensors (camera.avi) is drawn with its recorded
// images, every one checked against its cycle's area_px.
TEST_F(ShortRun, RecordedImagesAreShownAndChecked) {
  const VideoSummary s = make_video(run(10, true), small("sensors.mp4"));
  EXPECT_EQ(s.camera, VideoSummary::Camera::recorded);
  EXPECT_EQ(s.frames, 100);
  EXPECT_EQ(s.checked, 100);
  EXPECT_EQ(s.mismatched, 0);
}

// A run that kept only JPEGs (run --record-camera, no sensors.bin) is drawn
// with them, none checked (lossy): 40 frames at speed 1, and 16 at 4 fps
// (each frame the latest JPEG at or before its time, here skipping images).
TEST_F(ShortRun, JpegFramesAreShownAndNotChecked) {
  const fs::path dir = run(4, false, true);
  ASSERT_FALSE(fs::exists(dir / "sensors.bin"));
  const VideoSummary s = make_video(dir, small("jpeg.mp4"));
  EXPECT_EQ(s.camera, VideoSummary::Camera::jpeg);
  EXPECT_EQ(s.frames, 40);
  EXPECT_EQ(s.checked, 0);
  EXPECT_EQ(frames_in(*dir_ / "jpeg.mp4"), 40);
  VideoOptions o = small("jpeg4.mp4");
  o.fps = 4;
  o.png_every = 1;
  const VideoSummary q = make_video(dir, o);
  EXPECT_EQ(q.frames, 16);
  ASSERT_EQ(q.stills.size(), 16u);
}

// The re-render is the run's very scene: every image the run recorded equals,
// byte for byte, the one rendered again from its cycle's recorded true pose.
TEST_F(ShortRun, ReRenderEqualsEveryRecordedImage) {
  const fs::path dir = run(10, true);
  const config::Config c = config::load_config(dir / "config.yaml");
  const auto stream = experiment::read_cycle_stream(dir / "stream.bin");
  experiment::RecordedDevice device(dir, stream.header.sensors_hash);
  sim::SimCamera camera(c.scenario, c.sensors.camera);
  long images = 0;
  for (const auto& r : stream.records) {
    const robot::SensorFrame frame = device.read();
    if (!frame.camera) continue;
    ++images;
    const auto again = camera.capture({r.true_x_m, r.true_y_m, r.true_heading_deg}, r.t_s);
    ASSERT_EQ(again.rgb, frame.camera->rgb) << "the image of " << r.t_s << " s";
  }
  EXPECT_EQ(images, 100);
}

// A scenario with events: a pink cylinder appears in front of the robot at
// 1 s, crosses and leaves at 6 s. The re-render draws the scene of each
// frame's time, so every frame's area is the recorded one; the scene of t = 0
// alone would miss it (checked, so the case means something).
TEST_F(ShortRun, AWorldThatChangesIsReRenderedAtEachFramesTime) {
  const fs::path scenario = *dir_ / "crossing.yaml";
  fs::create_directories(*dir_);
  std::string text = read_file(fs::path(DCABOT_SOURCE_DIR) / "scenarios/intruder.yaml");
  const std::string from = "x_m: 0.15, y_m: 1.5, radius_m: 0.10, height_m: 0.25";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "x_m: 0.9, y_m: 1.3, radius_m: 0.10, height_m: 0.60");
  text = text.substr(0, text.find("events:")) +
         "events:\n"
         "  - {t_s: 1, object: I, action: appear}\n"
         "  - {t_s: 1, object: I, action: follow, waypoints: [[2.1, 1.3]], speed_mps: 0.3}\n"
         "  - {t_s: 6, object: I, action: disappear}\n";
  write_file_atomic(scenario, text);
  const fs::path dir = *dir_ / "events8";
  const experiment::RunModel model(
      config::load_config(fs::path(DCABOT_SOURCE_DIR) / "experiments.yaml",
                          {"experiment.duration_s=8", "scenario=" + scenario.string()}));
  experiment::run_one(model, {30, 0}, dir, {});
  const VideoSummary s = make_video(dir, small("events.mp4"));
  EXPECT_EQ(s.checked, 80);
  EXPECT_EQ(s.mismatched, 0) << "first at " << s.first_mismatch_t_s.value_or(-1) << " s";
  const config::Config c = config::load_config(dir / "config.yaml");
  sim::SimCamera at_start(c.scenario, c.sensors.camera);
  robot::Vision vision = robot::Vision::from_config(c);
  long missed = 0;
  for (const auto& r : experiment::read_cycle_stream(dir / "stream.bin").records) {
    const auto image = at_start.capture({r.true_x_m, r.true_y_m, r.true_heading_deg}, r.t_s);
    missed += vision.analyse(image).area_px != r.area_px;
  }
  EXPECT_GT(missed, 5) << "the intruder must be in view for this case to test anything";
}

// A stop request (SIGINT in dcabot video) ends the video at the next frame;
// NAME.part.mp4 is a whole MP4 of the frames written, and NAME.mp4 is not made.
TEST_F(ShortRun, StoppedVideoKeepsItsFramesSoFar) {
  VideoOptions o = small("stopped.mp4");
  int polls = 0;
  o.stop_requested = [&polls] { return ++polls > 12; };
  EXPECT_THROW(make_video(run(10, false), o), VideoStopped);
  EXPECT_FALSE(fs::exists(o.out));
  EXPECT_EQ(frames_in(*dir_ / "stopped.part.mp4"), 12);
}

void expect_input_error(const fs::path& run, const VideoOptions& o, const std::string& part) {
  try {
    make_video(run, o);
    ADD_FAILURE() << "no error; expected one naming " << part;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST_F(ShortRun, BadOptionsAndFoldersAreRefusedByName) {
  const fs::path run = ShortRun::run(10, false);
  VideoOptions o = small("bad.mp4");
  o.from_s = 10;  // the last cycle's time: no frame after it
  expect_input_error(run, o, "--from 10");
  o.from_s = 6;
  o.to_s = 5;
  expect_input_error(run, o, "--to 5");
  o.to_s = 30;
  expect_input_error(run, o, "--to 30");
  o = small("bad.mp4");
  o.speed = 0;
  expect_input_error(run, o, "--speed 0");
  o = small("bad.mp4");
  o.width_px = 641;
  expect_input_error(run, o, "--size 641x360");
  o = small("bad.avi");
  expect_input_error(run, o, "--out");
  fs::create_directories(*dir_ / "empty");
  expect_input_error(*dir_ / "empty", small("bad.mp4"), (*dir_ / "empty").string() + ": not a run");
  EXPECT_FALSE(fs::exists(*dir_ / "bad.mp4"));
}

}  // namespace
}  // namespace dcabot::draw
