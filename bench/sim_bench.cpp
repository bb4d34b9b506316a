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

}  // namespace
}  // namespace dcabot::sim

BENCHMARK_MAIN();
