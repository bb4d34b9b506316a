// Record once, classify many times: a short simulated run replayed through a
// bare Classifier (and, with --record-sensors, through the Controller) must
// reproduce the run byte for byte; another median must equal a fresh run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "dcabot/analysis/truth.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/replay.hpp"
#include "dcabot/experiment/run.hpp"
#include "dcabot/experiment/stream.hpp"
#include "folders.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_dir(const std::string& name) { return testing::temp_dir("replay", name); }

/// Every file in a folder (name -> bytes).
std::map<std::string, std::string> files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out[e.path().filename().string()] = read_file(e.path());
  return out;
}

const std::vector<std::string> kRunFiles{"config.yaml",       "signals.csv", "trajectory.csv",
                                         "presentations.csv", "mcav.csv",    "fpfn.csv",
                                         "fpfn_truepose.csv", "stream.bin",  "run.done"};

/// A 20 s run of the default scenario, camera on, paired seeding (so the world
/// of run 0 does not depend on the median and a fresh M060 run can be compared).
class RecordedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new config::Config(config::load_config(
        kRoot / "experiments.yaml", {"experiment.duration_s=20", "sweep.pairing=paired"}));
    truth_ = new analysis::TruthTable(
        analysis::compute_truth(config_->scenario, config_->robot.antigen, config_->analysis));
    dir_ = new fs::path(temp_dir("run"));
    RunHooks hooks;
    hooks.record_sensors = true;
    run_one(*config_, {30, 0}, *dir_, *truth_, hooks);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete config_, delete truth_, delete dir_;
  }
  static ReplayOptions stream_only(std::vector<std::string> overrides = {}) {
    ReplayOptions o;
    o.overrides = std::move(overrides);
    o.source = ReplaySource::stream;
    return o;
  }
  static config::Config* config_;
  static analysis::TruthTable* truth_;
  static fs::path* dir_;
};
config::Config* RecordedRun::config_ = nullptr;
analysis::TruthTable* RecordedRun::truth_ = nullptr;
fs::path* RecordedRun::dir_ = nullptr;

TEST_F(RecordedRun, StreamRoundTripsAndNamesItsRun) {
  const Stream s = read_stream(*dir_ / kStreamFile);
  EXPECT_EQ(s.records.size(), 200u);
  EXPECT_EQ(s.header.source, "sim");
  EXPECT_EQ(s.header.scenario, config_->scenario.name);
  EXPECT_EQ(s.header.key, (RunKey{30, 0}));
  EXPECT_EQ(s.header.seeds.dca, run_seeds(*config_, {30, 0}).dca);
  EXPECT_TRUE(s.header.ground_truth);
  EXPECT_FALSE(s.header.sensors_hash.empty());
  EXPECT_EQ(s.records[0].t_s, 0.1);
  EXPECT_EQ(encode_stream(s), read_file(*dir_ / kStreamFile));
  const Stream again = decode_stream(encode_stream(s), "again");
  EXPECT_EQ(again.header, s.header);
  EXPECT_EQ(again.records, s.records);
}

TEST(StreamFormat, RejectsBadMagicAndTruncation) {
  Stream s;
  s.header.source = "p3dx";
  s.records.push_back({.t_s = 0.1, .pamp = 1.5, .antigen = 42, .copies = 7});
  const std::string bytes = encode_stream(s);
  EXPECT_EQ(bytes.substr(0, 8), std::string("DCASTRM\n"));
  EXPECT_EQ(decode_stream(bytes, "ok").records, s.records);
  EXPECT_THROW(decode_stream(bytes.substr(0, bytes.size() - 1), "short"), InputError);
  EXPECT_THROW(decode_stream("X" + bytes.substr(1), "magic"), InputError);
}

TEST(StreamFormat, HashIgnoresWhatAReplayMayVary) {
  const auto c = config::load_config(kRoot / "experiments.yaml");
  auto median = c;
  median.dca.migration_median = 60;
  median.sweep.pairing = config::Pairing::paired;
  median.robot.vision.pamp_scale = 0.5;
  EXPECT_EQ(stream_config_hash(c, ReplayLevel::stream),
            stream_config_hash(median, ReplayLevel::stream));
  auto lut = c;
  lut.robot.signals.fov_half_deg = 30;
  EXPECT_NE(stream_config_hash(c, ReplayLevel::stream),
            stream_config_hash(lut, ReplayLevel::stream));
  EXPECT_EQ(stream_config_hash(c, ReplayLevel::sensors),
            stream_config_hash(lut, ReplayLevel::sensors));
  auto noise = c;
  noise.sensors.laser.noise_sigma_m = 0.01;
  EXPECT_NE(stream_config_hash(c, ReplayLevel::sensors),
            stream_config_hash(noise, ReplayLevel::sensors));
}

TEST_F(RecordedRun, StreamReplayWithItsOwnConfigIsByteIdentical) {
  const fs::path out = temp_dir("own");
  replay(*dir_, out, stream_only());
  const auto original = files(*dir_), replayed = files(out);
  EXPECT_GT(std::count(original.at("presentations.csv").begin(),
                       original.at("presentations.csv").end(), '\n'),
            10);
  for (const std::string& f : kRunFiles) {
    // The replay folder keeps no raw sensors, so its stream names none.
    if (f == "stream.bin") continue;
    EXPECT_EQ(replayed.at(f), original.at(f)) << f;
  }
  EXPECT_FALSE(replayed.contains("sensors.bin"));
  fs::remove_all(out);
}

TEST_F(RecordedRun, AnotherMedianDiffersAndEqualsAFreshPairedRun) {
  const fs::path out = temp_dir("m60"), fresh = temp_dir("fresh60");
  replay(*dir_, out, stream_only({"dca.migration.median=60"}));
  run_one(*config_, {60, 0}, fresh, *truth_);
  const auto original = files(*dir_), replayed = files(out), expected = files(fresh);
  EXPECT_NE(replayed.at("presentations.csv"), original.at("presentations.csv"));
  EXPECT_EQ(replayed.at("signals.csv"), original.at("signals.csv"));  // same path, same signals
  for (const std::string& f : kRunFiles) EXPECT_EQ(replayed.at(f), expected.at(f)) << f;
  fs::remove_all(out), fs::remove_all(fresh);
}

TEST_F(RecordedRun, RefusesOverridesTheStreamCannotHonour) {
  const fs::path out = temp_dir("refused");
  EXPECT_THROW(replay(*dir_, out, stream_only({"sensors.laser.noise_sigma_m=0.02"})), InputError);
  EXPECT_THROW(replay(*dir_, out, stream_only({"robot.signals.fov_half_deg=30"})), InputError);
  EXPECT_THROW(replay(*dir_, out, stream_only({"dca.migration.median=45.5"})), InputError);
  EXPECT_THROW(replay(*dir_, *dir_, stream_only()), InputError);
  fs::remove_all(out);
}

TEST_F(RecordedRun, PampScaleOnAStreamReplayScalesTheRecordedArea) {
  const fs::path out = temp_dir("scale");
  replay(*dir_, out, stream_only({"robot.vision.pamp_scale=0.01"}));
  const Stream before = read_stream(*dir_ / kStreamFile), after = read_stream(out / kStreamFile);
  ASSERT_EQ(before.records.size(), after.records.size());
  int seen = 0;
  for (std::size_t k = 0; k < before.records.size(); ++k) {
    EXPECT_DOUBLE_EQ(after.records[k].pamp, std::min(100.0, before.records[k].area_px * 0.01));
    seen += before.records[k].area_px > 0;
  }
  EXPECT_GT(seen, 0) << "the 20 s path should see a pink cylinder";
  fs::remove_all(out);
}

TEST_F(RecordedRun, SensorsReplayReproducesSignalsAndPresentations) {
  ASSERT_TRUE(fs::is_regular_file(*dir_ / "sensors.bin"));
  ASSERT_TRUE(fs::is_regular_file(*dir_ / "camera.avi"));
  const fs::path out = temp_dir("sensors");
  replay(*dir_, out, {});  // automatic: the raw sensors
  const auto original = files(*dir_), replayed = files(out);
  for (const std::string& f : kRunFiles) {
    if (f == "stream.bin") continue;
    EXPECT_EQ(replayed.at(f), original.at(f)) << f;
  }
  fs::remove_all(out);
}

TEST_F(RecordedRun, SensorsReplayVariesTheLookUpTable) {
  const fs::path out = temp_dir("lut");
  ReplayOptions o;
  o.overrides = {"robot.signals.fov_half_deg=60"};
  replay(*dir_, out, o);
  const Stream before = read_stream(*dir_ / kStreamFile), after = read_stream(out / kStreamFile);
  int wider = 0;
  for (std::size_t k = 0; k < before.records.size(); ++k) {
    // A wider field sees at least what the narrow one saw, so safe never drops.
    EXPECT_GE(after.records[k].safe, before.records[k].safe) << k;
    wider += after.records[k].safe > before.records[k].safe;
    EXPECT_EQ(after.records[k].dr_x_m, before.records[k].dr_x_m);
  }
  EXPECT_GT(wider, 0);
  fs::remove_all(out);
}

}  // namespace
}  // namespace dcabot::experiment
