// Cost of the simulated sensors and physics, and the real-time factor of a
// 600 s run with every sensor at its default rate. Run with
//   build/bench/dcabot_sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include "dcabot/sim/camera.hpp"
#include "dcabot/sim/sensors.hpp"
#include "dcabot/sim/sim_device.hpp"
#include "dcabot/sim/sim_fleet.hpp"

namespace dcabot::sim {
namespace {

/// The default pen (DESIGN.md section 2), built in code so the bench needs no files.
config::ScenarioSpec pen() {
  config::ScenarioSpec s;
  s.name = "bench";
  const double t = 0.05, h = t / 2;
  s.walls = {{"south", -t, -h, 3 + t, -h, t, 0.5, {}},
             {"north", -t, 3 + h, 3 + t, 3 + h, t, 0.5, {}},
             {"west", -h, -t, -h, 3 + t, t, 0.5, {}},
             {"east", 3 + h, -t, 3 + h, 3 + t, t, 0.5, {}}};
  s.cylinders = {{"A", 0.9, 2.1, 0.1, 0.25, {1, 0.41, 0.71}, true},
                 {"B", 2.1, 0.9, 0.1, 0.6, {1, 0.41, 0.71}, false}};
  s.start = {1.5, 0.4, 90};
  return s;
}

void BM_LaserScan(benchmark::State& state) {
  const World world(pen(), {}, 100.0, {1.5, 1.5, 30});
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(scan_laser(world, {}, 0.0, &rng));
}
BENCHMARK(BM_LaserScan);

void BM_SonarSweep16(benchmark::State& state) {
  const World world(pen(), {}, 100.0, {1.5, 1.5, 30});
  const SonarRing ring(config::SonarSpec{});
  Rng rng(1);
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < ring.count(); ++i) sum += ring.fire(world, i, &rng);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_SonarSweep16);

void BM_CameraFrame(benchmark::State& state) {
  SimCamera camera(pen(), {});
  double heading = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.capture({1.5, 1.5, heading}, 0.0));
    heading += 7;
  }
}
BENCHMARK(BM_CameraFrame)->Unit(benchmark::kMillisecond);

/// Three other robots in view, drawn two ways each frame: arg 1 as moving
/// boxes (a mesh of their own), arg 0 by rebuilding the whole scene with them.
void BM_CameraFrameWithRobots(benchmark::State& state) {
  const render::Scene scene = scene_from_scenario(pen());
  SimCamera camera(scene, {});
  double heading = 0;
  for (auto _ : state) {
    std::vector<render::Box> robots;
    for (int r = 0; r < 3; ++r)
      robots.push_back(
          {2.0 + 0.1 * r, 0.8 + 0.7 * r, 0.2, 0.511, 0.425, 0.36, heading / 50, kOtherRobotColour});
    if (state.range(0) != 0) {
      camera.set_moving_boxes(robots);
    } else {
      render::Scene with = scene;
      with.boxes.insert(with.boxes.end(), robots.begin(), robots.end());
      camera.set_scene(with);
    }
    benchmark::DoNotOptimize(camera.capture({1.0, 1.5, heading}, 0.0));
    heading += 1;
  }
}
BENCHMARK(BM_CameraFrameWithRobots)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_PhysicsStep(benchmark::State& state) {
  World world(pen(), {}, 100.0, {1.5, 1.5, 0});
  world.set_wheel_speeds(0.1, 0.12);  // a wide circle that stays clear of the walls
  for (auto _ : state) world.step();
}
BENCHMARK(BM_PhysicsStep);

/// 600 simulated seconds, all sensors at default rates (arg 0: without the
/// camera), a scripted wander that turns away from walls by the laser.
/// Counters: simulated s per wall s and per CPU s of this process.
void BM_RealTimeFactor600s(benchmark::State& state) {
  config::Config c;
  c.scenario = pen();
  for (auto _ : state) {
    SimDevice dev(c, 2007, {.camera = state.range(0) != 0});
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    robot::DriveCommand cmd{0.3, 0.0};
    for (int i = 0; i < 6000; ++i) {
      dev.write(cmd);
      const robot::SensorFrame f = dev.read();
      const bool blocked = f.laser && f.laser->range_m[90] < 0.5f;
      cmd = blocked ? robot::DriveCommand{0.0, 0.8}
                    : robot::DriveCommand{0.3, 0.2 * std::sin(0.05 * i)};
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_s = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    state.counters["realtime_x"] = dev.time_s() / wall_s;
    state.counters["realtime_cpu_x"] = dev.time_s() / cpu_s;
    state.counters["collisions"] = dev.collision_count();
  }
}
BENCHMARK(BM_RealTimeFactor600s)->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1);

/// 120 simulated seconds of a fleet of range(0) robots (range(1) 0: no cameras), each
/// member the scripted wander above. Counter: simulated s per wall s (all
/// members together; divide a one-robot figure by it for the cost ratio).
void BM_FleetRealTime120s(benchmark::State& state) {
  config::Config c;
  c.scenario = pen();
  const std::size_t n = std::size_t(state.range(0));
  const config::Pose2 starts[] = {
      {0.6, 0.6, 45}, {2.4, 2.4, 225}, {0.6, 2.4, -45}, {2.4, 0.6, 135}};
  for (auto _ : state) {
    std::vector<Member> members;
    for (std::size_t i = 0; i < n; ++i)
      members.push_back({&c, 2007 + i, starts[i], "robot" + std::to_string(i)});
    SimFleet fleet(c, members, {.camera = state.range(1) != 0});
    const auto start = std::chrono::steady_clock::now();
    std::vector<robot::DriveCommand> cmd(n, {0.3, 0.0});
    for (int k = 0; k < 1200; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        fleet.device(i).write(cmd[i]);
        const robot::SensorFrame f = fleet.device(i).read();
        const bool blocked = f.laser && f.laser->range_m[90] < 0.5f;
        cmd[i] = blocked ? robot::DriveCommand{0.0, 0.8}
                         : robot::DriveCommand{0.3, 0.2 * std::sin(0.05 * k + double(i))};
      }
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.counters["realtime_x"] = fleet.time_s() / wall_s;
    int pairs = 0;
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b) pairs += fleet.pair_contact_count(a, b);
    state.counters["robot_contacts"] = pairs;
  }
}
BENCHMARK(BM_FleetRealTime120s)
    ->ArgsProduct({{1, 2, 4}, {1, 0}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace dcabot::sim

BENCHMARK_MAIN();
