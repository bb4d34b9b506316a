// Placing the robot and reading every sensor once.
#include "dcabot/sim/snapshot.hpp"

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/common/units.hpp"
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
    SimCamera cam(config.scenario, config.sensors.camera);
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

}  // namespace dcabot::sim
