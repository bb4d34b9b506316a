// Laser, sonar and encoder models.
#include "dcabot/sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dcabot/common/units.hpp"

namespace dcabot::sim {
namespace {

constexpr double kTickEpsilon = 1e-6;  ///< absorbs rounding in the summed increments

Eigen::Vector3d rotate_z(const Eigen::Vector3d& v, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

}  // namespace

robot::LaserScan scan_laser(const World& world, std::size_t robot_index,
                            const config::LaserSpec& spec, double stamp_s, Rng* noise) {
  robot::LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.angle_min_rad = -spec.fov_deg / 2 * kRadPerDeg;
  scan.angle_increment_rad = spec.beams > 1 ? spec.fov_deg / (spec.beams - 1) * kRadPerDeg : 0;
  scan.range_max_m = spec.range_max_m;
  const double heading_rad = world.pose(robot_index).heading_deg * kRadPerDeg;
  const Eigen::Vector3d origin = world.to_world(robot_index, {spec.mount_x_m, 0.0, spec.height_m});
  scan.range_m.reserve(std::size_t(spec.beams));
  for (int i = 0; i < spec.beams; ++i) {
    const double a = heading_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    const auto hit =
        world.cast_ray(robot_index, origin, {std::cos(a), std::sin(a), 0.0}, spec.range_max_m);
    double range_m = hit.value_or(spec.range_max_m);
    if (hit && noise) {
      range_m = std::clamp(range_m + noise->normal(0.0, spec.noise_sigma_m), 0.0, spec.range_max_m);
    }
    scan.range_m.push_back(static_cast<float>(range_m));
  }
  return scan;
}

SonarRing::SonarRing(const config::SonarSpec& spec) : spec_(spec) {
  const double half_rad = spec.cone_deg / 2 * kRadPerDeg;
  cone_.emplace_back(1.0, 0.0, 0.0);
  for (int ring = 1; ring <= spec.cone_rings; ++ring) {
    const double off_rad = half_rad * ring / spec.cone_rings;
    for (int j = 0; j < spec.rays_per_ring; ++j) {
      const double phi = 2 * std::numbers::pi * j / spec.rays_per_ring;
      const double az = off_rad * std::cos(phi), el = off_rad * std::sin(phi);
      cone_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
}

double SonarRing::fire(const World& world, std::size_t robot_index, int index, Rng* noise) const {
  const auto& t = spec_.transducers.at(std::size_t(index));
  const Eigen::Vector3d origin = world.to_world(robot_index, {t.x_m, t.y_m, spec_.height_m});
  const double yaw_rad = (world.pose(robot_index).heading_deg + t.heading_deg) * kRadPerDeg;
  std::optional<double> nearest;
  for (const auto& ray : cone_) {
    const auto hit = world.cast_ray(robot_index, origin, rotate_z(ray, yaw_rad), spec_.range_max_m);
    if (hit && (!nearest || *hit < *nearest)) nearest = hit;
  }
  if (!nearest) return spec_.range_max_m;
  double range_m = *nearest;
  if (noise) range_m += noise->normal(0.0, spec_.noise_sigma_m);
  return std::clamp(range_m, spec_.range_min_m, spec_.range_max_m);
}

Encoders::Encoders(const config::BodySpec& body, const config::EncoderSpec& spec,
                   std::optional<Rng> noise)
    : spec_(spec), noise_(std::move(noise)) {
  ticks_per_m_ = body.ticks_per_rev / (std::numbers::pi * body.wheel_diameter_m);
  if (noise_) {
    for (double& scale : scale_) scale = 1.0 + noise_->normal(0.0, spec.scale_error_sigma);
  }
}

void Encoders::advance(double left_m, double right_m) {
  const double travel_m[2] = {left_m, right_m};
  for (int w = 0; w < 2; ++w) {
    const double slip = noise_ ? 1.0 + noise_->normal(0.0, spec_.slip_sigma) : 1.0;
    ticks_[w] += travel_m[w] * ticks_per_m_ * scale_[w] * slip;
  }
}

robot::EncoderReading Encoders::reading(double stamp_s) const {
  return {stamp_s, static_cast<std::int64_t>(std::floor(ticks_[0] + kTickEpsilon)),
          static_cast<std::int64_t>(std::floor(ticks_[1] + kTickEpsilon))};
}

}  // namespace dcabot::sim
