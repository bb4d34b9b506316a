#pragma once
// The Pioneer family, one row per SYNC2 subclass: the units of every SIP field
// and the body (ARCOS.md "Units differ by robot model"), and the conversions
// between SIP units and SI that the client and the server share.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace dcabot::p3dx {

struct RobotModel {
  std::string_view name;           ///< SYNC2 subclass, e.g. "p3dx-sh"
  double dist_conv_mm;             ///< DistConvFactor: mm per SIP x/y unit
  double vel_conv_mmps;            ///< VelConvFactor: mm/s per SIP wheel velocity unit
  double angle_conv_rad;           ///< AngleConvFactor: rad per SIP th unit
  double range_conv_mm;            ///< RangeConvFactor: mm per SIP sonar range unit
  int vel2_divisor_mmps;           ///< Vel2Divisor: mm/s per VEL2 wheel unit
  double radius_mm;                ///< swept radius turning in place
  double width_mm;                 ///< body width
  double length_mm;                ///< body length
  std::optional<double> front_mm;  ///< body ahead of the centre (not given for peoplebot-sh)
  int sonar_count;                 ///< transducers
  double laser_x_mm;               ///< laser mount ahead of the centre

  /// SIP x/y: metres -> the 15-bit field (wraps mod 0x8000 units).
  int position_raw(double pos_m) const;
  /// Metres between two 15-bit x/y fields (the shorter way round the wrap).
  double position_delta_m(int from_raw, int to_raw) const;
  /// SIP th (int16, wrapped to -half..half-1 of a revolution) <-> radians.
  int heading_raw(double heading_rad) const;
  double heading_rad(int th_raw) const { return th_raw * angle_conv_rad; }
  /// SIP wheel velocities.
  int velocity_raw(double mps) const;
  double velocity_mps(int raw) const { return raw * vel_conv_mmps / 1000.0; }
  /// SIP sonar ranges (0 stays 0: no echo).
  int range_raw(int range_mm) const;
  int range_mm(int raw) const;
};

/// Every model dcabot knows, in the order of ARCOS.md's table.
std::span<const RobotModel> robot_models();
/// The model of a SYNC2 subclass (case-insensitive); nullptr if unknown.
const RobotModel* find_robot_model(std::string_view subclass);
/// "p3dx, p3dx-sh, ..." for messages.
std::string robot_model_names();
/// The model `dcabot serve` emulates unless told otherwise.
inline constexpr std::string_view kDefaultServedModel = "p3dx-sh";

}  // namespace dcabot::p3dx
