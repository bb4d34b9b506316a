// sensors.bin (version 2): a checked text header, then one length-prefixed
// record per SensorFrame in checked blocks (experiment/stream/STREAM-FORMAT.md);
// images go to camera.avi.
#include "dcabot/stream/stream_sensors.hpp"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/stream/blocks.hpp"
#include "dcabot/stream/part_file.hpp"
#include "stream_binary.hpp"
#include "stream_header.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic{"DCASENS\n", 8};
constexpr const char* kTempVideo = "camera.part.avi";  // the extension picks the container
enum Flags : std::uint32_t {
  kEncoders = 1,
  kOdometry = 2,
  kLaser = 4,
  kCamera = 8,
  kStalled = 16,
  kTruePose = 32,  ///< the simulator's pose (the recorder's, never the controller's)
};

std::uint32_t flags_of(const robot::SensorFrame& f) {
  std::uint32_t flags = 0;
  if (f.encoders) flags |= kEncoders;
  if (f.odometry) flags |= kOdometry;
  if (f.laser) flags |= kLaser;
  if (f.camera) flags |= kCamera;
  if (f.stalled) flags |= kStalled;
  if (f.true_pose) flags |= kTruePose;
  return flags;
}

void put_frame(std::string& out, const robot::SensorFrame& f, std::uint64_t image_index) {
  using namespace binary;
  put_f64(out, f.stamp_s);
  put_u32(out, flags_of(f));
  if (f.encoders) {
    put_f64(out, f.encoders->stamp_s);
    put_i64(out, f.encoders->left_ticks);
    put_i64(out, f.encoders->right_ticks);
  }
  if (const auto& o = f.odometry)
    for (double v : {o->stamp_s, o->x_m, o->y_m, o->heading_rad, o->v_mps, o->omega_radps})
      put_f64(out, v);
  if (const auto& l = f.laser) {
    for (double v : {l->stamp_s, l->angle_min_rad, l->angle_increment_rad, l->range_max_m})
      put_f64(out, v);
    put_u32(out, static_cast<std::uint32_t>(l->range_m.size()));
    for (float r : l->range_m) put_f32(out, r);
  }
  put_u32(out, static_cast<std::uint32_t>(f.sonar.size()));
  for (const robot::SonarEcho& e : f.sonar) {
    put_f64(out, e.stamp_s);
    put_i32(out, e.index);
    put_f64(out, e.range_m);
  }
  if (f.camera) {
    put_f64(out, f.camera->stamp_s);
    put_i32(out, f.camera->width_px);
    put_i32(out, f.camera->height_px);
    put_u64(out, image_index);
  }
  if (const auto& p = f.true_pose)
    for (double v : {p->x_m, p->y_m, p->heading_deg}) put_f64(out, v);
}

/// Throws (through `in`) unless v is finite.
double finite(binary::Reader& in, const char* what) {
  const double v = in.f64();
  if (!std::isfinite(v)) in.fail(std::string(what) + " is not a finite number");
  return v;
}

/// A count of items of `item_bytes` each that must fit in what is left of the record.
std::uint32_t count_of(binary::Reader& in, std::size_t item_bytes, const char* what) {
  const std::uint32_t n = in.u32();
  if (std::size_t{n} * item_bytes > in.remaining())
    in.fail(fmt::format("{} count {} does not fit in the frame record", what, n));
  return n;
}

robot::SensorFrame get_frame(binary::Reader& in) {
  robot::SensorFrame f;
  f.stamp_s = finite(in, "stamp_s");
  const std::uint32_t flags = in.u32();
  if (flags >= 2 * kTruePose) in.fail(fmt::format("unknown frame flags {}", flags));
  if (flags & kEncoders) {
    const double stamp_s = finite(in, "encoder stamp_s");
    const std::int64_t left = in.i64();
    f.encoders = robot::EncoderReading{stamp_s, left, in.i64()};
  }
  if (flags & kOdometry) {
    robot::OdometryReading o;
    for (double* v : {&o.stamp_s, &o.x_m, &o.y_m, &o.heading_rad, &o.v_mps, &o.omega_radps})
      *v = finite(in, "odometry");
    f.odometry = o;
  }
  if (flags & kLaser) {
    robot::LaserScan l;
    for (double* v : {&l.stamp_s, &l.angle_min_rad, &l.angle_increment_rad, &l.range_max_m})
      *v = finite(in, "laser");
    l.range_m.resize(count_of(in, 4, "laser range"));
    for (float& r : l.range_m) {
      r = in.f32();
      if (!std::isfinite(r) || r < 0) in.fail("a laser range is not a finite distance");
    }
    f.laser = std::move(l);
  }
  f.sonar.resize(count_of(in, 20, "sonar echo"));
  for (robot::SonarEcho& e : f.sonar) {
    e.stamp_s = finite(in, "sonar stamp_s");
    e.index = in.i32();
    e.range_m = finite(in, "sonar range_m");
  }
  if (flags & kCamera) {
    robot::CameraImage image;
    image.stamp_s = finite(in, "camera stamp_s");
    image.width_px = in.i32();
    image.height_px = in.i32();
    if (image.width_px < 1 || image.height_px < 1 || image.width_px > 10000 ||
        image.height_px > 10000)
      in.fail(fmt::format("camera image size {}x{} out of range", image.width_px, image.height_px));
    in.u64();  // image index: images are in camera.avi in frame order
    f.camera = std::move(image);
  }
  f.stalled = (flags & kStalled) != 0;
  if (flags & kTruePose) {
    const double x_m = finite(in, "true x_m"), y_m = finite(in, "true y_m");
    f.true_pose = config::Pose2{x_m, y_m, finite(in, "true heading_deg")};
  }
  return f;
}

}  // namespace

SensorRecorder::SensorRecorder(fs::path dir, const std::string& sensors_hash)
    : dir_(std::move(dir)),
      part_(std::make_unique<PartFile>(dir_ / kSensorsFile)),
      blocks_(std::make_unique<BlockWriter>(*part_, kMagic, kSensorsVersion,
                                            fmt::format("sensors_hash: {}\n", sensors_hash))),
      sensors_hash_(sensors_hash) {}

SensorRecorder::~SensorRecorder() = default;

void SensorRecorder::frame(const robot::SensorFrame& f) {
  record_.clear();
  binary::put_u32(record_, 0);  // the frame's length, filled in below
  put_frame(record_, f, images_);
  const auto length = static_cast<std::uint32_t>(record_.size() - 4);
  for (int i = 0; i < 4; ++i)
    record_[static_cast<std::size_t>(i)] = static_cast<char>(length >> (8 * i));
  blocks_->add(record_);
  ++frames_;
  if (f.stamp_s >= next_flush_s_) {  // at least once a second of the run's time
    blocks_->flush();
    next_flush_s_ = std::floor(f.stamp_s) + 1.0;
  }
  if (!f.camera) return;
  const robot::CameraImage& image = *f.camera;
  if (!video_) {
    width_px_ = image.width_px;
    height_px_ = image.height_px;
    video_ = media::open_ffv1_sink(dir_ / kTempVideo, 10.0, width_px_, height_px_);
    if (!video_) throw std::runtime_error("cannot write an FFV1 video in " + dir_.string());
  }
  if (image.width_px != width_px_ || image.height_px != height_px_)
    throw std::runtime_error("--record-sensors: the camera changed its image size");
  // The CameraImage is RGB; cv::Mat over its bytes without a copy, then BGR for the writer.
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::cvtColor(rgb, bgr_, cv::COLOR_RGB2BGR);
  video_->write(bgr_);
  ++images_;
}

void SensorRecorder::close_video() {
  if (!video_) return;
  video_->release();
  video_.reset();
  fs::rename(dir_ / kTempVideo, dir_ / kCameraFile);
}

std::string SensorRecorder::finish() {
  close_video();
  blocks_->finish(fmt::format(
      "frames: {}\ncamera: {}\nimages: {}\n", frames_,
      images_ > 0 ? fmt::format("{} FFV1 {}x{} RGB8 as BGR", kCameraFile, width_px_, height_px_)
                  : std::string("none"),
      images_));
  part_->commit();
  return sensors_hash_;
}

void SensorRecorder::abandon() noexcept {
  try {
    close_video();
    blocks_->flush();
    part_->commit();
  } catch (...) {  // best effort: the run is failing already
  }
}

RecordedDevice::RecordedDevice(const fs::path& dir, const std::string& sensors_hash) : dir_(dir) {
  const fs::path file = dir / kSensorsFile;
  if (!fs::is_regular_file(file))
    throw InputError(file.string() + ": no raw sensors (record with dcabot run --record-sensors)");
  {
    // A first pass checks every block and reads the trailer before a frame is used.
    BlockReader check(file, kMagic, kSensorsVersion, false);
    Block block;
    while (check.next(block)) {
    }
    frames_ = check.records();
    const HeaderFields trailer(check.trailer(), file.string());
    if (trailer.u64("frames") != frames_)
      check.fail(check.offset(), "the end block's frame count differs from the blocks'");
    images_ = trailer.u64("images");
  }
  reader_ = std::make_unique<BlockReader>(file, kMagic, kSensorsVersion, false);
  const HeaderFields header(reader_->header_text(), file.string());
  if (header.text("sensors_hash") != sensors_hash)
    reader_->fail(0, "recorded with another configuration than its stream.bin names");
  if (images_ > 0) {
    video_ = media::open_frame_source((dir / kCameraFile).string(), true);
    if (!video_) throw InputError((dir / kCameraFile).string() + ": cannot open");
  }
}

RecordedDevice::~RecordedDevice() = default;

robot::SensorFrame RecordedDevice::next_frame() {
  while (in_block_ >= block_.count) {
    if (!reader_->next(block_)) throw std::out_of_range("RecordedDevice: no more recorded frames");
    in_block_ = 0;
    at_ = 0;
  }
  binary::Reader in(block_.payload, reader_->name());
  in.bytes(at_);
  const std::uint32_t size = in.u32();
  binary::Reader record(in.bytes(size), reader_->name());
  robot::SensorFrame f = get_frame(record);
  if (record.remaining() != 0) record.fail("frame record longer than its fields");
  at_ += 4 + size;
  ++in_block_;
  return f;
}

robot::SensorFrame RecordedDevice::read() {
  robot::SensorFrame f = next_frame();
  if (f.camera) {
    cv::Mat bgr;
    if (!video_ || !video_->read(bgr) || bgr.cols != f.camera->width_px ||
        bgr.rows != f.camera->height_px || bgr.type() != CV_8UC3)
      throw InputError((dir_ / kCameraFile).string() +
                       ": fewer or other images than sensors.bin lists");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    f.camera->rgb.assign(rgb.data, rgb.data + rgb.total() * rgb.elemSize());
  }
  return f;
}

}  // namespace dcabot::experiment
