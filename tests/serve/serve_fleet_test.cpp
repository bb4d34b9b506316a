// `dcabot serve --robots 2`: two robots in one world, robot i on ARCOS port
// P + i. Two of the project's ARCOS clients each drive their own robot, and
// each robot moves as its own client commanded (MOVE 300 mm; HEAD 0 in place).
// Served in real time: a few seconds.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "dcabot/common/error.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/p3dx/arcos_client.hpp"
#include "dcabot/serve/serve.hpp"

namespace dcabot::serve {
namespace {

using Clock = std::chrono::steady_clock;

TEST(ServeFleet, TwoClientsOnConsecutivePortsEachDriveTheirOwnRobot) {
  const config::Config config = config::load_config(DCABOT_SOURCE_DIR "/experiments.yaml");
  ServeOptions options;
  options.robots = 2;
  options.arcos_port = 0;  // a free run of two ports
  options.camera_port = -1;
  options.status_period_s = 0.1;
  std::mutex mutex;
  ServeStatus status[2]{};
  int ports[2]{0, 0};
  config::Pose2 starts[2]{};
  std::atomic<bool> ready{false}, stop{false};
  ServeCallbacks callbacks;
  callbacks.on_robot_ready = [&](std::size_t i, int arcos, int camera, const config::Pose2& p) {
    EXPECT_EQ(camera, -1);
    std::lock_guard lock(mutex);
    ports[i] = arcos;
    starts[i] = p;
  };
  callbacks.on_ready = [&ready](int, int) { ready = true; };
  callbacks.on_status = [&](const ServeStatus& s) {
    std::lock_guard lock(mutex);
    status[s.robot] = s;
  };
  std::thread server([&] { serve(config, options, stop, callbacks); });
  while (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(ports[1], ports[0] + 1);
  // The scenario's start (1.5, 0.4) facing +y; robot 1 one spacing (0.6 m) to its left.
  EXPECT_EQ(starts[0].x_m, config.scenario.start.x_m);
  EXPECT_NEAR(starts[1].x_m, starts[0].x_m - (2 * config.robot.body.radius_m + 0.1), 1e-9);
  EXPECT_EQ(starts[1].y_m, starts[0].y_m);

  p3dx::ClientOptions client_options;
  client_options.motion_refresh_s = 1e9;  // the test's commands alone
  std::unique_ptr<p3dx::ArcosClient> clients[2];
  for (int i : {0, 1}) {
    clients[i] = std::make_unique<p3dx::ArcosClient>(p3dx::connect_tcp("127.0.0.1", ports[i], 1.0),
                                                     client_options);
    clients[i]->connect();
    clients[i]->enable_motors();
    clients[i]->service(0.1);
  }
  clients[0]->send_command(p3dx::cmd::move, 300);  // 300 mm ahead (+y)
  clients[1]->send_command(p3dx::cmd::head, 0);    // turn in place to face +x
  const auto until = Clock::now() + std::chrono::milliseconds(3500);
  while (Clock::now() < until) {
    for (auto& c : clients) c->service(0.02);
  }
  ServeStatus s[2];
  {
    std::lock_guard lock(mutex);
    s[0] = status[0];
    s[1] = status[1];
  }
  EXPECT_TRUE(s[0].client && s[1].client);
  EXPECT_EQ(s[0].stats.sessions, 1u);
  EXPECT_EQ(s[1].stats.sessions, 1u);
  // Robot 0 moved 0.3 m along +y, still facing it; robot 1 turned, where it stood.
  EXPECT_NEAR(s[0].true_pose.y_m - starts[0].y_m, 0.3, 0.01);
  EXPECT_NEAR(s[0].true_pose.x_m, starts[0].x_m, 0.01);
  EXPECT_NEAR(s[0].true_pose.heading_deg, 90, 1.0);
  EXPECT_NEAR(s[1].true_pose.heading_deg, 0, 1.0);
  EXPECT_NEAR(s[1].true_pose.x_m, starts[1].x_m, 0.01);
  EXPECT_NEAR(s[1].true_pose.y_m, starts[1].y_m, 0.01);
  for (auto& c : clients) c->disconnect();
  stop = true;
  server.join();
}

TEST(ServeFleet, OverlappingPortRangesAreRefused) {
  ServeOptions options;
  options.robots = 3;
  options.arcos_port = 8101;
  options.camera_port = 8103;  // 8101..8103 against 8103..8105
  EXPECT_THROW(check_ports(options), InputError);
  options.camera_port = 8104;
  EXPECT_NO_THROW(check_ports(options));
  options.arcos_port = 65534;  // 65534..65536
  EXPECT_THROW(check_ports(options), InputError);
  options.arcos_port = 0;  // free ports never meet a camera range
  options.camera_port = 8200;
  EXPECT_NO_THROW(check_ports(options));
}

}  // namespace
}  // namespace dcabot::serve
