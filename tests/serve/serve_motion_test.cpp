// `dcabot serve` as a P3-DX: the project's ARCOS client sends motion commands
// to the served robot, which must move as the firmware's motion control says
// (hand-computed: SETRA 100 deg/s^2 and SETA 300 mm/s^2 by default). Served
// in real time, so each test takes a few seconds.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "dcabot/config/load.hpp"
#include "dcabot/p3dx/arcos_client.hpp"
#include "dcabot/serve/serve.hpp"

namespace dcabot::serve {
namespace {

using Clock = std::chrono::steady_clock;

double angle_diff_deg(double a, double b) { return std::remainder(a - b, 360.0); }

/// The default pen served on free ports, no camera, the robot at (1.5, 0.4) facing 90 deg.
class Served {
 public:
  Served() : config_(config::load_config(DCABOT_SOURCE_DIR "/experiments.yaml")) {
    ServeOptions options;
    options.arcos_port = 0;
    options.camera_port = -1;
    options.status_period_s = 0.1;
    ServeCallbacks callbacks;
    std::atomic<int> port{0};
    callbacks.on_ready = [&port](int arcos, int) { port = arcos; };
    callbacks.on_status = [this](const ServeStatus& s) {
      std::lock_guard lock(mutex_);
      status_ = s;
    };
    thread_ =
        std::thread([this, options, callbacks] { serve(config_, options, stop_, callbacks); });
    while (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    p3dx::ClientOptions client;
    client.motion_refresh_s = 1e9;  // the test's commands alone, no VEL/RVEL refresh
    client_ =
        std::make_unique<p3dx::ArcosClient>(p3dx::connect_tcp("127.0.0.1", port, 1.0), client);
    client_->connect();
    client_->enable_motors();
    client_->service(0.2);  // sends the first VEL 0 / RVEL 0
  }
  ~Served() {
    client_->disconnect();
    stop_ = true;
    thread_.join();
  }
  p3dx::ArcosClient& client() { return *client_; }
  ServeStatus status() {
    std::lock_guard lock(mutex_);
    return status_;
  }
  /// Services the link until pred(status) or timeout_s; the seconds it took.
  template <class Pred>
  double until(Pred pred, double timeout_s) {
    const auto start = Clock::now();
    for (;;) {
      const double s = std::chrono::duration<double>(Clock::now() - start).count();
      if (pred(status()) || s > timeout_s) return s;
      client_->service(0.02);
    }
  }
  void wait(double s) {
    until([](const ServeStatus&) { return false; }, s);
  }

 private:
  config::Config config_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  ServeStatus status_{};
  std::unique_ptr<p3dx::ArcosClient> client_;
};

TEST(ServeMotion, Head0FromHeading90TurnsOnTheFirmwaresProfile) {
  Served robot;
  ASSERT_NEAR(robot.status().true_pose.heading_deg, 90, 0.5);
  robot.client().send_command(p3dx::cmd::head, 0);
  // 90 deg at 100 deg/s^2 up and down: 1.90 s (real time, so with slack).
  const double took_s = robot.until(
      [](const ServeStatus& s) { return std::abs(angle_diff_deg(s.true_pose.heading_deg, 0)) < 2; },
      5.0);
  EXPECT_GT(took_s, 1.5);
  EXPECT_LT(took_s, 2.8);
  robot.wait(1.0);  // and it holds there
  EXPECT_NEAR(angle_diff_deg(robot.status().true_pose.heading_deg, 0), 0, 1.0);
  EXPECT_NEAR(robot.status().true_pose.x_m, 1.5, 0.01);  // in place
}

TEST(ServeMotion, DheadTurnsRelativeAndRotateSpinsAtItsRate) {
  Served robot;
  robot.client().send_command(p3dx::cmd::dhead, 45);  // 90 -> 135 in 2 sqrt(45/100) = 1.34 s
  const double took_s = robot.until(
      [](const ServeStatus& s) { return std::abs(s.true_pose.heading_deg - 135) < 2; }, 4.0);
  EXPECT_GT(took_s, 0.9);
  EXPECT_LT(took_s, 2.2);
  robot.wait(0.5);
  EXPECT_NEAR(robot.status().true_pose.heading_deg, 135, 1.0);
  robot.client().send_command(p3dx::cmd::rotate, -20);  // reached in 0.2 s
  robot.wait(1.0);
  EXPECT_NEAR(robot.status().omega_radps * 180 / std::numbers::pi, -20, 2.0);
  robot.client().send_command(p3dx::cmd::stop, 0);
  robot.wait(0.6);
  EXPECT_NEAR(robot.status().omega_radps, 0, 1e-3);
}

TEST(ServeMotion, Move500EndsAtItsDistanceAfterATriangularProfile) {
  Served robot;
  const double y0 = robot.status().true_pose.y_m;
  robot.client().send_command(p3dx::cmd::move, 500);  // facing +y; 2.58 s at 300 mm/s^2
  robot.wait(1.29);
  const ServeStatus half = robot.status();
  EXPECT_NEAR(half.v_mps, 0.387, 0.06);  // the peak, half way
  EXPECT_NEAR(half.true_pose.y_m - y0, 0.25, 0.06);
  robot.wait(2.0);
  EXPECT_NEAR(robot.status().true_pose.y_m - y0, 0.5, 0.01);
  EXPECT_NEAR(robot.status().v_mps, 0, 1e-3);
}

TEST(ServeMotion, VelRampsUnderSetaAndStopsUnderItsDecel) {
  Served robot;
  robot.client().send_command(p3dx::cmd::seta, 200);  // 200 mm/s^2: 400 mm/s after 2 s
  robot.client().send_command(p3dx::cmd::vel, 400);
  robot.wait(1.0);
  EXPECT_NEAR(robot.status().v_mps, 0.2, 0.04);
  robot.wait(1.5);
  EXPECT_NEAR(robot.status().v_mps, 0.4, 0.01);
  robot.client().send_command(p3dx::cmd::seta, -400);  // brake 400 mm/s^2: 1 s, 0.2 m
  const double y0 = robot.status().true_pose.y_m;
  robot.client().send_command(p3dx::cmd::stop, 0);
  robot.wait(1.5);
  EXPECT_NEAR(robot.status().v_mps, 0, 1e-3);
  EXPECT_NEAR(robot.status().true_pose.y_m - y0, 0.2, 0.05);
}

// What Aria's wander sends (ArRobot's state reflection of its actions): VEL
// 400 and RVEL 0 while clear, then, near the wall, each cycle HEAD to the
// heading now plus 15 deg with a slower VEL. The served robot must turn.
TEST(ServeMotion, AriaWanderCommandSequenceTurnsTheServedRobot) {
  Served robot;
  robot.client().send_command(p3dx::cmd::setv, 1500);
  robot.client().send_command(p3dx::cmd::setrv, 300);
  robot.client().send_command(p3dx::cmd::vel, 400);
  robot.client().send_command(p3dx::cmd::rvel, 0);
  const auto& model = *p3dx::find_robot_model(p3dx::kDefaultServedModel);
  double turned_deg = 0;
  for (int cycle = 0; cycle < 60; ++cycle) {  // 6 s of 100 ms cycles
    robot.client().service(0.1);
    const auto& sip = robot.client().latest_sip();
    ASSERT_TRUE(sip);
    const double th_deg = model.heading_rad(sip->th_raw) * 180 / std::numbers::pi;
    if (robot.status().true_pose.y_m > 1.4) {  // inside 450 mm... of a pretend wall: avoid
      robot.client().send_command(p3dx::cmd::vel, 150);
      robot.client().send_command(
          p3dx::cmd::head, static_cast<int>(std::lround(std::remainder(th_deg - 15, 360.0))));
    }
    turned_deg = angle_diff_deg(robot.status().true_pose.heading_deg, 90);
  }
  EXPECT_LT(turned_deg, -60);  // turned right, well past the first 15 deg setpoint
}

}  // namespace
}  // namespace dcabot::serve
