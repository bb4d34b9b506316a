#pragma once
// Robot-to-client ARCOS messages, encode (server side) and decode (client side):
// the SYNC2 reply, the standard SIP, the CONFIG reply 0x20, laser packets 0x60/0x61.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dcabot/motion/arcos_motion.hpp"
#include "dcabot/p3dx/arcos_codec.hpp"

namespace dcabot::p3dx {

struct Sync2Reply {
  std::string name{"dcabot"};
  std::string robot_class{"Pioneer"};
  std::string subclass{"p3dx-sh"};
  bool operator==(const Sync2Reply&) const = default;
};
Packet encode_sync2_reply(const Sync2Reply& reply);
std::optional<Sync2Reply> decode_sync2_reply(const Packet& packet);

struct SonarReading {
  int index{0};      ///< transducer number, 0-based
  int range_raw{0};  ///< sonar units: mm = range_raw x RangeConvFactor; 0 = no echo
  bool operator==(const SonarReading&) const = default;
};

/// Flag bits of the SIP.
inline constexpr unsigned kFlagMotorsOn = 0x0001;
inline constexpr unsigned kFlagSonarArrays = 0x001E;
inline constexpr unsigned kFlagEstop = 0x0020;
inline constexpr unsigned kStallLeft = 0x0001;
inline constexpr unsigned kStallRight = 0x0100;
inline constexpr int kThUnitsPerRev = 4096;

/// The standard SIP, field for field, in the robot's own units (RobotModel
/// converts them: the factors differ by model).
struct Sip {
  bool moving{false};         ///< id 0x33 instead of 0x32
  int x_raw{0};               ///< distance units (x DistConvFactor = mm), 15 bits, wraps mod 0x8000
  int y_raw{0};               ///< distance units, 15 bits, wraps mod 0x8000
  int th_raw{0};              ///< 4096 units per revolution (AngleConvFactor), -2048..2047
  int left_vel_raw{0};        ///< velocity units (x VelConvFactor = mm/s)
  int right_vel_raw{0};       ///< velocity units
  int battery_dv{130};        ///< 0.1 V
  unsigned stall_bumpers{0};  ///< bit0 left stall, bit8 right stall
  int control{0};
  unsigned flags{0};  ///< bit0 motors on, bits1-4 sonar arrays, bit5 e-stop
  int compass{0};     ///< 2 deg units
  std::vector<SonarReading> sonar;
  Bytes optional_tail;  ///< any optional trailing fields, kept raw
  bool operator==(const Sip&) const = default;
};
/// Encodes at most the sonar readings that fit one packet.
Packet encode_sip(const Sip& sip);
std::optional<Sip> decode_sip(const Packet& packet);

/// CONFIG reply 0x20: the fields dcabot uses; the rest are encoded as zero.
struct ConfigReply {
  std::string type{"Pioneer"};
  std::string subtype{"p3dx-sh"};
  std::string serial{"SIM"};  ///< "SIM" marks a simulator
  int rot_vel_top_degps{500};
  int trans_vel_top_mmps{2200};
  int rot_accel_top{300};
  int trans_accel_top{1000};
  int pwm_max{1000};
  std::string name{"dcabot"};
  int sip_cycle_ms{100};
  int host_baud_code{2};  ///< 0=9600 .. 2=38400 .. 4=115200
  int aux_baud_code{0};
  int watchdog_ms{2000};
  // The current limits: the motion control's defaults (SETV, SETRV, SETA, SETRA change them).
  int rot_vel_max_degps{static_cast<int>(motion::Limits{}.rot_vel_max_dps)};
  int trans_vel_max_mmps{static_cast<int>(motion::Limits{}.trans_vel_max_mmps)};
  int rot_accel_degps2{static_cast<int>(motion::Limits{}.rot_accel_dps2)};
  int rot_decel_degps2{static_cast<int>(motion::Limits{}.rot_decel_dps2)};
  int trans_accel_mmps2{static_cast<int>(motion::Limits{}.trans_accel_mmps2)};
  int trans_decel_mmps2{static_cast<int>(motion::Limits{}.trans_decel_mmps2)};
  int ticks_mm{128};
  std::string firmware{"dcabot-sim"};
  bool operator==(const ConfigReply&) const = default;
};
Packet encode_config_reply(const ConfigReply& reply);
std::optional<ConfigReply> decode_config_reply(const Packet& packet);
inline bool is_simulator(const ConfigReply& reply) { return reply.serial == "SIM"; }

/// One laser packet (0x60 with pose, 0x61 extended with reflectance).
struct LaserPacket {
  bool extended{false};
  int x_raw{0}, y_raw{0}, th_raw{0};  ///< robot pose (0x60 only), SIP units
  int total{0};                       ///< readings in the whole scan
  int first_index{0};                 ///< index of this packet's first reading
  std::vector<int> range_mm;
  std::vector<int> reflectance;  ///< 0x61 only, one per range
  bool operator==(const LaserPacket&) const = default;
};
inline constexpr int kLaserReadingsPerPacket = 32;
Packet encode_laser(const LaserPacket& laser);
std::optional<LaserPacket> decode_laser(const Packet& packet);
/// Split a whole scan into packets of at most 32 readings.
std::vector<Packet> encode_laser_scan(const std::vector<int>& range_mm, bool extended, int x_raw,
                                      int y_raw, int th_raw);

}  // namespace dcabot::p3dx
