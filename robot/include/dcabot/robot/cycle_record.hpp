#pragma once
// A control cycle's record, built in one place for the controller, a replay
// and training alike: from what the cycle sensed, the PAMP (the image's pink
// area x robot.vision.pamp_scale, or with robot.pamp.source normal_model the
// prediction error of the model of normal x robot.pamp.error_scale), the antigen of the believed
// pose (robot.antigen) and its copies from the motion (equation 2).
#include <cstdint>
#include <optional>
#include <vector>

#include "dcabot/config/spec.hpp"
#include "dcabot/dca/dca.hpp"
#include "dcabot/robot/behaviours.hpp"
#include "dcabot/robot_io/device.hpp"

namespace dcabot::robot {

/// Everything one control cycle sensed, decided and classified.
struct CycleRecord {
  std::uint64_t cycle{0};  ///< 0-based index, also the DCA origin tag of its antigen
  double t_s{0};           ///< frame time
  double pamp{0};          ///< 0..100, held between camera images
  double danger{0};        ///< 0..100
  double safe{0};          ///< 0..100
  double area_px{0};       ///< largest pink region of the latest image
  double v_mps{0};         ///< measured (encoders or firmware odometry)
  double omega_radps{0};   ///< measured
  int copies{0};           ///< equation 2
  dca::AntigenType antigen{0};
  double x_m{0};  ///< dead-reckoned pose, pen frame
  double y_m{0};
  double heading_deg{0};  ///< [0, 360)
  double est_x_m{0};      ///< the believed pose (robot.localisation; the antigen's), pen frame
  double est_y_m{0};
  double est_heading_deg{0};                     ///< [0, 360)
  DriveCommand command{};                        ///< what the robot is to drive
  BehaviourId behaviour{BehaviourId::none};      ///< the layer that won
  std::vector<dca::Presentation> presentations;  ///< made in this cycle
};

/// What a cycle sensed, before anything is derived from it.
struct Sensed {
  std::uint64_t cycle{0};         ///< 0-based index
  double t_s{0};                  ///< frame time, s
  double area_px{0};              ///< largest pink region of the latest image, px
  double danger{0};               ///< 0..100
  double safe{0};                 ///< 0..100
  double v_mps{0};                ///< measured translational velocity, m/s
  double omega_radps{0};          ///< measured rotational velocity, rad/s
  config::Pose2 dead_reckoned{};  ///< pen frame, heading [0, 360)
  config::Pose2 believed{};       ///< the localiser's estimate (the antigen's pose)
  /// robot.pamp.source normal_model: the RMS error of the cycle's reading
  /// against the model's prediction at the believed pose (robot/normal.hpp), 0..1.
  double normal_error{0};
  /// A stream replay of a normal_model run: the PAMP as recorded (stream.bin
  /// holds no laser ranges to compute it again), the schedule already applied.
  std::optional<double> recorded_pamp{};
};

/// PAMP from an area: area_px * scale, clipped to 0..100.
double pamp_from_area(double area_px, double pamp_scale);

/// PAMP from the model of normal's error: error * scale, clipped to 0..100.
double pamp_from_error(double error, double error_scale);

/// The record of a cycle that sensed `s`: its PAMP, antigen and copies
/// derived; no command, behaviour none and no presentations yet.
CycleRecord cycle_record(const config::RobotSpec& robot, const Sensed& s);

}  // namespace dcabot::robot
