// The whole controller on scripted frames: obstacles, DCA cycles, determinism.
#include "dcabot/robot/controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "dcabot/common/error.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "dcabot/robot_io/scripted_device.hpp"
#include "vision_fixture.hpp"

namespace dcabot::robot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

config::Config test_config() {
  config::Config config;
  config.scenario.start = {1.5, 0.4, 90.0};
  config.dca.migration_median = 15.0;
  return config;
}

Controller make_controller(const config::Config& config, std::uint64_t behaviour_seed = 1,
                           std::uint64_t dca_seed = 2) {
  return Controller(config, Vision(config.robot.vision, test::pink_training_bgr()), behaviour_seed,
                    dca_seed);
}

LaserScan scan_with(double stamp_s, double ahead_m) {
  LaserScan scan{stamp_s, -90 * kDeg, 1 * kDeg, 8.0, std::vector<float>(181, 8.0F)};
  for (int a = -5; a <= 5; ++a)
    scan.range_m[static_cast<std::size_t>(90 + a)] = static_cast<float>(ahead_m);
  return scan;
}

// k-th frame of a robot creeping forward at ~0.1 m/s past a wall 0.7 m ahead,
// a pink object in view every other frame, sonar ring firing one per frame.
SensorFrame frame_at(int k) {
  SensorFrame f;
  f.stamp_s = 0.1 * k;
  const auto ticks = static_cast<std::int64_t>(313 * k);  // 313 ticks ~ 1 cm
  f.encoders = EncoderReading{f.stamp_s, ticks, ticks + (k % 7)};
  f.laser = scan_with(f.stamp_s, 0.7);
  f.sonar = {{f.stamp_s, k % 16, k % 16 == 3 ? 0.5 : 5.0}};
  if (k % 2 == 0) {
    f.camera = test::disc_image({{160, 140, 12 + k % 10}});
    f.camera->stamp_s = f.stamp_s;
  }
  return f;
}

TEST(Controller, ObstacleAheadOnLaserMakesAvoidWin) {
  const config::Config config = test_config();
  Controller controller = make_controller(config);
  SensorFrame frame;
  frame.laser = scan_with(0.0, 0.5);  // 0.5 + 0.02 mount - 0.25 body = 0.27 m clearance
  const CycleRecord r = controller.step(frame);
  EXPECT_EQ(r.behaviour, BehaviourId::avoid);
  EXPECT_LT(r.command.v_mps, config.robot.controller.cruise_speed_mps);
  EXPECT_NEAR(std::abs(r.command.omega_radps), 45 * kDeg, 1e-12);
  EXPECT_NEAR(r.safe, 90.0 - 40.0 * 200.0 / 300.0, 1e-4);  // LUT(500 mm)
}

TEST(Controller, ObstacleOnlySonarSeesStillTriggersAvoid) {
  const config::Config config = test_config();  // the controller refers to it
  Controller controller = make_controller(config);
  SensorFrame frame;
  frame.laser = scan_with(0.0, 8.0);  // the laser plane passes over cylinder A
  frame.sonar = {{0.0, 3, 0.35}, {0.0, 4, 0.35}};
  const CycleRecord r = controller.step(frame);
  EXPECT_EQ(r.behaviour, BehaviourId::avoid);
  EXPECT_EQ(r.safe, 0.0);
  EXPECT_NEAR(r.danger, 90.0 - 40.0 * 50.0 / 300.0, 1e-9);  // LUT(350 mm)
}

TEST(Controller, ClearViewWanders) {
  const config::Config config = test_config();  // the controller refers to it
  Controller controller = make_controller(config);
  SensorFrame frame;
  frame.laser = scan_with(0.0, 8.0);
  const CycleRecord r = controller.step(frame);
  EXPECT_EQ(r.behaviour, BehaviourId::wander);
  EXPECT_EQ(r.command.v_mps, 0.3);
}

TEST(Controller, OneDcaCycleAndRecordPerStep) {
  const config::Config config = test_config();
  Controller controller = make_controller(config);
  std::vector<CycleRecord> records;
  std::size_t presented = 0;
  for (int k = 0; k < 60; ++k) {
    records.push_back(controller.step(frame_at(k)));
    presented += records.back().presentations.size();
  }
  for (std::size_t k = 0; k < records.size(); ++k) {
    const CycleRecord& r = records[k];
    EXPECT_EQ(r.cycle, k);
    EXPECT_DOUBLE_EQ(r.t_s, 0.1 * static_cast<double>(k));
    // Every presentation carries an antigen that entered in an earlier or this cycle.
    for (const dca::Presentation& p : r.presentations) {
      ASSERT_LE(p.origin, r.cycle);
      EXPECT_EQ(p.antigen, records[p.origin].antigen);
      EXPECT_DOUBLE_EQ(p.t_s, r.t_s);
    }
    EXPECT_EQ(r.antigen, antigen_id(config.robot.antigen, r.x_m, r.y_m, r.heading_deg));
    EXPECT_GT(r.pamp, 0.0);  // held between camera frames
    EXPECT_GT(r.safe, 0.0);  // the wall at 0.7 m
  }
  EXPECT_EQ(records[0].copies, 102);  // standing still in the first cycle
  EXPECT_LT(records[10].copies, 102);
  EXPECT_NEAR(records[10].v_mps, 313 * std::numbers::pi * 0.195 / 19150 / 0.1, 0.01);
  EXPECT_GT(presented, 0U);
}

TEST(Controller, SameSeedsSameRecords) {
  const config::Config config = test_config();
  Controller a = make_controller(config, 5, 6), b = make_controller(config, 5, 6);
  Controller other_dca = make_controller(config, 5, 7);
  std::size_t differing = 0;
  for (int k = 0; k < 80; ++k) {
    const SensorFrame frame = frame_at(k);
    const CycleRecord ra = a.step(frame), rb = b.step(frame);
    const CycleRecord other = other_dca.step(frame);
    EXPECT_EQ(ra.command, rb.command);
    EXPECT_EQ(ra.antigen, rb.antigen);
    EXPECT_EQ(ra.copies, rb.copies);
    EXPECT_EQ(ra.pamp, rb.pamp);
    ASSERT_EQ(ra.presentations.size(), rb.presentations.size());
    for (std::size_t i = 0; i < ra.presentations.size(); ++i) {
      EXPECT_EQ(ra.presentations[i].cell, rb.presentations[i].cell);
      EXPECT_EQ(ra.presentations[i].origin, rb.presentations[i].origin);
      EXPECT_EQ(ra.presentations[i].context, rb.presentations[i].context);
    }
    if (ra.presentations.size() != other.presentations.size()) ++differing;
  }
  EXPECT_GT(differing, 0U);  // the DCA seed matters
}

TEST(Controller, RecoversWhenForwardCommandsDoNotMoveTheWheels) {
  const config::Config config = test_config();  // the controller refers to it
  Controller controller = make_controller(config);
  std::vector<BehaviourId> winners;
  for (int k = 0; k < 60; ++k) {  // wheels blocked: encoders never change
    SensorFrame frame;
    frame.stamp_s = 0.1 * k;
    frame.encoders = EncoderReading{frame.stamp_s, 1000, 1000};
    frame.laser = scan_with(frame.stamp_s, 8.0);
    const CycleRecord r = controller.step(frame);
    winners.push_back(r.behaviour);
    if (winners.back() == BehaviourId::recovery) {
      EXPECT_EQ(r.command.v_mps, 0.0);
      EXPECT_NE(r.command.omega_radps, 0.0);
    }
  }
  EXPECT_EQ(winners.front(), BehaviourId::wander);
  const auto first = std::find(winners.begin(), winners.end(), BehaviourId::recovery);
  ASSERT_NE(first, winners.end());
  EXPECT_LE(first - winners.begin(), 12);  // after about stuck_s = 1 s of not moving
  // Still blocked after the turn (the turn did not move the wheels either): again.
  int episodes = 0;
  for (std::size_t k = 1; k < winners.size(); ++k)
    episodes += winners[k] == BehaviourId::recovery && winners[k - 1] != BehaviourId::recovery;
  EXPECT_GE(episodes, 2);
}

TEST(Controller, MissingTrainingImageIsInputError) {
  config::Config config = test_config();
  config.robot.vision.training_image = "/nonexistent/pink_training.png";
  EXPECT_THROW(Controller(config, 1, 2), InputError);
}

TEST(ScriptedDevice, ReplaysFramesAndRecordsCommands) {
  ScriptedDevice device({frame_at(0), frame_at(1)});
  const config::Config config = test_config();  // the controller refers to it
  Controller controller = make_controller(config);
  device.activate();
  EXPECT_TRUE(device.active());
  CycleRecord last;
  while (!device.done()) {
    last = controller.step(device.read());
    device.write(last.command);
  }
  EXPECT_THROW(device.read(), std::out_of_range);
  ASSERT_EQ(device.commands().size(), 2U);
  EXPECT_EQ(device.commands()[1], last.command);
  EXPECT_EQ(last.t_s, 0.1);
  device.deactivate();
  EXPECT_FALSE(device.active());
  EXPECT_TRUE(device.deactivated());
}

}  // namespace
}  // namespace dcabot::robot
