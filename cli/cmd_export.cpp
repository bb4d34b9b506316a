// dcabot export: a run folder in another tool's format; today a ROS 1 bag
// (experiment/bag), built only when CMake found ROS 1's bag library.
#include <fmt/format.h>

#include <filesystem>

#include "command.hpp"
#include "dcabot/common/error.hpp"
#include "options.hpp"
#ifdef DCABOT_HAVE_ROSBAG
#include "dcabot/bag/export.hpp"
#endif

namespace dcabot::cli {
namespace {

namespace fs = std::filesystem;

struct ExportCliOptions {
  std::string run_dir;
  std::string rosbag;
  bool force{false};
};

constexpr const char* kRosbagPackages =
    "librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev "
    "libtf2-msgs-dev libvisualization-msgs-dev libstd-msgs-dev";

void export_command(const ExportCliOptions& o) {
#ifdef DCABOT_HAVE_ROSBAG
  const fs::path bag_file = o.rosbag;
  if (fs::exists(bag_file) && !o.force)
    throw InputError(o.rosbag + ": exists (--force replaces it)");
  const bag::ExportResult r = bag::export_rosbag(o.run_dir, bag_file);
  for (const std::string& m : r.missing) fmt::print(stderr, "dcabot: export: {}\n", m);
  std::uint64_t total = 0;
  for (const auto& [topic, n] : r.messages) total += n;
  fmt::print("{}: {} messages, {:.3f}..{:.3f} s of simulated time\n", o.rosbag, total, r.first_s,
             r.last_s);
  for (const auto& [topic, n] : r.messages) fmt::print("  {:<26} {}\n", topic, n);
#else
  (void)o;
  throw InputError(fmt::format(
      "export --rosbag: this dcabot was built without ROS 1's bag library; install it "
      "(sudo apt-get install -y --no-install-recommends {}, or scripts/install-deps.sh --tests) "
      "and build again",
      kRosbagPackages));
#endif
}

const Registrar reg{
    27, [](CLI::App& app) {
      auto opts = std::make_shared<ExportCliOptions>();
      auto* sub = app.add_subcommand("export", "a run folder as a ROS 1 bag (--rosbag)");
      sub->footer(
          "Writes RUN_DIR as a ROS 1 bag for RViz, rqt_bag, PlotJuggler or Foxglove,\n"
          "stamped with the run's simulated time: /odom, /ground_truth, /tf,\n"
          "/tf_static, /dca/signals, /dca/antigen_map; with the raw sensors of a run\n"
          "made with --record-sensors also /scan, /sonar, /camera/image/compressed;\n"
          "the camera's JPEGs of run --record-camera, when the folder has them, are\n"
          "/camera/image/compressed as recorded (preferred to camera.avi's images).\n"
          "What the folder lacks is named on stderr.");
      sub->add_option("run_dir", opts->run_dir, "a run folder")->required()->check(kNonEmpty);
      sub->add_option("--rosbag", opts->rosbag, "the bag to write")
          ->required()
          ->check(kNonEmpty)
          ->type_name("FILE.bag");
      sub->add_flag("--force", opts->force, "replace an existing FILE.bag");
      sub->callback([opts] { export_command(*opts); });
    }};

}  // namespace
}  // namespace dcabot::cli
