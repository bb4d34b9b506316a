// sensors.bin: magic, version, text header, then one length-prefixed record
// per SensorFrame (experiment/STREAM-FORMAT.md); images go to camera.avi.
#include "stream_sensors.hpp"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "stream_binary.hpp"
#include "stream_header.hpp"

namespace dcabot::experiment {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic{"DCASENS\n", 8};
constexpr const char* kTempVideo = "camera.tmp.avi";  // the extension picks the container
enum Flags : std::uint32_t { kEncoders = 1, kOdometry = 2, kLaser = 4, kCamera = 8, kStalled = 16 };

std::uint32_t flags_of(const robot::SensorFrame& f) {
  std::uint32_t flags = 0;
  if (f.encoders) flags |= kEncoders;
  if (f.odometry) flags |= kOdometry;
  if (f.laser) flags |= kLaser;
  if (f.camera) flags |= kCamera;
  if (f.stalled) flags |= kStalled;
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
}

robot::SensorFrame get_frame(binary::Reader& in) {
  robot::SensorFrame f;
  f.stamp_s = in.f64();
  const std::uint32_t flags = in.u32();
  if (flags & kEncoders) f.encoders = robot::EncoderReading{in.f64(), in.i64(), in.i64()};
  if (flags & kOdometry) {
    robot::OdometryReading o;
    for (double* v : {&o.stamp_s, &o.x_m, &o.y_m, &o.heading_rad, &o.v_mps, &o.omega_radps})
      *v = in.f64();
    f.odometry = o;
  }
  if (flags & kLaser) {
    robot::LaserScan l;
    for (double* v : {&l.stamp_s, &l.angle_min_rad, &l.angle_increment_rad, &l.range_max_m})
      *v = in.f64();
    l.range_m.resize(in.u32());
    for (float& r : l.range_m) r = in.f32();
    f.laser = std::move(l);
  }
  f.sonar.resize(in.u32());
  for (robot::SonarEcho& e : f.sonar) {
    e.stamp_s = in.f64();
    e.index = in.i32();
    e.range_m = in.f64();
  }
  if (flags & kCamera) {
    robot::CameraImage image;
    image.stamp_s = in.f64();
    image.width_px = in.i32();
    image.height_px = in.i32();
    in.u64();  // image index: images are in camera.avi in frame order
    f.camera = std::move(image);
  }
  f.stalled = (flags & kStalled) != 0;
  return f;
}

}  // namespace

SensorRecorder::SensorRecorder(fs::path dir) : dir_(std::move(dir)) {}
SensorRecorder::~SensorRecorder() = default;

void SensorRecorder::frame(const robot::SensorFrame& f) {
  std::string record;
  put_frame(record, f, images_);
  binary::put_u32(records_, static_cast<std::uint32_t>(record.size()));
  records_ += record;
  ++frames_;
  if (!f.camera) return;
  const robot::CameraImage& image = *f.camera;
  if (!video_) {
    width_px_ = image.width_px;
    height_px_ = image.height_px;
    video_ = std::make_unique<cv::VideoWriter>((dir_ / kTempVideo).string(), cv::CAP_FFMPEG,
                                               cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 10.0,
                                               cv::Size(width_px_, height_px_), true);
    if (!video_->isOpened())
      throw std::runtime_error("cannot write an FFV1 video in " + dir_.string());
  }
  if (image.width_px != width_px_ || image.height_px != height_px_)
    throw std::runtime_error("--record-sensors: the camera changed its image size");
  // The CameraImage is RGB; cv::Mat over its bytes without a copy, then BGR for the writer.
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  video_->write(bgr);
  ++images_;
}

std::string SensorRecorder::finish(const std::string& sensors_hash) {
  if (video_) {
    video_->release();
    fs::rename(dir_ / kTempVideo, dir_ / kCameraFile);
  }
  const std::string header = fmt::format(
      "sensors_hash: {}\nframes: {}\ncamera: {}\nimages: {}\n", sensors_hash, frames_,
      images_ > 0 ? fmt::format("{} FFV1 {}x{} RGB8 as BGR", kCameraFile, width_px_, height_px_)
                  : std::string("none"),
      images_);
  std::string out(kMagic);
  binary::put_u32(out, kSensorsVersion);
  binary::put_u32(out, static_cast<std::uint32_t>(header.size()));
  out += header;
  binary::put_u64(out, frames_);
  out += records_;
  write_file_atomic(dir_ / kSensorsFile, out);
  return sensors_hash;
}

RecordedDevice::RecordedDevice(const fs::path& dir, const std::string& sensors_hash) : dir_(dir) {
  const fs::path file = dir / kSensorsFile;
  if (!fs::is_regular_file(file))
    throw InputError(file.string() + ": no raw sensors (record with dcabot run --record-sensors)");
  const std::string bytes = read_file(file);
  binary::Reader in(bytes, file.string());
  if (in.bytes(kMagic.size()) != kMagic) in.fail("not a dcabot sensor recording (bad magic)");
  if (in.u32() != kSensorsVersion) in.fail("unknown sensors.bin version");
  const HeaderFields header(in.bytes(in.u32()), file.string());
  if (header.text("sensors_hash") != sensors_hash)
    in.fail("recorded with another configuration than its stream.bin names");
  const std::uint64_t count = in.u64();
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint32_t size = in.u32();
    binary::Reader record(in.bytes(size), file.string());
    frames_.push_back(get_frame(record));
    if (record.remaining() != 0) record.fail("frame record longer than its fields");
  }
  if (in.remaining() != 0) in.fail("bytes after the last frame");
  if (header.u64("images") > 0) {
    video_ = std::make_unique<cv::VideoCapture>((dir / kCameraFile).string(), cv::CAP_FFMPEG);
    if (!video_->isOpened()) throw InputError((dir / kCameraFile).string() + ": cannot open");
  }
}

RecordedDevice::~RecordedDevice() = default;

robot::SensorFrame RecordedDevice::read() {
  if (next_ >= frames_.size()) throw std::out_of_range("RecordedDevice: no more recorded frames");
  robot::SensorFrame f = frames_[next_++];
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
