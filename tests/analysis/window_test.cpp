// Truth that changes with time and the windowed score: epochs of a scenario
// whose anomalous object appears, segment MCAVs of a hand-made list, and
// the detection latency of an event, cumulative against segment.
#include <gtest/gtest.h>

#include "dcabot/analysis/epochs.hpp"
#include "dcabot/analysis/fpfn.hpp"
#include "dcabot/common/error.hpp"
#include "dcabot/robot_io/antigen.hpp"
#include "scenarios.hpp"

namespace dcabot::analysis {
namespace {

const std::uint64_t kA = robot::encode_antigen({1, 1, 0});  // anomalous
const std::uint64_t kB = robot::encode_antigen({1, 1, 1});  // normal

TheoreticalModel model(double a_mcav, double b_mcav) {
  TheoreticalModel t;
  t.entries = {{kA, 1, 1, 0, a_mcav, a_mcav > 0.6 ? 1 : 0, 100},
               {kB, 1, 1, 1, b_mcav, b_mcav > 0.6 ? 1 : 0, 100}};
  return t;
}

PresentationRecord present(double t_s, std::uint64_t antigen, int context) {
  return {t_s, 0, antigen, context, antigen};
}

TEST(TruthEpochs, AnAnomalousCylinderAppearingAtTStartsAnEpochOfItsOwn) {
  config::ScenarioSpec s = testing::pen(3, 3);
  config::CylinderSpec i = testing::cylinder("I", 1.5, 1.5, 0.25, true);
  i.present = false;
  s.cylinders.push_back(i);
  s.events.push_back({100, "I", config::EventAction::appear, {}, {}, 0.1, true});
  const config::AnalysisSpec a{};
  const config::AntigenSpec antigen{};
  const TruthEpochs epochs = compute_truth_epochs(s, antigen, a, 600);
  ASSERT_EQ(epochs.start_s, (std::vector<double>{0, 100}));
  // Before: nothing anomalous in the pen; after: the model of the pen with I in it.
  for (const auto& e : epochs.models[0].entries) EXPECT_EQ(e.mcav, 0.0);
  s.cylinders[0].present = true;
  const TheoreticalModel with_i = compute_theory(s, antigen, a);
  ASSERT_EQ(epochs.models[1].entries.size(), with_i.entries.size());
  std::size_t anomalous = 0;
  for (std::size_t k = 0; k < with_i.entries.size(); ++k) {
    EXPECT_EQ(epochs.models[1].entries[k].mcav, with_i.entries[k].mcav);
    anomalous += with_i.entries[k].anomalous;
  }
  EXPECT_GT(anomalous, 0u);
  const std::uint64_t first = with_i.entries.front().antigen;
  EXPECT_EQ(epochs.mcav_at(99.9, first), epochs.models[0].entries.front().mcav);
  EXPECT_EQ(epochs.mcav_at(100, first), with_i.entries.front().mcav);
  // The event changed exactly the types anomalous with I, each to anomalous.
  s.cylinders[0].present = false;
  const auto truths = event_truths(s, epochs);
  ASSERT_EQ(truths.size(), 1u);
  EXPECT_EQ(truths[0].affected.size(), anomalous);
  for (const auto& [type, to_anomalous] : truths[0].affected) {
    EXPECT_TRUE(to_anomalous);
    EXPECT_EQ(epochs.models[1].find(type)->anomalous, 1);
  }
}

// A: 1/1 mature in [0, 1], 0/2 in (1, 2]; B: 0/1, then 1/1. Hand-computed:
// segment 1: A TP, B TN; segment 2: A FN, B FP; cumulative at 2: A 1/3 FN, B 1/2 TN.
TEST(WindowedScore, SegmentsScoreTheirOwnPresentations) {
  const std::vector<PresentationRecord> list{present(0.5, kA, 1), present(0.7, kB, 0),
                                             present(1.5, kA, 0), present(1.6, kA, 0),
                                             present(1.7, kB, 1)};
  const TheoreticalModel theory = model(1.0, 0.0);
  const auto seg = compute_fpfn(list, AntigenSource::robot, theory, 0.6, 1.0, 2.0,
                                {.epochs = nullptr, .segment = true, .events = nullptr});
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_EQ(seg[0].tp, 1u);
  EXPECT_EQ(seg[0].tn, 1u);
  EXPECT_EQ(*seg[0].fp_rate, 0.0);
  EXPECT_EQ(seg[1].fn, 1u);
  EXPECT_EQ(seg[1].fp, 1u);
  EXPECT_EQ(*seg[1].fp_rate, 1.0);
  EXPECT_EQ(*seg[1].fn_rate, 1.0);
  EXPECT_EQ(seg[1].presentations, 3u);  // the segment's own
  const auto cum = compute_fpfn(list, AntigenSource::robot, theory, 0.6, 1.0, 2.0);
  EXPECT_EQ(cum[1].fn, 1u);
  EXPECT_EQ(cum[1].tn, 1u);
  EXPECT_EQ(*cum[1].fp_rate, 0.0);
}

/// A normal until t = 10, anomalous after: 9 quiet presentations (1..9 s), then one
/// mature every second from 11 s.
struct Scripted {
  TruthEpochs epochs{{0, 10}, {model(0.0, 0.0), model(1.0, 0.0)}};
  std::vector<EventTruth> events{{10, {{kA, true}}}};
  std::vector<PresentationRecord> list;
  Scripted() {
    for (int t = 1; t <= 9; ++t) list.push_back(present(t, kA, 0));
    for (int t = 11; t <= 40; ++t) list.push_back(present(t, kA, 1));
  }
  std::vector<EventLatency> latencies(bool segment, double period_s, std::vector<FpfnRow>* rows) {
    FpfnScorer scorer(epochs.models[0], 0.6, period_s, 40,
                      [&](const FpfnRow& r) { rows->push_back(r); },
                      {.epochs = &epochs, .segment = segment, .events = &events});
    for (const auto& p : list) scorer.add(p.t_s, p.antigen, p.context);
    scorer.finish();
    return scorer.latencies();
  }
};

TEST(WindowedScore, ASegmentDetectsAnEventSoonerThanTheCumulativeMeasure) {
  Scripted s;
  std::vector<FpfnRow> rows;
  // Segments of 5 s: (10, 15] holds only mature presentations: detected at 15 s.
  const auto seg = s.latencies(true, 5, &rows);
  ASSERT_EQ(seg.size(), 1u);
  EXPECT_EQ(seg[0].types_affected, 1u);
  ASSERT_TRUE(seg[0].detected_s);
  EXPECT_DOUBLE_EQ(*seg[0].detected_s - 10, 5);
  EXPECT_EQ(seg[0].types_detected, 1u);
  // That segment's truth is epoch 1's: A anomalous, classified anomalous (TP).
  EXPECT_EQ(rows[2].tp, 1u);
  EXPECT_EQ(rows[1].tn, 1u);  // (5, 10]: A normal, 0/4 mature
  // Cumulative, every second: m mature after 9 quiet need m / (9 + m) > 0.6, m = 14:
  // the presentation at 24 s, reported at 24 s.
  rows.clear();
  const auto cum = s.latencies(false, 1, &rows);
  ASSERT_TRUE(cum[0].detected_s);
  EXPECT_DOUBLE_EQ(*cum[0].detected_s - 10, 14);
  // Its truth is the mean of the epochs' MCAVs over A's presentations: 14/23 > 0.6 too.
  EXPECT_EQ(rows[23].tp, 1u);
  EXPECT_EQ(rows[22].fn + rows[22].tn, 1u);
}

TEST(WindowedScore, AnUndetectedEventHasAnEmptyLatency) {
  Scripted s;
  s.list.resize(9);  // nothing after the event
  std::vector<FpfnRow> rows;
  const auto seg = s.latencies(true, 5, &rows);
  EXPECT_FALSE(seg[0].detected_s);
  config::ScenarioSpec scenario;
  scenario.events.push_back({10, "I", config::EventAction::appear, {}, {}, 0.1, true});
  EXPECT_EQ(events_csv(scenario, seg),
            "event,t_s,action,object,types_affected,latency_s,types_detected\n"
            "0,10.000,appear,I,1,,0\n");
}

TEST(WindowedScore, EventsCsvReadsBackAndRejectsBadRows) {
  const std::string text =
      "event,t_s,action,object,types_affected,latency_s,types_detected\n"
      "0,300.000,appear,I,275,30.000,2\n1,354.000,disappear,I,45,,0\n";
  const auto rows = parse_events(text, "events.csv");
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0].t_s, 300.0);
  EXPECT_EQ(rows[0].action, "appear");
  EXPECT_EQ(rows[0].object, "I");
  EXPECT_EQ(rows[0].types_affected, 275U);
  EXPECT_EQ(*rows[0].latency_s, 30.0);
  EXPECT_EQ(rows[0].types_detected, 2U);
  EXPECT_FALSE(rows[1].latency_s);
  // The file events_csv writes reads back as it was.
  Scripted s;
  std::vector<FpfnRow> fpfn;
  config::ScenarioSpec scenario;
  scenario.events.push_back({10, "I", config::EventAction::appear, {}, {}, 0.1, true});
  const auto back = parse_events(events_csv(scenario, s.latencies(true, 5, &fpfn)), "e.csv");
  ASSERT_EQ(back.size(), 1U);
  EXPECT_EQ(*back[0].latency_s, 5.0);
  try {
    parse_events(
        "event,t_s,action,object,types_affected,latency_s,types_detected\n"
        "1,300.000,appear,I,275,30.000,2\n",
        "events.csv");
    FAIL() << "an event numbered out of order was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "events.csv:2: event: expected 0");
  }
}

}  // namespace
}  // namespace dcabot::analysis
