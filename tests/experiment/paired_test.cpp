// Paired sweeps: one simulation per run index, every median replayed on its
// stream, must give the very folders that separate run_one calls give.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/model.hpp"
#include "dcabot/experiment/run.hpp"
#include "dcabot/experiment/sweep.hpp"
#include "folders.hpp"
#include "paired.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_dir(const std::string& name) { return testing::temp_dir("paired", name); }

using testing::tree;

class PairedSweep : public ::testing::Test {
 protected:
  static config::Config base() {
    return config::load_config(kRoot / "experiments.yaml",
                               {"experiment.medians=[15, 60]", "experiment.runs_per_median=2",
                                "experiment.duration_s=15", "sweep.pairing=paired"});
  }
  PairedResult paired(const std::vector<RunKey>& todo, const fs::path& dir, int jobs) {
    std::ostream null_stream(nullptr);
    Progress progress(null_stream, false, static_cast<int>(todo.size()), 15.0);
    return run_paired(model_, todo, dir, jobs, progress);
  }
  const RunModel model_{base()};
  const config::Config& base_ = model_.config();
};

TEST_F(PairedSweep, EqualsSeparateRunsByteForByte) {
  const fs::path paired_dir = temp_dir("paired"), separate_dir = temp_dir("separate");
  const auto todo = run_list(base_);
  ASSERT_EQ(todo.size(), 4u);
  const PairedResult result = paired(todo, paired_dir, 2);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 2);
  EXPECT_EQ(result.replayed, 2);
  for (const RunKey& key : todo) run_one(model_, key, separate_dir / run_folder(key));
  const auto p = tree(paired_dir), s = tree(separate_dir);
  EXPECT_EQ(p.size(), 4u * 9u);  // config, 6 CSVs, stream.bin, run.done per run
  ASSERT_EQ(p.size(), s.size());
  for (const auto& [name, bytes] : s) EXPECT_EQ(p.at(name), bytes) << name;
  // One path per run index; the medians classify it differently.
  EXPECT_EQ(p.at("M015/run0/signals.csv"), p.at("M060/run0/signals.csv"));
  EXPECT_NE(p.at("M015/run0/signals.csv"), p.at("M015/run1/signals.csv"));
  EXPECT_NE(p.at("M015/run0/presentations.csv"), p.at("M060/run0/presentations.csv"));
  fs::remove_all(paired_dir), fs::remove_all(separate_dir);
}

TEST_F(PairedSweep, ResumeReplaysACompleteFolderStreamWithoutSimulating) {
  const fs::path dir = temp_dir("resume");
  paired(run_list(base_), dir, 1);
  const auto before = tree(dir);
  fs::remove_all(dir / "M060/run1");
  fs::remove(dir / "M060/run0/run.done");  // interrupted before its last file
  const PairedResult result = paired({{60, 0}, {60, 1}}, dir, 2);
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(result.simulated, 0);
  EXPECT_EQ(result.replayed, 2);
  EXPECT_EQ(tree(dir), before);
  fs::remove_all(dir);
}

TEST_F(PairedSweep, AFailedSimulationFailsItsMediansAndSaysWhy) {
  const fs::path dir = temp_dir("failed");
  fs::create_directories(dir);
  write_file_atomic(dir / "M015", "a file where run 0's simulation should go");
  const PairedResult result = paired(run_list(base_), dir, 2);
  // M015/run0 and M015/run1 simulate (and fail); M060/run0 and run1 replay their streams.
  EXPECT_EQ(result.failures.size(), 4u);
  for (const auto& f : result.failures) {
    if (f.key.median == 60) {
      EXPECT_TRUE(fs::is_regular_file(dir / run_folder(f.key) / "error.txt"));
    }
  }
  fs::remove_all(dir);
}

TEST(PairedSweepModel, ABadTrainingImageFailsBeforeAnyFolder) {
  auto c = config::load_config(kRoot / "experiments.yaml");
  c.robot.vision.training_image = "/nonexistent/training.png";
  EXPECT_THROW(RunModel model(c), InputError);
}

}  // namespace
}  // namespace dcabot::experiment
