#pragma once
// What the sensors read, as the model of normal predicts it
// (robot.pamp.source normal_model; classify/normal_model.hpp): laser ranges
// at a few angles across the camera's field and the pink area, each 0..1.
// Made here for the controller and for `dcabot train --normal` alike.
#include <vector>

#include "dcabot/classify/normal_model.hpp"
#include "dcabot/config/spec.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

/// The features of a configuration: 5 beams over the camera's field
/// (sensors.camera.hfov_deg / 2 each side), the laser's range_max_m, and the
/// pink area at which the vision PAMP reaches 100 (100 / robot.vision.pamp_scale;
/// the whole image when the scale is 0).
classify::NormalFeatures normal_features(const config::Config& config);

/// The reading of one cycle: for beam j of f.beams, at angle -fov + 2 fov j / (beams - 1)
/// (0 for one beam), the scan's nearest beam's range / f.range_max_m clipped to 0..1
/// (1 where the scan has no beam or no finite range); then min(area_px / f.area_full_px, 1).
std::vector<double> normal_reading(const classify::NormalFeatures& f, const LaserScan& scan,
                                   double area_px);

/// The RMS error between the cycle's reading and the model's prediction at `believed`.
double normal_error_at(const classify::NormalModel& model, const config::Pose2& believed,
                       const LaserScan& scan, double area_px);

}  // namespace dcabot::robot
