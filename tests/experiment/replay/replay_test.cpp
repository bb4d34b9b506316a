// Record once, classify many times: a short simulated run replayed through a
// bare Classifier (and, with --record-sensors, through the Controller) must
// reproduce the run byte for byte; another median must equal a fresh run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "../folders.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/replay/replay.hpp"
#include "dcabot/run/model.hpp"
#include "dcabot/run/run.hpp"
#include "dcabot/stream/cycle_stream.hpp"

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

/// run.done up to its manifest (whose stream.bin line names a stream with or without raw sensors).
std::string head_of(const std::string& run_done) {
  return run_done.substr(0, run_done.find("files:\n"));
}

/// The first n lines of a file.
std::string first_lines(const fs::path& file, std::size_t n) {
  std::istringstream in(read_file(file));
  std::string out, line;
  for (std::size_t k = 0; k < n && std::getline(in, line); ++k) out += line + "\n";
  return out;
}

/// A 20 s run of the default scenario, camera on, paired seeding (so the world
/// of run 0 does not depend on the median and a fresh M060 run can be compared).
class RecordedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new RunModel(config::load_config(
        kRoot / "experiments.yaml", {"experiment.duration_s=20", "sweep.pairing=paired"}));
    config_ = &model_->config();
    dir_ = new fs::path(temp_dir("run"));
    RunOptions options;
    options.record_sensors = true;
    run_one(*model_, {30, 0}, *dir_, options);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete model_, delete dir_;
  }
  static ReplayOptions stream_only(std::vector<std::string> overrides = {}) {
    ReplayOptions o;
    o.overrides = std::move(overrides);
    o.source = ReplaySource::stream;
    return o;
  }
  static RunModel* model_;
  static const config::Config* config_;
  static fs::path* dir_;
};
RunModel* RecordedRun::model_ = nullptr;
const config::Config* RecordedRun::config_ = nullptr;
fs::path* RecordedRun::dir_ = nullptr;

TEST_F(RecordedRun, StreamRoundTripsAndNamesItsRun) {
  const CycleStream s = read_cycle_stream(*dir_ / kStreamFile);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.records.size(), 200u);
  EXPECT_EQ(s.header.source, "sim");
  EXPECT_EQ(s.header.scenario, config_->scenario.name);
  EXPECT_EQ(s.header.key, (RunKey{30, 0}));
  EXPECT_EQ(s.header.seeds.dca, run_seeds(*config_, {30, 0}).dca);
  EXPECT_TRUE(s.header.ground_truth);
  EXPECT_FALSE(s.header.sensors_hash.empty());
  EXPECT_EQ(s.records[0].t_s, 0.1);
  // The run wrote a block a second (10 cycles): the same bytes as writing it so again.
  const fs::path again = temp_dir("again.bin");
  write_cycle_stream(again, s, 10);
  EXPECT_EQ(read_file(again), read_file(*dir_ / kStreamFile));
  const CycleStream back = read_cycle_stream(again);
  EXPECT_EQ(back.header, s.header);
  EXPECT_EQ(back.records, s.records);
  fs::remove(again);
}

/// What reading `bytes` as a stream (not partial) says; "" when it reads.
std::string stream_error(const std::string& bytes, bool partial = false) {
  const fs::path file = temp_dir("damaged.bin");
  write_file_atomic(file, bytes);
  try {
    read_cycle_stream(file, partial);
  } catch (const InputError& e) {
    fs::remove(file);
    return e.what();
  }
  fs::remove(file);
  return "";
}

/// Three records of a p3dx-like stream, in blocks of two: header, block 0 (2
/// records), block 1 (1 record), end block.
std::string small_stream_bytes(std::vector<StreamRecord> records = {}) {
  CycleStream s;
  s.header.source = "p3dx";
  if (records.empty())
    for (int k = 1; k <= 3; ++k)
      records.push_back({.t_s = 0.1 * k, .pamp = 1.5, .antigen = 42, .copies = 7});
  s.records = records;
  const fs::path file = temp_dir("small.bin");
  write_cycle_stream(file, s, 2);
  const std::string bytes = read_file(file);
  fs::remove(file);
  return bytes;
}

/// Byte offset of the first block: 8 magic + 4 version + 4 length + header + 8 checksum.
std::size_t first_block_offset(const std::string& bytes) {
  std::uint32_t header_bytes = 0;
  std::memcpy(&header_bytes, bytes.data() + 12, 4);  // little-endian host (x86-64, arm64)
  return 16 + header_bytes + 8;
}

TEST(StreamFormat, BlocksAreCheckedAndADamagedOneIsNamedByItsOffset) {
  const std::string bytes = small_stream_bytes();
  EXPECT_EQ(bytes.substr(0, 8), std::string("DCASTRM\n"));
  EXPECT_EQ(stream_error(bytes), "");
  const std::size_t block0 = first_block_offset(bytes);
  const std::size_t block1 = block0 + 16 + 2 * 128 + 8;
  // A flipped bit in block 1's record: the checksum of block 1 fails.
  std::string flipped = bytes;
  flipped[block1 + 16 + 8] ^= 0x10;
  EXPECT_NE(stream_error(flipped).find(fmt::format("byte {}: block checksum mismatch", block1)),
            std::string::npos)
      << stream_error(flipped);
  EXPECT_NE(stream_error(flipped, true).find("checksum"), std::string::npos);  // never cut there
  // A flipped bit in the header.
  std::string header = bytes;
  header[20] ^= 0x01;
  EXPECT_NE(stream_error(header).find("file header checksum"), std::string::npos);
  EXPECT_NE(stream_error("X" + bytes.substr(1)).find("bad magic"), std::string::npos);
  // Version 1 (an older dcabot) is refused, saying so.
  std::string v1 = bytes;
  v1[8] = 1;
  EXPECT_NE(stream_error(v1).find("format version 1; this dcabot reads version 2"),
            std::string::npos);
}

TEST(StreamFormat, AStreamCutShortReadsToItsLastWholeBlockOnlyWhenPartial) {
  const std::string bytes = small_stream_bytes();
  const std::size_t block1 = first_block_offset(bytes) + 16 + 2 * 128 + 8;
  for (const std::size_t cut : {bytes.size() - 1, block1 + 100, block1}) {
    const std::string cut_bytes = bytes.substr(0, cut);
    EXPECT_NE(stream_error(cut_bytes).find("ends before its end block"), std::string::npos) << cut;
    const fs::path file = temp_dir("cut.bin");
    write_file_atomic(file, cut_bytes);
    const CycleStream s = read_cycle_stream(file, true);
    EXPECT_FALSE(s.complete);
    EXPECT_EQ(s.records.size(), cut > block1 + 100 ? 3u : 2u) << cut;  // whole blocks only
    fs::remove(file);
  }
  EXPECT_NE(stream_error(bytes + "x").find("bytes after the end block"), std::string::npos);
}

TEST(StreamFormat, RecordValuesAreValidatedOnRead) {
  auto error_with = [](auto change) {
    std::vector<StreamRecord> records;
    for (int k = 1; k <= 3; ++k)
      records.push_back({.t_s = 0.1 * k, .pamp = 1.5, .antigen = 42, .copies = 7});
    change(records[2]);
    return stream_error(small_stream_bytes(records));
  };
  const std::string pamp = error_with([](StreamRecord& r) { r.pamp = 150; });
  EXPECT_NE(pamp.find("record 2: pamp = 150: expected 0..100"), std::string::npos) << pamp;
  // Record 2 is block 1's first: its offset is named.
  const std::size_t block1 = first_block_offset(small_stream_bytes()) + 16 + 2 * 128 + 8;
  EXPECT_NE(pamp.find(fmt::format("byte {}:", block1 + 16)), std::string::npos) << pamp;
  EXPECT_NE(error_with([](StreamRecord& r) { r.t_s = std::nan(""); }).find("t_s = nan"),
            std::string::npos);
  EXPECT_NE(error_with([](StreamRecord& r) { r.t_s = 0.15; }).find("before the previous"),
            std::string::npos);
  EXPECT_NE(error_with([](StreamRecord& r) { r.behaviour = 99; }).find("behaviour = 99"),
            std::string::npos);
  EXPECT_NE(error_with([](StreamRecord& r) { r.copies = -1; }).find("copies = -1"),
            std::string::npos);
  EXPECT_NE(error_with([](StreamRecord& r) { r.copies = 2147483647; }).find("2..102"),
            std::string::npos);
  EXPECT_NE(error_with([](StreamRecord& r) { r.v_mps = 1e100; }).find("v_mps"), std::string::npos);
  EXPECT_NE(error_with([](StreamRecord& r) { r.dr_heading_deg = 360; }).find("[0, 360)"),
            std::string::npos);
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
  replay_run(*dir_, out, stream_only());
  const auto original = files(*dir_), replayed = files(out);
  EXPECT_GT(std::count(original.at("presentations.csv").begin(),
                       original.at("presentations.csv").end(), '\n'),
            10);
  for (const std::string& f : kRunFiles) {
    // The replay folder keeps no raw sensors, so its stream names none.
    if (f == "stream.bin") continue;
    if (f == "run.done") {
      EXPECT_EQ(head_of(replayed.at(f)), head_of(original.at(f)));
      continue;
    }
    EXPECT_EQ(replayed.at(f), original.at(f)) << f;
  }
  EXPECT_FALSE(replayed.contains("sensors.bin"));
  fs::remove_all(out);
}

TEST_F(RecordedRun, AnotherMedianDiffersAndEqualsAFreshPairedRun) {
  const fs::path out = temp_dir("m60"), fresh = temp_dir("fresh60");
  replay_run(*dir_, out, stream_only({"dca.migration.median=60"}));
  run_one(*model_, {60, 0}, fresh);
  const auto original = files(*dir_), replayed = files(out), expected = files(fresh);
  EXPECT_NE(replayed.at("presentations.csv"), original.at("presentations.csv"));
  EXPECT_EQ(replayed.at("signals.csv"), original.at("signals.csv"));  // same path, same signals
  for (const std::string& f : kRunFiles) EXPECT_EQ(replayed.at(f), expected.at(f)) << f;
  fs::remove_all(out), fs::remove_all(fresh);
}

TEST_F(RecordedRun, RefusesOverridesTheStreamCannotHonour) {
  const fs::path out = temp_dir("refused");
  EXPECT_THROW(replay_run(*dir_, out, stream_only({"sensors.laser.noise_sigma_m=0.02"})),
               InputError);
  EXPECT_THROW(replay_run(*dir_, out, stream_only({"robot.signals.fov_half_deg=30"})), InputError);
  EXPECT_THROW(replay_run(*dir_, out, stream_only({"dca.migration.median=45.5"})), InputError);
  EXPECT_THROW(replay_run(*dir_, *dir_, stream_only()), InputError);
  EXPECT_FALSE(fs::exists(out));  // refused before any output folder
  fs::remove_all(out);
}

TEST_F(RecordedRun, ADamagedRunFolderIsNotReplayed) {
  const fs::path copy = temp_dir("damaged"), out = temp_dir("damaged_out");
  fs::copy(*dir_, copy);
  write_file_atomic(copy / "signals.csv", "t_s\n");
  try {
    replay_run(copy, out, stream_only());
    ADD_FAILURE() << "replayed a damaged folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("signals.csv: "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(copy);
}

// A run stopped after 123 cycles replays with --partial: the cycles it holds,
// row for row the run's, marked run.partial (partial: true) and never run.done.
TEST_F(RecordedRun, PartialReplayOfAStoppedRun) {
  const fs::path stopped = temp_dir("stopped"), out = temp_dir("partial_out");
  RunHooks hooks;
  int polls = 0;
  hooks.stop_requested = [&] { return ++polls > 123; };
  EXPECT_THROW(run_one(*model_, {30, 0}, stopped, {}, hooks), RunStopped);
  ReplayOptions options = stream_only();
  EXPECT_THROW(replay_run(stopped, out, options), InputError);  // not without --partial
  options.partial = true;
  const RunSummary s = replay_run(stopped, out, options);
  EXPECT_EQ(s.cycles, 123u);
  EXPECT_FALSE(fs::exists(out / "run.done"));
  const std::string marker = read_file(out / "run.partial");
  EXPECT_NE(marker.find("\npartial: true\n"), std::string::npos) << marker;
  EXPECT_NE(marker.find("planned_cycles: 200\n"), std::string::npos);
  EXPECT_NE(marker.find("recorded_s: 12.300\n"), std::string::npos);
  EXPECT_EQ(read_file(out / "signals.csv"), first_lines(*dir_ / "signals.csv", 124));
  EXPECT_EQ(read_file(out / "trajectory.csv"), first_lines(*dir_ / "trajectory.csv", 124));
  // Presentations up to 12.3 s are the whole run's (the DCA keeps cells' antigen
  // at the end: flush_at_end is off), scored up to the last whole second.
  const auto whole = analysis::read_presentations(*dir_ / "presentations.csv");
  const auto part = analysis::read_presentations(out / "presentations.csv");
  ASSERT_GT(part.size(), 10u);
  std::size_t before = 0;
  while (before < whole.size() && whole[before].t_s <= 12.3 + 1e-9) ++before;
  ASSERT_EQ(part.size(), before);
  for (std::size_t k = 0; k < part.size(); ++k) EXPECT_EQ(part[k].antigen, whole[k].antigen);
  const auto rows = analysis::read_fpfn(out / "fpfn.csv");
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows.back().t_s, 12.0);
  EXPECT_EQ(analysis::read_fpfn(*dir_ / "fpfn.csv")[11].presentations, rows.back().presentations);
  fs::remove_all(out);
  // Killed outright: only stream.bin.part, cut inside a block, still replays to its last whole
  // block.
  fs::rename(stopped / kStreamFile, stopped / "stream.bin.part");
  fs::resize_file(stopped / "stream.bin.part", fs::file_size(stopped / "stream.bin.part") - 50);
  const RunSummary killed = replay_run(stopped, out, options);
  EXPECT_EQ(killed.cycles, 120u);  // blocks of one second: 12.0 s
  fs::remove_all(out), fs::remove_all(stopped);
}

TEST_F(RecordedRun, PampScaleOnAStreamReplayScalesTheRecordedArea) {
  const fs::path out = temp_dir("scale");
  replay_run(*dir_, out, stream_only({"robot.vision.pamp_scale=0.01"}));
  const CycleStream before = read_cycle_stream(*dir_ / kStreamFile),
                    after = read_cycle_stream(out / kStreamFile);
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
  replay_run(*dir_, out, {});  // automatic: the raw sensors
  const auto original = files(*dir_), replayed = files(out);
  for (const std::string& f : kRunFiles) {
    if (f == "stream.bin") continue;
    if (f == "run.done") {
      EXPECT_EQ(head_of(replayed.at(f)), head_of(original.at(f)));
      continue;
    }
    EXPECT_EQ(replayed.at(f), original.at(f)) << f;
  }
  fs::remove_all(out);
}

TEST_F(RecordedRun, SensorsReplayVariesTheLookUpTable) {
  const fs::path out = temp_dir("lut");
  ReplayOptions o;
  o.overrides = {"robot.signals.fov_half_deg=60"};
  replay_run(*dir_, out, o);
  const CycleStream before = read_cycle_stream(*dir_ / kStreamFile),
                    after = read_cycle_stream(out / kStreamFile);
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
