#include "run_fixture.hpp"

#include <filesystem>
#include <memory>
#include <tuple>

#include "../folders.hpp"
#include "dcabot/bag/export.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"

namespace dcabot::bag::testing {
namespace fs = std::filesystem;

namespace {
/// The runs made so far; their folders are removed when the process ends.
struct Runs {
  std::map<std::tuple<double, bool, bool>, ExportedRun> by_key;
  ~Runs() {
    for (const auto& [key, run] : by_key) fs::remove_all(run.dir);
  }
};
}  // namespace

const ExportedRun& exported_run(double duration_s, bool record_sensors, bool record_camera) {
  static Runs all;
  auto& runs = all.by_key;
  const auto key = std::make_tuple(duration_s, record_sensors, record_camera);
  if (const auto it = runs.find(key); it != runs.end()) return it->second;
  const fs::path dir = experiment::testing::temp_dir(
      "bag", std::string(record_sensors ? "sensors_" : "stream_") + (record_camera ? "jpeg_" : "") +
                 std::to_string(int(duration_s * 10)));
  experiment::RunModel model(
      config::load_config(fs::path(DCABOT_SOURCE_DIR) / "experiments.yaml",
                          {"experiment.duration_s=" + std::to_string(duration_s)}));
  experiment::RunOptions options;
  options.record_sensors = record_sensors;
  options.record_camera = record_camera;
  const auto summary = experiment::run_one(model, {30, 0}, dir, options);
  const ExportResult r = export_rosbag(dir, dir / "run.bag");
  ExportedRun& out = runs[key];
  out.dir = dir.string();
  out.bag = (dir / "run.bag").string();
  out.cycles = summary.cycles;
  out.first_s = r.first_s;
  out.last_s = r.last_s;
  out.messages = r.messages;
  out.missing = r.missing;
  return out;
}

}  // namespace dcabot::bag::testing
