// A run folder's identity (issue 24, class 8): a copy of another run index is
// refused by merge and resume, and a stream header rehashed consistently but
// contradicting config.yaml is refused by replay, naming the file and field.
#include "run_identity.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "dcabot/common/files.hpp"
#include "dcabot/common/hash.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/replay.hpp"
#include "dcabot/experiment/sweep.hpp"
#include "folders.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

/// run.done with each manifest line's size and hash recomputed: what someone
/// who edits a file and "fixes" the manifest leaves.
void rehash_manifest(const fs::path& dir) {
  std::istringstream in(read_file(dir / kRunDoneFile));
  std::string out, line;
  bool files = false;
  while (std::getline(in, line)) {
    if (files) {
      const std::string name = line.substr(2, line.find(": {") - 2);
      const std::string bytes = read_file(dir / name);
      line =
          fmt::format("  {}: {{bytes: {}, fnv1a64: {:016x}}}", name, bytes.size(), fnv1a64(bytes));
    }
    files = files || line == "files:";
    out += line + "\n";
  }
  write_file_atomic(dir / kRunDoneFile, out);
}

/// The folder's stream with its header changed by `edit`, written again
/// block for block (its checksums right), and the manifest rehashed.
template <typename Edit>
void forge_header(const fs::path& dir, Edit edit) {
  CycleStream s = read_cycle_stream(dir / kStreamFile);
  edit(s.header);
  write_cycle_stream(dir / kStreamFile, s, 10);
  rehash_manifest(dir);
}

std::string replay_refusal(const fs::path& run, const fs::path& out) {
  ReplayOptions o;
  o.source = ReplaySource::stream;
  try {
    replay_run(run, out, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// A sweep of one median and two 5 s runs, made once for the suite.
class RunIdentity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new config::Config(config::load_config(
        kRoot / "experiments.yaml",
        {"experiment.medians=[30]", "experiment.runs_per_median=2", "experiment.duration_s=5"}));
    dir_ = new fs::path(testing::temp_dir("identity", "sweep"));
    sweep(*config_, options(*dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete config_, delete dir_;
  }
  static SweepOptions options(const fs::path& out, bool force = false) {
    SweepOptions o;
    o.out = out, o.jobs = 1, o.force = force, o.figures = false, o.log = &log_;
    o.workers = Workers::threads;
    o.progress = ProgressStyle::quiet;
    return o;
  }
  /// A copy of the sweep folder to spoil.
  static fs::path copy(const std::string& name) {
    const fs::path to = testing::temp_dir("identity", name);
    fs::copy(*dir_, to, fs::copy_options::recursive);
    return to;
  }
  static config::Config cell() { return run_config(*config_, 30); }
  static config::Config* config_;
  static fs::path* dir_;
  static std::ostringstream log_;
};
config::Config* RunIdentity::config_ = nullptr;
fs::path* RunIdentity::dir_ = nullptr;
std::ostringstream RunIdentity::log_;

TEST_F(RunIdentity, EachRunIsItself) {
  for (int run : {0, 1})
    EXPECT_EQ(run_identity_problem(*dir_ / fmt::format("M030/run{}", run), cell(), {30, run}), "");
  const std::string other = run_identity_problem(*dir_ / "M030/run1", cell(), {30, 0});
  EXPECT_NE(other.find("stream.bin: stream header: run: 1, but this folder (M030/run1) is run 0"),
            std::string::npos)
      << other;
}

TEST_F(RunIdentity, ACopiedRunIsRefusedByMergeAndResume) {
  const fs::path dir = copy("copied");
  fs::remove_all(dir / "M030/run0");
  fs::copy(dir / "M030/run1", dir / "M030/run0", fs::copy_options::recursive);  // cp -r
  std::ostringstream log;
  const MergeResult merged = merge(dir, false, log);
  ASSERT_EQ(merged.missing.size(), 1U) << log.str();
  EXPECT_EQ(merged.missing[0], (RunKey{30, 0}));
  EXPECT_NE(log.str().find("merge: M030/run0: "), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("run: 1, but this folder (M030/run0) is run 0"), std::string::npos);
  try {
    sweep(*config_, options(dir));
    ADD_FAILURE() << "resumed over a copied run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--force to redo the run"), std::string::npos) << e.what();
  }
  const std::string before = read_file(dir / "M030/run1/stream.bin");
  const SweepResult forced = sweep(*config_, options(dir, true));
  EXPECT_EQ(forced.ran, 1);  // run 0 again, run 1 kept
  EXPECT_EQ(read_file(dir / "M030/run0/stream.bin"), read_file(*dir_ / "M030/run0/stream.bin"));
  EXPECT_EQ(read_file(dir / "M030/run1/stream.bin"), before);
  fs::remove_all(dir);
}

TEST_F(RunIdentity, RunDoneSeedsThatAreNotTheStreamsAreRefused) {
  const fs::path dir = copy("seeds");
  const fs::path done = dir / "M030/run0" / kRunDoneFile;
  std::string text = read_file(done);
  const auto at = text.find("seeds: {world: ");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 15, "1");  // another world seed
  write_file_atomic(done, text);
  const std::string why = run_identity_problem(dir / "M030/run0", cell(), {30, 0});
  EXPECT_NE(why.find("run.done: seeds: {world: 1"), std::string::npos) << why;
  fs::remove_all(dir);
}

TEST_F(RunIdentity, AConsistentlyRehashedHeaderThatContradictsConfigYamlIsRefused) {
  struct Case {
    const char* says;
    void (*edit)(StreamHeader&);
  };
  const Case cases[] = {
      {"stream header: run: 7 (median 30), but seed_world", [](StreamHeader& h) { h.key.run = 7; }},
      {"stream header: ground_truth: false, but config.yaml's device gives true",
       [](StreamHeader& h) { h.ground_truth = false; }},
      {"stream header: median: 60, but config.yaml's dca.migration.median gives 30",
       [](StreamHeader& h) { h.key.median = 60; }},
      {"stream header: experiment_seed: 8, but config.yaml's experiment.seed gives",
       [](StreamHeader& h) { h.experiment_seed = 8; }},
      {"stream header: scenario: elsewhere, but",
       [](StreamHeader& h) { h.scenario = "elsewhere"; }},
      {"stream header: source: p3dx, but", [](StreamHeader& h) { h.source = "p3dx"; }},
      {"stream header: period_s: 0.2, but robot.controller.rate_hz gives 0.1",
       [](StreamHeader& h) { h.period_s = 0.2; }},
      {"stream header: run: 0 (median 30), but seed_world",
       [](StreamHeader& h) { h.seeds.behaviour += 1; }},
  };
  for (const Case& c : cases) {
    const fs::path dir = copy("forged"), out = testing::temp_dir("identity", "forged_out");
    forge_header(dir / "M030/run0", c.edit);
    ASSERT_TRUE(verify_run(dir / "M030/run0")) << "the forgery must pass the manifest check";
    const std::string why = replay_refusal(dir / "M030/run0", out);
    EXPECT_NE(why.find((dir / "M030/run0/stream.bin").string() + ": " + c.says), std::string::npos)
        << why;
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(dir);
  }
}

TEST_F(RunIdentity, AnUnforgedRunReplaysAndCheckStreamHeaderAcceptsIt) {
  const fs::path out = testing::temp_dir("identity", "replayed");
  EXPECT_EQ(replay_refusal(*dir_ / "M030/run1", out), "");
  EXPECT_EQ(read_file(out / kStreamFile), read_file(*dir_ / "M030/run1" / kStreamFile));
  fs::remove_all(out);
}

}  // namespace
}  // namespace dcabot::experiment
