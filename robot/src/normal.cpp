#include "dcabot/robot/normal.hpp"

#include <algorithm>
#include <cmath>

#include "dcabot/common/units.hpp"

namespace dcabot::robot {

classify::NormalFeatures normal_features(const config::Config& c) {
  classify::NormalFeatures f;
  f.fov_half_deg = c.sensors.camera.hfov_deg / 2;
  f.range_max_m = c.sensors.laser.range_max_m;
  const double image_px =
      static_cast<double>(c.sensors.camera.width_px) * c.sensors.camera.height_px;
  f.area_full_px = c.robot.vision.pamp_scale > 0
                       ? std::min(100.0 / c.robot.vision.pamp_scale, image_px)
                       : image_px;
  return f;
}

namespace {

/// The range of the scan's beam nearest to `angle_rad`, or none (nan).
double range_at(const LaserScan& scan, double angle_rad) {
  if (scan.range_m.empty() || !(scan.angle_increment_rad != 0)) return NAN;
  const double at = std::round((angle_rad - scan.angle_min_rad) / scan.angle_increment_rad);
  if (!(at >= 0 && at < static_cast<double>(scan.range_m.size()))) return NAN;
  return scan.range_m[static_cast<std::size_t>(at)];
}

}  // namespace

std::vector<double> normal_reading(const classify::NormalFeatures& f, const LaserScan& scan,
                                   double area_px) {
  std::vector<double> reading;
  reading.reserve(static_cast<std::size_t>(f.outputs()));
  for (int j = 0; j < f.beams; ++j) {
    const double angle_deg =
        f.beams == 1 ? 0.0 : -f.fov_half_deg + 2 * f.fov_half_deg * j / (f.beams - 1);
    const double r = range_at(scan, deg_to_rad(angle_deg));
    reading.push_back(std::isfinite(r) ? std::clamp(r / f.range_max_m, 0.0, 1.0) : 1.0);
  }
  reading.push_back(std::clamp(area_px / f.area_full_px, 0.0, 1.0));
  return reading;
}

double normal_error_at(const classify::NormalModel& model, const config::Pose2& believed,
                       const LaserScan& scan, double area_px) {
  return classify::normal_error(normal_reading(model.features(), scan, area_px),
                                model.predict(believed.x_m, believed.y_m, believed.heading_deg));
}

}  // namespace dcabot::robot
