#pragma once
// `dcabot video`: a run folder as an MP4 (H.264) of VideoCanvas frames.
//
// The run's cycles come from stream.bin (its exact doubles), the classes from
// presentations.csv and the theoretical model of the run's config.yaml. The
// camera images: a run made with `run --record-sensors` (a simulated or a
// real robot's) kept them in camera.avi, and those are shown; else a run made
// with `run --record-camera` kept them as JPEGs (camera.mjpeg), and each cycle
// shows the latest one at or before its time; otherwise a simulated run's
// images are rendered again from the recorded true pose in the run's own
// scene. Vision's pink area of the image shown is compared with the area_px
// the run recorded, except on JPEG frames (lossy: not the pixels vision saw).
//
// Frames: step = speed / fps seconds of run time per frame; frame k (0-based)
// shows the first cycle at or after from + (k + 1) * step, for k + 1 up to
// floor((to - from) / step), so a 600 s run at --speed 10 and 10 fps has 600
// frames (one per second of run) and plays in 60 s.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dcabot::draw {

struct VideoOptions {
  std::filesystem::path out;   ///< the .mp4 file
  double from_s{0};            ///< run time of the first frame's interval start
  std::optional<double> to_s;  ///< run time of the last frame (default: the last cycle's)
  double speed{1};             ///< run seconds per second of video
  std::optional<double> fps;   ///< frames per second of video (default: the control rate)
  int width_px{1280};          ///< even, 640..3840
  int height_px{720};          ///< even, 360..2160
  int png_every{0};            ///< also write every Nth frame as OUT_STEM_FRAME.png (0: none)
  double chart_window_s{60};   ///< run seconds the strip chart spans
  /// Called after each frame with (frames done, frames in all).
  std::function<void(long, long)> progress;
  /// Polled before each frame; true stops the video (VideoStopped).
  std::function<bool()> stop_requested;
};

/// The video was stopped before its last frame: OUT.part.mp4 holds the
/// frames written so far, as a whole MP4.
class VideoStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoSummary {
  long frames{0};
  /// Frames whose image was rendered again and checked against the recorded
  /// area_px (the camera fired at that cycle), and how many differed.
  long checked{0};
  long mismatched{0};
  std::optional<double> first_mismatch_t_s;
  /// Where the images came from.
  /// jpeg: run --record-camera's camera.mjpeg (no sensors.bin), never
  /// checked (JPEG is lossy: its pink area is not the one vision measured).
  enum class Camera { none, rerendered, recorded, jpeg } camera{Camera::none};
  std::vector<std::filesystem::path> stills;
};

/// Why `run_dir` cannot be made into a video with `options` (an InputError
/// naming the folder, file or option), else renders it. Writes OUT.part.mp4
/// and renames it to OUT when every frame is written.
VideoSummary make_video(const std::filesystem::path& run_dir, const VideoOptions& options);

/// The number of frames of a video of [from_s, to_s] at `step_s` run seconds per frame.
long video_frame_count(double from_s, double to_s, double step_s);

}  // namespace dcabot::draw
