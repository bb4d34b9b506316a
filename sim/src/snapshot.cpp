// Placing the robot, reading every sensor once, and writing the files.
#include "dcabot/sim/snapshot.hpp"

#include <opencv2/imgproc.hpp>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/common/units.hpp"
#include "dcabot/media/media.hpp"
#include "dcabot/sim/camera.hpp"
#include "dcabot/sim/sensors.hpp"

namespace dcabot::sim {
namespace {

std::string pose_text(const config::Pose2& p) {
  return format_double(p.x_m) + "," + format_double(p.y_m) + "," + format_double(p.heading_deg);
}

void check_pose(const config::ScenarioSpec& s, const config::Pose2& p, const World& world) {
  if (p.x_m < s.min_x_m || p.x_m > s.max_x_m || p.y_m < s.min_y_m || p.y_m > s.max_y_m) {
    throw InputError("pose " + pose_text(p) + " is outside the arena [" + format_double(s.min_x_m) +
                     ", " + format_double(s.max_x_m) + "] x [" + format_double(s.min_y_m) + ", " +
                     format_double(s.max_y_m) + "] of " + s.name);
  }
  const auto hits = world.overlapping();
  if (!hits.empty()) {
    std::string names;
    for (const auto& n : hits) names += (names.empty() ? "" : ", ") + n;
    throw InputError("pose " + pose_text(p) + " puts the robot body inside " + names);
  }
}

std::vector<std::uint8_t> encode_png(const cv::Mat& bgr) {
  return media::encode_image(".png", bgr);
}

}  // namespace

Snapshot take_snapshot(const config::Config& config, const config::Pose2& pose, std::uint64_t seed,
                       bool camera) {
  const World world(config.scenario, config.robot.body, config.sim.physics_rate_hz, pose);
  check_pose(config.scenario, pose, world);
  const bool noise = config.sensors.noise;
  Rng laser_rng(derive_seed(seed, "laser")), sonar_rng(derive_seed(seed, "sonar"));
  Snapshot snap;
  snap.pose = pose;
  snap.laser = scan_laser(world, config.sensors.laser, 0.0, noise ? &laser_rng : nullptr);
  const SonarRing ring(config.sensors.sonar);
  for (int i = 0; i < ring.count(); ++i) {
    snap.sonar.push_back({0.0, i, ring.fire(world, i, noise ? &sonar_rng : nullptr)});
  }
  if (camera) {
    SimCamera cam(config.scenario, config.sensors.camera, config.sim.render_threads);
    snap.camera = cam.capture(pose, 0.0);
  }
  return snap;
}

std::string laser_csv(const robot::LaserScan& scan) {
  std::string out = "angle_deg,range_m\n";
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    const double angle_rad = scan.angle_min_rad + double(i) * scan.angle_increment_rad;
    out += format_fixed(rad_to_deg(angle_rad), 3) + "," + format_fixed(scan.range_m[i], 4) + "\n";
  }
  return out;
}

std::string sonar_csv(const std::vector<robot::SonarEcho>& echoes, const config::SonarSpec& spec) {
  std::string out = "index,heading_deg,range_m\n";
  for (const auto& e : echoes) {
    out += std::to_string(e.index) + "," +
           format_fixed(spec.transducers.at(std::size_t(e.index)).heading_deg, 1) + "," +
           format_fixed(e.range_m, 4) + "\n";
  }
  return out;
}

std::vector<std::uint8_t> camera_png(const robot::CameraImage& image) {
  const cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return encode_png(bgr);
}

void write_snapshot(const std::filesystem::path& dir, const config::Config& config,
                    const Snapshot& snapshot) {
  const auto bytes = [](const std::vector<std::uint8_t>& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size());
  };
  write_file_atomic(dir / "laser.csv", laser_csv(snapshot.laser));
  write_file_atomic(dir / "sonar.csv", sonar_csv(snapshot.sonar, config.sensors.sonar));
  if (!snapshot.camera.rgb.empty())
    write_file_atomic(dir / "camera.png", bytes(camera_png(snapshot.camera)));
  write_file_atomic(dir / "map.png", bytes(map_png(config, snapshot)));
}

}  // namespace dcabot::sim
