#include "dcabot/analysis/fpfn.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <set>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::analysis {
namespace {

const std::uint64_t kA = robot::encode_antigen({1, 1, 0});    // theoretically anomalous
const std::uint64_t kB = robot::encode_antigen({1, 1, 1});    // normal
const std::uint64_t kC = robot::encode_antigen({1, 1, 2});    // normal
const std::uint64_t kD = robot::encode_antigen({50, 50, 0});  // not in the table: normal

TheoreticalModel small_theory() {
  TheoreticalModel t;
  t.entries = {{kA, 1, 1, 0, 1.0, 1, 100}, {kB, 1, 1, 1, 0.0, 0, 100}, {kC, 1, 1, 2, 0.2, 0, 100}};
  return t;
}

std::vector<PresentationRecord> small_stream() {
  auto p = [](double t, std::uint64_t a, int ctx) { return PresentationRecord{t, 0, a, ctx, kB}; };
  return {p(0.5, kA, 1),                                 // A 1/1: TP
          p(1.2, kB, 0),                                 // B 0/1: TN
          p(1.5, kB, 1), p(1.5, kB, 1),                  // B 2/3: FP
          p(2.0, kD, 1),                                 // D 1/1: FP (at t = 2 exactly)
          p(2.5, kA, 0), p(2.5, kA, 0),                  // A 1/3: FN
          p(2.5, kB, 0), p(2.5, kB, 0),                  // B 2/5: TN
          p(3.5, kC, 1), p(3.5, kC, 1), p(3.5, kC, 1),   // C 3/5 = 0.6: not above, TN
          p(3.5, kC, 0), p(3.5, kC, 0), p(4.5, kA, 1)};  // after the end: ignored
}

// Hand-computed: at t = 1 only A (TP); t = 2 A TP, B FP, D FP; t = 3 A FN, B TN,
// D FP; t = 4 as t = 3 plus C TN.
TEST(AnalysisFpfn, HandMadeStream) {
  const auto theory = small_theory();
  const auto rows = compute_fpfn(small_stream(), AntigenSource::robot, theory, 0.6, 1.0, 4.0);
  EXPECT_EQ(fpfn_csv(rows),
            "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations\n"
            "1.000,,0.000000,1,0,0,0,1,1\n"
            "2.000,1.000000,0.000000,1,2,0,0,3,5\n"
            "3.000,0.500000,1.000000,0,1,1,1,3,9\n"
            "4.000,0.333333,1.000000,0,1,2,1,4,14\n");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_FALSE(rows[0].fp_rate.has_value());
  EXPECT_DOUBLE_EQ(*rows[3].fp_rate, 1.0 / 3.0);
}

TEST(AnalysisFpfn, TruePoseVariantUsesTrueAntigen) {
  // Every copy's true antigen is B (normal): one type, TN or FP only, FN rate undefined.
  const auto rows =
      compute_fpfn(small_stream(), AntigenSource::true_pose, small_theory(), 0.6, 1.0, 2.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].fp, 1u);  // B 1/1 at t = 1
  EXPECT_FALSE(rows[0].fn_rate.has_value());
  EXPECT_EQ(rows[1].types_seen, 1u);
  EXPECT_EQ(rows[1].fp + rows[1].tn, 1u);
  EXPECT_DOUBLE_EQ(*rows[1].fp_rate, 1.0);  // B 4/5 by t = 2
}

TEST(AnalysisFpfn, NothingPresentedGivesEmptyRates) {
  const auto rows = compute_fpfn(std::vector<PresentationRecord>{}, AntigenSource::robot,
                                 small_theory(), 0.6, 0.5, 1.0);
  EXPECT_EQ(fpfn_csv(rows),
            "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations\n"
            "0.500,,,0,0,0,0,0,0\n1.000,,,0,0,0,0,0,0\n");
}

// The incremental tracker against a from-scratch recount with the DCA's own MCAV table.
TEST(AnalysisFpfn, IncrementalMatchesRecountOnRandomStream) {
  TheoreticalModel theory;
  for (int s = 0; s < 12; ++s) {
    theory.entries.push_back({robot::encode_antigen({0, 0, s}), 0, 0, s, 0, s % 3 == 0 ? 1 : 0, 1});
  }
  Rng rng(7);
  std::vector<PresentationRecord> stream;
  for (int i = 0; i < 3000; ++i) {
    // segments 12..14 are not in the table
    const std::uint64_t type = robot::encode_antigen({0, 0, static_cast<int>(rng.below(15))});
    stream.push_back({i * 0.01, 0, type, rng.uniform01() < 0.55 ? 1 : 0, type});
  }
  const auto rows = compute_fpfn(stream, AntigenSource::robot, theory, 0.6, 1.0, 30.0);
  ASSERT_EQ(rows.size(), 30u);
  for (const auto& row : rows) {
    dca::McavTable table;
    for (const auto& p : stream) {
      if (p.t_s <= row.t_s + 1e-9) table.add(p.antigen, p.context);
    }
    std::uint64_t tp = 0, fp = 0, tn = 0, fn = 0;
    for (const auto& [type, entry] : table.entries()) {
      const TheoreticalEntry* e = theory.find(type);
      const bool actual = e != nullptr && e->anomalous == 1;
      const bool predicted = table.anomalous(type, 0.6);
      (actual ? (predicted ? tp : fn) : (predicted ? fp : tn)) += 1;
    }
    EXPECT_EQ(row.tp, tp) << row.t_s;
    EXPECT_EQ(row.fp, fp) << row.t_s;
    EXPECT_EQ(row.tn, tn) << row.t_s;
    EXPECT_EQ(row.fn, fn) << row.t_s;
    EXPECT_EQ(row.types_seen, table.entries().size());
  }
}

TEST(AnalysisFpfn, CsvReadsBackAndRejectsBadRows) {
  const auto rows =
      compute_fpfn(small_stream(), AntigenSource::robot, small_theory(), 0.6, 1.0, 4.0);
  const std::string csv = fpfn_csv(rows);
  EXPECT_EQ(fpfn_csv(parse_fpfn(csv, "fpfn.csv")), csv);
  const std::string header(kFpfnHeader);
  EXPECT_THROW(parse_fpfn(header + "\n1.000,0.5,,1,0,0\n", "f.csv"), InputError);
  EXPECT_THROW(parse_fpfn(header + "\n2.000,,,0,0,0,0,0,0\n1.000,,,0,0,0,0,0,0\n", "f.csv"),
               InputError);
  EXPECT_THROW(parse_fpfn("t_s,fp\n", "f.csv"), InputError);
}

TEST(AnalysisFpfn, ScorerEmitsEachRowAsSoonAsItIsKnown) {
  // Hand-computed with small_stream(): the row of t = 1 is due when the
  // presentation at 1.2 arrives (not before), t = 2 and 3 when 3.5 arrives.
  const TheoreticalModel theory = small_theory();
  std::vector<double> emitted;
  FpfnScorer scorer(theory, 0.6, 1.0, 4.0, [&](const FpfnRow& r) { emitted.push_back(r.t_s); });
  scorer.add(0.5, kA, 1);
  EXPECT_TRUE(emitted.empty());
  scorer.add(1.0, kB, 0);  // on the report time: still counts for t = 1
  EXPECT_TRUE(emitted.empty());
  scorer.add(1.2, kB, 0);
  EXPECT_EQ(emitted, (std::vector<double>{1.0}));
  scorer.add(3.5, kC, 1);
  EXPECT_EQ(emitted, (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_THROW(scorer.add(3.4, kC, 1), std::invalid_argument);
  scorer.finish();
  EXPECT_EQ(emitted, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
  EXPECT_THROW(FpfnScorer(theory, 0.6, 0.0, 4.0, [](const FpfnRow&) {}), std::invalid_argument);
}

TEST(AnalysisFpfn, FinishStopsAtTheEndGiven) {
  // A run cut short at 2.5 s: its rows are those of t = 1 and 2 only (a replay --partial).
  const TheoreticalModel theory = small_theory();
  std::vector<FpfnRow> rows;
  FpfnScorer scorer(theory, 0.6, 1.0, 4.0, [&](const FpfnRow& r) { rows.push_back(r); });
  for (const auto& p : small_stream())
    if (p.t_s <= 2.5) scorer.add(p.t_s, p.antigen, p.context);
  scorer.finish(2.5);
  const auto whole = compute_fpfn(small_stream(), AntigenSource::robot, theory, 0.6, 1.0, 4.0);
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(fpfn_csv(rows), fpfn_csv(std::span(whole).first(2)));
  scorer.finish();  // then the rest up to the duration, as if nothing more came
  EXPECT_EQ(rows.size(), 4U);
  EXPECT_EQ(rows[3].presentations, 9U);
}

TEST(AnalysisFpfn, TheScorersMcavTableIsTheDcasTable) {
  // The table the score classifies by is dca::McavTable, with every presentation added.
  const TheoreticalModel theory = small_theory();
  FpfnScorer scorer(theory, 0.6, 1.0, 4.0, [](const FpfnRow&) {});
  dca::McavTable expected;
  for (const auto& p : small_stream()) {
    scorer.add(p.t_s, p.antigen, p.context);
    expected.add(p.antigen, p.context);
  }
  ASSERT_EQ(scorer.mcav().entries().size(), 4U);
  for (const auto& [antigen, entry] : expected.entries()) {
    EXPECT_EQ(scorer.mcav().find(antigen)->presentations, entry.presentations);
    EXPECT_EQ(scorer.mcav().find(antigen)->mature, entry.mature);
  }
  EXPECT_EQ(scorer.mcav().find(kA)->mcav(), 2.0 / 4.0);  // 0.5 (1), 2.5 (0, 0), 4.5 (1)
}

TEST(ReportClock, KTimesThePeriodWithPresentationsOnATimeCountingForIt) {
  ReportClock clock(0.5);
  EXPECT_EQ(clock.next_s(), 0.5);
  EXPECT_FALSE(clock.passed(0.5));          // a presentation at the report time counts for it
  EXPECT_FALSE(clock.passed(0.5 + 1e-10));  // within rounding
  EXPECT_TRUE(clock.passed(0.5 + 1e-6));
  clock.advance();
  EXPECT_EQ(clock.next_s(), 1.0);
  EXPECT_EQ(clock.next_index(), 2);
  EXPECT_EQ(clock.reports_until(600.0), 1200);
  EXPECT_EQ(clock.reports_until(0.49), 0);
  EXPECT_EQ(ReportClock(0.1).reports_until(0.3), 3);  // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_THROW(ReportClock(0.0), std::invalid_argument);
  EXPECT_THROW(ReportClock(-1.0), std::invalid_argument);
}

TEST(AnalysisFpfn, UndefinedRateHasOneText) {
  EXPECT_EQ(rate_text(std::nullopt, 3), "undefined");
  EXPECT_EQ(rate_text(0.15625, 3), "0.156");
  EXPECT_EQ(rate_text(0.0, 6), "0.000000");
}

}  // namespace
}  // namespace dcabot::analysis
