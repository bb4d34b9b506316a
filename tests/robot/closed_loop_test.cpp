// The controller closing the loop with an analytic kinematic world (no
// physics): a 3 m pen, a tall cylinder the laser sees and a short one only the
// sonar sees. The robot must keep moving without touching anything.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "dcabot/robot/controller.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "pen_world.hpp"
#include "vision_fixture.hpp"

namespace dcabot::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPen_m = 3.0;

struct Circle {
  double x_m, y_m, r_m;
  bool tall;  ///< reaches the laser plane
};
const Circle kShortA{0.9, 2.1, 0.1, false};
const Circle kTallB{2.1, 0.9, 0.1, true};

double ray_to_walls(double x, double y, double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = 1e9;
  if (dx > 1e-12) t = std::min(t, (kPen_m - x) / dx);
  if (dx < -1e-12) t = std::min(t, -x / dx);
  if (dy > 1e-12) t = std::min(t, (kPen_m - y) / dy);
  if (dy < -1e-12) t = std::min(t, -y / dy);
  return t;
}

double ray_to_circle(double x, double y, double a, const Circle& c) {
  const double dx = std::cos(a), dy = std::sin(a);
  const double ox = x - c.x_m, oy = y - c.y_m;
  const double b = ox * dx + oy * dy;
  const double disc = b * b - (ox * ox + oy * oy - c.r_m * c.r_m);
  if (disc < 0) return 1e9;
  const double t = -b - std::sqrt(disc);
  return t > 0 ? t : 1e9;
}

double cast(double x, double y, double a, bool laser) {
  double t = ray_to_walls(x, y, a);
  for (const Circle& c : {kShortA, kTallB})
    if (c.tall || !laser) t = std::min(t, ray_to_circle(x, y, a, c));
  return t;
}

struct World {
  double x{1.5}, y{0.4}, th{kPi / 2};
  double left_m{0}, right_m{0};  ///< cumulative wheel travel

  SensorFrame sense(double t_s, const config::Config& config) const {
    SensorFrame f;
    f.stamp_s = t_s;
    const double per_tick =
        kPi * config.robot.body.wheel_diameter_m / config.robot.body.ticks_per_rev;
    f.encoders =
        EncoderReading{t_s, std::llround(left_m / per_tick), std::llround(right_m / per_tick)};
    LaserScan scan{t_s, -kPi / 2, kPi / 180, 8.0, std::vector<float>(181)};
    const double lx = x + 0.02 * std::cos(th), ly = y + 0.02 * std::sin(th);
    for (int i = 0; i < 181; ++i)
      scan.range_m[static_cast<std::size_t>(i)] = static_cast<float>(
          std::min(8.0, cast(lx, ly, th + scan.angle_min_rad + i * kPi / 180, true)));
    f.laser = scan;
    const auto& ring = config.sensors.sonar.transducers;
    for (std::size_t i = 0; i < ring.size();
         ++i) {  // whole ring each cycle; a 30 deg cone of 7 rays
      const double sx = x + ring[i].x_m * std::cos(th) - ring[i].y_m * std::sin(th);
      const double sy = y + ring[i].x_m * std::sin(th) + ring[i].y_m * std::cos(th);
      double r = 5.0;
      for (int k = -3; k <= 3; ++k)
        r = std::min(r, cast(sx, sy, th + (ring[i].heading_deg + 5.0 * k) * kPi / 180, false));
      f.sonar.push_back({t_s, static_cast<int>(i), std::max(0.1, r)});
    }
    return f;
  }

  void drive(const DriveCommand& c, double dt, double base_m) {
    left_m += (c.v_mps - c.omega_radps * base_m / 2) * dt;
    right_m += (c.v_mps + c.omega_radps * base_m / 2) * dt;
    const double mid = th + 0.5 * c.omega_radps * dt;
    x += c.v_mps * dt * std::cos(mid);
    y += c.v_mps * dt * std::sin(mid);
    th += c.omega_radps * dt;
  }
};

class ClosedLoop : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ClosedLoop, WandersTheKinematicPenWithoutTouchingAnything) {
  config::Config config;
  config.scenario.start = {1.5, 0.4, 90.0};
  Controller controller(config, Vision(config.robot.vision, test::pink_training_bgr()), GetParam(),
                        4);
  World world;
  double wall_min = 1e9, a_min = 1e9, b_min = 1e9, path_m = 0;
  std::set<std::pair<int, int>> squares;
  std::set<BehaviourId> winners;
  const int steps = 1200;  // 120 s at 10 Hz (600 s runs were checked by hand too)
  for (int k = 0; k < steps; ++k) {
    const CycleRecord r = controller.step(world.sense(0.1 * k, config));
    const DriveCommand c = r.command;
    winners.insert(r.behaviour);
    world.drive(c, 0.1, config.robot.body.wheel_base_m);
    path_m += std::abs(c.v_mps) * 0.1;
    wall_min = std::min({wall_min, world.x, world.y, kPen_m - world.x, kPen_m - world.y});
    a_min = std::min(a_min, std::hypot(world.x - kShortA.x_m, world.y - kShortA.y_m) - kShortA.r_m);
    b_min = std::min(b_min, std::hypot(world.x - kTallB.x_m, world.y - kTallB.y_m) - kTallB.r_m);
    squares.insert({static_cast<int>(world.x / 0.3), static_cast<int>(world.y / 0.3)});
  }
  const double half_width_m = config.robot.body.width_m / 2;  // 0.2125: the body's narrowest extent
  EXPECT_GT(wall_min, half_width_m);
  EXPECT_GT(a_min, half_width_m);  // the short cylinder: sonar only
  EXPECT_GT(b_min, half_width_m);
  EXPECT_GT(path_m, 15.0);         // at least 40% of cruise on average
  EXPECT_GE(squares.size(), 20U);  // of the pen's 100
  EXPECT_TRUE(winners.count(BehaviourId::wander));
  EXPECT_TRUE(winners.count(BehaviourId::avoid));
}

INSTANTIATE_TEST_SUITE_P(BehaviourSeeds, ClosedLoop, ::testing::Values(3U, 5U, 9U));

TEST(ClosedLoopCoverage, ReachesItsGoalsInTheKinematicPenWithoutTouchingAnything) {
  config::Config config;
  config.scenario = test::default_pen();  // the map: the kinematic world's pen and cylinders
  config.patrol.route = config::Route::coverage;
  Controller controller(config, Vision(config.robot.vision, test::pink_training_bgr()), 3, 4);
  World world;
  double closest_m = 1e9;
  std::set<BehaviourId> winners;
  std::set<std::pair<int, int>> goals, reached;
  for (int k = 0; k < 600; ++k) {  // 60 s at 10 Hz
    const CycleRecord r = controller.step(world.sense(0.1 * k, config));
    winners.insert(r.behaviour);
    world.drive(r.command, 0.1, config.robot.body.wheel_base_m);
    closest_m = std::min({closest_m, world.x, world.y, kPen_m - world.x, kPen_m - world.y,
                          std::hypot(world.x - kShortA.x_m, world.y - kShortA.y_m) - kShortA.r_m,
                          std::hypot(world.x - kTallB.x_m, world.y - kTallB.y_m) - kTallB.r_m});
    const auto& goal = controller.coverage()->goal();
    if (!goal) continue;
    goals.insert({goal->square_x, goal->square_y});
    // Truly in the goal's square and near its point (odometry is exact here but for ticks).
    const AntigenCell here = antigen_cell(config.robot.antigen, world.x, world.y, 0);
    if (here.square_x == goal->square_x && here.square_y == goal->square_y &&
        std::hypot(world.x - goal->point.x_m, world.y - goal->point.y_m) < 0.16)
      reached.insert({goal->square_x, goal->square_y});
  }
  EXPECT_TRUE(winners.count(BehaviourId::route));
  EXPECT_FALSE(winners.count(BehaviourId::wander));
  EXPECT_GE(controller.coverage()->goals_reached(), 5);
  EXPECT_GE(reached.size(), 5U);
  EXPECT_GE(goals.size(), reached.size());
  EXPECT_GT(closest_m, swept_radius_m(config.robot.body) - 0.05);
}

}  // namespace
}  // namespace dcabot::robot
