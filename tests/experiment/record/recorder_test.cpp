// The recorder scores as it records: fpfn.csv and fpfn_truepose.csv come from
// the presentations as they arrive, on the one report clock that mcav.csv
// shares, and equal what the analysis computes from presentations.csv.
#include "dcabot/record/recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../../analysis/scenarios.hpp"
#include "../folders.hpp"
#include "dcabot/analysis/run_files.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

std::uint64_t type(int segment) { return robot::encode_antigen({1, 0, segment}); }

// Square 1's segments 0 (anomalous) and 3 (normal).
analysis::TheoreticalModel two_types() {
  analysis::TheoreticalModel t;
  for (int s : {0, 3}) {
    analysis::TheoreticalEntry e;
    e.antigen = type(s);
    e.square_x = 1;
    e.segment = s;
    e.anomalous = s == 0 ? 1 : 0;
    t.entries.push_back(e);
  }
  std::sort(t.entries.begin(), t.entries.end(),
            [](const auto& a, const auto& b) { return a.antigen < b.antigen; });
  return t;
}

config::Config three_seconds() {
  config::Config c = config::load_config(kRoot / "experiments.yaml", {"experiment.duration_s=3"});
  c.scenario = analysis::testing::pen(3.0, 3.0);
  return c;
}

/// 30 cycles at 10 Hz (t = 0.1 .. 3.0): A = type(0) presents mature at 0.5 and
/// semi-mature at 1.5, B = type(3) mature at 1.5 and semi-mature at the end (3.0).
/// With `k`, the presenting cells' dDCA k: A 4 then -2, B 6 then -4.
Recorder& record(Recorder& recorder, bool stop_early = false, bool k = false) {
  const auto k_of = [k](double value) { return k ? value : 0.0; };
  for (int n = 1; n <= 30; ++n) {
    robot::SensorFrame frame;
    frame.stamp_s = 0.1 * n;
    robot::CycleRecord r;
    r.cycle = static_cast<std::uint64_t>(n - 1);
    r.t_s = frame.stamp_s;
    r.x_m = 1.5, r.y_m = 1.5;
    frame.true_pose = config::Pose2{r.x_m, r.y_m, 0};
    if (n == 5) r.presentations.push_back({r.t_s, 0, type(0), 0, 1, k_of(4)});
    if (n == 15) {
      r.presentations.push_back({r.t_s, 1, type(3), 0, 1, k_of(6)});
      r.presentations.push_back({r.t_s, 2, type(0), 0, 0, k_of(-2)});
    }
    recorder.cycle(frame, r);
    if (stop_early && n == 25) return recorder;
  }
  recorder.final_presentations({{3.0, 3, type(3), 0, 0, k_of(-4)}});
  return recorder;
}

TEST(Recorder, ScoresAsItRecordsOnTheReportClockMcavCsvShares) {
  const fs::path dir = testing::temp_dir("recorder", "scores");
  fs::create_directories(dir);
  const config::Config c = three_seconds();
  const analysis::TheoreticalModel theory = two_types();
  Recorder recorder(c, dir, stream_header(c, {30, 0}, {1, 2, 3, 4}, true), theory);
  const Recording recording = record(recorder).finish(0);
  // Hand-computed: t = 1 A 1/1 TP; t = 2 A 1/2 FN, B 1/1 FP; t = 3 B 1/2 TN.
  EXPECT_EQ(read_file(dir / "fpfn.csv"),
            "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations\n"
            "1.000,,0.000000,1,0,0,0,1,1\n"
            "2.000,1.000000,1.000000,0,1,0,1,2,3\n"
            "3.000,0.000000,1.000000,0,0,1,1,2,4\n");
  const std::string a = std::to_string(type(0)), b = std::to_string(type(3));
  EXPECT_EQ(read_file(dir / "mcav.csv"), "t_s,antigen,mcav,presentations\n1.000," + a +
                                             ",1.000000,1\n2.000," + a + ",0.500000,2\n2.000," + b +
                                             ",1.000000,1\n3.000," + b + ",0.500000,2\n");
  // The same as the analysis computes from the file the recorder wrote.
  const auto presented = analysis::read_presentations(dir / "presentations.csv");
  for (const auto source : {analysis::AntigenSource::robot, analysis::AntigenSource::true_pose})
    EXPECT_EQ(read_file(dir / (source == analysis::AntigenSource::robot ? "fpfn.csv"
                                                                        : "fpfn_truepose.csv")),
              analysis::fpfn_csv(analysis::compute_fpfn(presented, source, theory, 0.6, 1.0, 3.0)));
  ASSERT_TRUE(recording.score.has_value());
  EXPECT_EQ(recording.score->t_s, 3.0);
  EXPECT_EQ(recording.score->presentations, 4U);
  EXPECT_EQ(recording.presented_types, (std::vector<std::uint64_t>{type(0), type(3)}));
  fs::remove_all(dir);
}

TEST(Recorder, ADdcaRunsMcavCsvCarriesKAlphaSoFarOrPerSegment) {
  const analysis::TheoreticalModel theory = two_types();
  const std::string a = std::to_string(type(0)), b = std::to_string(type(3));
  for (const bool segment : {false, true}) {
    const fs::path dir = testing::temp_dir("recorder", segment ? "kalpha_seg" : "kalpha");
    fs::create_directories(dir);
    config::Config c = three_seconds();
    c.classifier.kind = config::ClassifierKind::ddca;
    if (segment) c.analysis.window = config::Window::segment, c.analysis.segment_s = 1;
    Recorder recorder(c, dir, stream_header(c, {30, 0}, {1, 2, 3, 4}, true), theory);
    record(recorder, false, true).finish(0);
    // K-alpha = the mean k of the type's presentations: so far, A (4 - 2) / 2 at 2 s and
    // B (6 - 4) / 2 at 3 s; by segments, each segment's own: A -2 in (1, 2], B -4 in (2, 3].
    const std::string expected =
        segment ? "1.000," + a + ",1.000000,1,4.000000\n2.000," + a + ",0.000000,1,-2.000000\n" +
                      "2.000," + b + ",1.000000,1,6.000000\n3.000," + b + ",0.000000,1,-4.000000\n"
                : "1.000," + a + ",1.000000,1,4.000000\n2.000," + a + ",0.500000,2,1.000000\n" +
                      "2.000," + b + ",1.000000,1,6.000000\n3.000," + b + ",0.500000,2,1.000000\n";
    EXPECT_EQ(read_file(dir / "mcav.csv"), "t_s,antigen,mcav,presentations,k_alpha\n" + expected);
    // presentations.csv is a classic run's: k is not in it.
    EXPECT_EQ(read_file(dir / "presentations.csv").substr(0, 39),
              "t_s,cell,antigen,context,true_antigen\n0");
    fs::remove_all(dir);
  }
}

TEST(Recorder, APartialFinishScoresUpToTheLastCycleAndAnAbandonLeavesNoScore) {
  const fs::path dir = testing::temp_dir("recorder", "partial");
  fs::create_directories(dir);
  const config::Config c = three_seconds();
  const analysis::TheoreticalModel theory = two_types();
  {
    Recorder recorder(c, dir, stream_header(c, {30, 0}, {1, 2, 3, 4}, false), theory);
    const Recording recording = record(recorder, true).finish(0, true);  // last cycle 2.5 s
    EXPECT_EQ(read_file(dir / "fpfn.csv"),
              "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations\n"
              "1.000,,0.000000,1,0,0,0,1,1\n"
              "2.000,1.000000,1.000000,0,1,0,1,2,3\n");
    EXPECT_FALSE(fs::exists(dir / "fpfn_truepose.csv"));  // no ground truth
    EXPECT_EQ(recording.score->t_s, 2.0);
  }
  {
    Recorder recorder(c, dir, stream_header(c, {30, 0}, {1, 2, 3, 4}, true), theory);
    fs::remove(dir / "fpfn.csv");
    record(recorder, true).abandon();
  }
  EXPECT_TRUE(fs::exists(dir / "presentations.csv"));
  for (const char* name : {"fpfn.csv", "fpfn.csv.part", "fpfn_truepose.csv.part"})
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment
