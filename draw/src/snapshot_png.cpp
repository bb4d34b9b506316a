// The camera picture and the files of `dcabot sense`.
#include "dcabot/draw/snapshot_png.hpp"

#include <opencv2/imgproc.hpp>

#include <string_view>

#include "dcabot/common/files.hpp"
#include "dcabot/media/media.hpp"

namespace dcabot::draw {

std::vector<std::uint8_t> camera_png(const robot::CameraImage& image) {
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return media::encode_image(".png", bgr);
}

void write_snapshot(const std::filesystem::path& dir, const config::Config& config,
                    const sim::Snapshot& snapshot) {
  const auto bytes = [](const std::vector<std::uint8_t>& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size());
  };
  write_file_atomic(dir / "laser.csv", sim::laser_csv(snapshot.laser));
  write_file_atomic(dir / "sonar.csv", sim::sonar_csv(snapshot.sonar, config.sensors.sonar));
  if (!snapshot.camera.rgb.empty())
    write_file_atomic(dir / "camera.png", bytes(camera_png(snapshot.camera)));
  write_file_atomic(dir / "map.png", bytes(map_png(config, snapshot)));
}

}  // namespace dcabot::draw
