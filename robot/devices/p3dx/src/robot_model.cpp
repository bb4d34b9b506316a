#include "dcabot/p3dx/robot_model.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>

namespace dcabot::p3dx {
namespace {

// The SIP heading has 4096 units per revolution on every model. Aria's
// parameter files print this as 0.00153 and its code defaults to 0.001534
// (as AMRISim does); 2 pi / 4096 = 0.0015339... is the value they both round.
constexpr double kAngleConv = 2.0 * std::numbers::pi / 4096.0;
constexpr int kVel2 = 20;
constexpr int kPositionModulus = 0x8000;  // x and y use 15 bits

// ARCOS.md's table; laser_x_mm is each model's LaserX in Aria's params/*.p
// (ARCOS.md gives 18 and 21 mm for p3dx and p3dx-sh).
constexpr std::array<RobotModel, 11> kModels{{
    {"p3dx", 0.485, 1.0, kAngleConv, 1.0, kVel2, 250, 425, 511, 210, 16, 18},
    {"p3dx-sh", 1.0, 1.0, kAngleConv, 1.0, kVel2, 250, 425, 511, 210, 16, 21},
    {"p3at", 0.465, 1.0, kAngleConv, 1.0, kVel2, 500, 505, 626, 313, 16, 160},
    {"p3at-sh", 1.0, 1.0, kAngleConv, 1.0, kVel2, 500, 505, 626, 313, 16, 125},
    {"p2dx", 0.84, 1.0, kAngleConv, 0.268, kVel2, 250, 425, 511, 210, 16, 17},
    {"p2de", 0.969, 1.0, kAngleConv, 0.268, kVel2, 250, 425, 511, 210, 16, 17},
    {"p2at", 1.32, 1.0, kAngleConv, 0.268, kVel2, 500, 505, 626, 313, 16, 160},
    {"peoplebot-sh", 1.0, 1.0, kAngleConv, 1.0, kVel2, 340, 425, 513, std::nullopt, 32, 21},
    {"amigo", 0.5083, 0.6154, kAngleConv, 1.0, kVel2, 180, 279, 330, 160, 8, 0},
    {"amigo-sh", 1.0, 1.0, kAngleConv, 1.0, kVel2, 180, 279, 330, 160, 8, 0},
    {"powerbot", 0.5813, 1.0, kAngleConv, 1.0, kVel2, 550, 680, 911, 369, 32, 251},
}};

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

long wrap(long value, long modulus) { return ((value % modulus) + modulus) % modulus; }

}  // namespace

int RobotModel::position_raw(double pos_m) const {
  return static_cast<int>(wrap(std::lround(pos_m * 1000.0 / dist_conv_mm), kPositionModulus));
}

double RobotModel::position_delta_m(int from_raw, int to_raw) const {
  long d = wrap(to_raw - from_raw, kPositionModulus);
  if (d >= kPositionModulus / 2) d -= kPositionModulus;
  return static_cast<double>(d) * dist_conv_mm / 1000.0;
}

int RobotModel::heading_raw(double heading_rad) const {
  const long per_rev = std::lround(2.0 * std::numbers::pi / angle_conv_rad);
  long value = wrap(std::lround(heading_rad / angle_conv_rad), per_rev);
  if (value >= per_rev / 2) value -= per_rev;
  return static_cast<int>(value);
}

int RobotModel::velocity_raw(double mps) const {
  return static_cast<int>(std::lround(mps * 1000.0 / vel_conv_mmps));
}

int RobotModel::range_raw(int range_mm) const {
  return static_cast<int>(std::lround(range_mm / range_conv_mm));
}

int RobotModel::range_mm(int raw) const {
  return static_cast<int>(std::lround(raw * range_conv_mm));
}

std::span<const RobotModel> robot_models() { return kModels; }

const RobotModel* find_robot_model(std::string_view subclass) {
  for (const RobotModel& m : kModels)
    if (same_name(m.name, subclass)) return &m;
  return nullptr;
}

std::string robot_model_names() {
  std::string out;
  for (const RobotModel& m : kModels) {
    if (!out.empty()) out += ", ";
    out += m.name;
  }
  return out;
}

}  // namespace dcabot::p3dx
