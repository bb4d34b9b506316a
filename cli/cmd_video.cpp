// dcabot video: a run folder as an MP4 (top view, camera, strip chart).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/common/stop.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/draw/video.hpp"
#include "options.hpp"
#include "process.hpp"

namespace dcabot::cli {
namespace {

struct VideoCli {
  std::string run_dir;
  std::string out;
  double from_s{0};
  std::optional<double> to_s;
  double speed{1};
  std::optional<double> fps;
  std::string size{"1280x720"};
  int png_every{0};
};

/// "WIDTHxHEIGHT" as two whole numbers.
std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x')
    throw InputError("--size " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  return {w, h};
}

void progress_bar(long done, long all) {
  constexpr int kWidth = 30;
  const int filled = int(kWidth * done / all);
  std::fprintf(stderr, "\rvideo: [%s%s] %ld / %ld frames ", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, all);
}

void video_command(const VideoCli& o) {
  namespace fs = std::filesystem;
  const fs::path run_dir = o.run_dir;
  draw::VideoOptions options;
  if (o.out.empty()) {
    // Beside the run, never inside it (its run.done lists its files).
    const fs::path dir = fs::absolute(run_dir).lexically_normal();
    const fs::path named = dir.filename().empty() ? dir.parent_path() : dir;
    options.out = named.parent_path() / (named.filename().string() + ".mp4");
  } else {
    options.out = o.out;
  }
  options.from_s = o.from_s;
  options.to_s = o.to_s;
  options.speed = o.speed;
  options.fps = o.fps;
  std::tie(options.width_px, options.height_px) = parse_size(o.size);
  options.png_every = o.png_every;
  if (fs::is_regular_file(run_dir / "config.yaml"))
    apply_process_settings(config::load_config(run_dir / "config.yaml"));
  const bool tty = isatty(STDERR_FILENO);
  if (tty) options.progress = progress_bar;
  // SIGINT or SIGTERM stops at the next frame, and the frames so far stay a playable MP4.
  StopScope stop;
  options.stop_requested = [] { return stop_signal() != 0; };
  draw::VideoSummary s;
  try {
    s = draw::make_video(run_dir, options);
    stop.close();
  } catch (const std::exception&) {
    if (tty) std::fprintf(stderr, "\n");
    throw;
  }
  if (tty) std::fprintf(stderr, "\n");
  fmt::print("{}: {} frames, H.264, {}x{}{}\n", options.out.string(), s.frames, options.width_px,
             options.height_px,
             s.stills.empty() ? "" : fmt::format(", {} PNG stills beside it", s.stills.size()));
  using Camera = draw::VideoSummary::Camera;
  if (s.camera == Camera::none) {
    fmt::print(
        "no camera images: a real robot's run keeps them with run --record-camera or "
        "--record-sensors\n");
    return;
  }
  if (s.camera == Camera::jpeg) {
    fmt::print(
        "camera images as recorded JPEG (camera.mjpeg): pink area not checked against the "
        "recorded area_px (JPEG is lossy)\n");
    return;
  }
  fmt::print("{}: pink area equal to the recorded area_px in {} of {} checked frames\n",
             s.camera == Camera::recorded ? "camera images as recorded (camera.avi)"
                                          : "camera re-rendered from the true pose",
             s.checked - s.mismatched, s.checked);
  if (s.mismatched > 0) {
    std::fprintf(stderr,
                 "dcabot: in %ld frames vision's pink area differs from the run's (first at "
                 "%.3f s): the scene or the vision settings are not the run's\n",
                 s.mismatched, *s.first_mismatch_t_s);
    set_exit_status(1);
  }
}

const Registrar reg{
    27, [](CLI::App& app) {
      auto o = std::make_shared<VideoCli>();
      auto* sub = app.add_subcommand("video", "a run folder as an MP4: pen, camera, signals");
      sub->footer(
          "Draw a run as an H.264 MP4: the top view of the pen (true, dead-reckoned and\n"
          "estimated poses, path, every antigen segment in its class against the\n"
          "theoretical class), the camera image with the largest pink region outlined\n"
          "(as recorded with run --record-sensors; else the JPEGs of run --record-camera,\n"
          "the latest at or before each frame's time; else a simulated run's images are\n"
          "rendered again from the recorded true pose), its pink area checked against\n"
          "the recorded area_px (not on JPEG frames: lossy), and a strip chart of PAMP, danger, "
          "safe, the behaviour\n"
          "and the FP and FN rates so far. Frame k shows run time\n"
          "FROM + (k + 1) x SPEED / FPS.");
      sub->add_option("run_dir", o->run_dir, "a run folder (dcabot run's --out)")->required();
      sub->add_option("--out", o->out, "the MP4 (default: RUN_DIR.mp4 beside the folder)")
          ->check(kNonEmpty);
      sub->add_option("--from", o->from_s, "run time to start at, s")->capture_default_str();
      sub->add_option("--to", o->to_s, "run time to end at, s (default: the run's end)");
      sub->add_option("--speed", o->speed, "run seconds per second of video")
          ->capture_default_str();
      sub->add_option("--fps", o->fps, "frames per second (default: the control rate, 10)");
      sub->add_option("--size", o->size, "frame size, even WIDTHxHEIGHT")->capture_default_str();
      sub->add_option("--png-every", o->png_every, "every Nth frame also as a PNG (0: none)")
          ->capture_default_str();
      sub->callback([o] { video_command(*o); });
    }};

}  // namespace
}  // namespace dcabot::cli
