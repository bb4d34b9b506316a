// Behaviour aria_wander on the simulated P3-DX of the default pen (the
// experiment's world, no camera): its commands go through the simulated
// firmware (HEAD held by the heading controller, ramped speeds), as on a real
// robot. It must cruise at 400 mm/s, turn at walls, and never touch one.
#include <gtest/gtest.h>

#include <cmath>

#include "dcabot/config/load.hpp"
#include "dcabot/robot/controller.hpp"
#include "dcabot/sim/sim_device.hpp"

namespace dcabot {
namespace {

config::Config aria_config(double duration_s) {
  config::Config c = config::load_config(DCABOT_SOURCE_DIR "/experiments.yaml",
                                         {"robot.controller.behaviour=aria_wander",
                                          "experiment.duration_s=" + std::to_string(duration_s)});
  return c;
}

struct LoopStats {
  int cycles{0};
  int collisions{0};
  int stalled_cycles{0};
  int cruising_cycles{0};  ///< measured speed within 5 mm/s of 400
  int turning_cycles{0};   ///< a heading change was asked
  double min_clearance_m{1e9};
};

LoopStats run_loop(const config::Config& c) {
  sim::SimDevice device(c, 7, {.camera = false});
  robot::Controller controller(c, 11, 13);
  device.activate();
  LoopStats s;
  const int cycles =
      static_cast<int>(std::lround(c.experiment.duration_s * c.robot.controller.rate_hz));
  for (int i = 0; i < cycles; ++i) {
    const robot::SensorFrame frame = device.read();
    const robot::CycleRecord r = controller.step(frame);
    device.write(r.command);
    ++s.cycles;
    s.stalled_cycles += frame.stalled ? 1 : 0;
    s.cruising_cycles += std::abs(r.v_mps - 0.4) < 0.005 ? 1 : 0;
    s.turning_cycles += r.command.heading_change_deg ? 1 : 0;
    if (frame.laser)
      for (float range : frame.laser->range_m)
        s.min_clearance_m = std::min(s.min_clearance_m, double(range));
  }
  s.collisions = device.collision_count();
  return s;
}

TEST(AriaWanderLoop, SixHundredSecondsInTheDefaultPenWithoutTouchingAWall) {
  const LoopStats s = run_loop(aria_config(600));
  EXPECT_EQ(s.cycles, 6000);
  EXPECT_EQ(s.collisions, 0);
  EXPECT_EQ(s.stalled_cycles, 0);
  EXPECT_GT(s.cruising_cycles, 600);  // long stretches at ConstantVelocity's 400 mm/s
  EXPECT_GT(s.turning_cycles, 300);   // and AvoidFront's turns at the walls
}

}  // namespace
}  // namespace dcabot
