#include "dcabot/analysis/fpfn.hpp"

#include <gtest/gtest.h>

#include <set>

#include "dcabot/common/error.hpp"
#include "dcabot/common/rng.hpp"
#include "dcabot/dca/mcav.hpp"
#include "dcabot/robot_io/antigen.hpp"

namespace dcabot::analysis {
namespace {

const std::uint64_t kA = robot::encode_antigen({1, 1, 0});    // theoretically anomalous
const std::uint64_t kB = robot::encode_antigen({1, 1, 1});    // normal
const std::uint64_t kC = robot::encode_antigen({1, 1, 2});    // normal
const std::uint64_t kD = robot::encode_antigen({50, 50, 0});  // not in the table: normal

TruthTable small_truth() {
  TruthTable t;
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
  const auto truth = small_truth();
  const auto rows = compute_fpfn(small_stream(), AntigenSource::robot, truth, 0.6, 1.0, 4.0);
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
      compute_fpfn(small_stream(), AntigenSource::true_pose, small_truth(), 0.6, 1.0, 2.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].fp, 1u);  // B 1/1 at t = 1
  EXPECT_FALSE(rows[0].fn_rate.has_value());
  EXPECT_EQ(rows[1].types_seen, 1u);
  EXPECT_EQ(rows[1].fp + rows[1].tn, 1u);
  EXPECT_DOUBLE_EQ(*rows[1].fp_rate, 1.0);  // B 4/5 by t = 2
}

TEST(AnalysisFpfn, NothingPresentedGivesEmptyRates) {
  const auto rows = compute_fpfn(std::vector<PresentationRecord>{}, AntigenSource::robot,
                                 small_truth(), 0.6, 0.5, 1.0);
  EXPECT_EQ(fpfn_csv(rows),
            "t_s,fp_rate,fn_rate,tp,fp,tn,fn,types_seen,presentations\n"
            "0.500,,,0,0,0,0,0,0\n1.000,,,0,0,0,0,0,0\n");
}

// The incremental tracker against a from-scratch recount with the DCA's own MCAV table.
TEST(AnalysisFpfn, IncrementalMatchesRecountOnRandomStream) {
  TruthTable truth;
  for (int s = 0; s < 12; ++s) {
    truth.entries.push_back({robot::encode_antigen({0, 0, s}), 0, 0, s, 0, s % 3 == 0 ? 1 : 0, 1});
  }
  Rng rng(7);
  std::vector<PresentationRecord> stream;
  for (int i = 0; i < 3000; ++i) {
    // segments 12..14 are not in the table
    const std::uint64_t type = robot::encode_antigen({0, 0, static_cast<int>(rng.below(15))});
    stream.push_back({i * 0.01, 0, type, rng.uniform01() < 0.55 ? 1 : 0, type});
  }
  const auto rows = compute_fpfn(stream, AntigenSource::robot, truth, 0.6, 1.0, 30.0);
  ASSERT_EQ(rows.size(), 30u);
  for (const auto& row : rows) {
    dca::McavTable table;
    for (const auto& p : stream) {
      if (p.t_s <= row.t_s + 1e-9) table.add(p.antigen, p.context);
    }
    std::uint64_t tp = 0, fp = 0, tn = 0, fn = 0;
    for (const auto& [type, entry] : table.entries()) {
      const TruthEntry* e = truth.find(type);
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
      compute_fpfn(small_stream(), AntigenSource::robot, small_truth(), 0.6, 1.0, 4.0);
  const std::string csv = fpfn_csv(rows);
  EXPECT_EQ(fpfn_csv(parse_fpfn(csv, "fpfn.csv")), csv);
  const std::string header(kFpfnHeader);
  EXPECT_THROW(parse_fpfn(header + "\n1.000,0.5,,1,0,0\n", "f.csv"), InputError);
  EXPECT_THROW(parse_fpfn(header + "\n2.000,,,0,0,0,0,0,0\n1.000,,,0,0,0,0,0,0\n", "f.csv"),
               InputError);
  EXPECT_THROW(parse_fpfn("t_s,fp\n", "f.csv"), InputError);
}

TEST(AnalysisFpfn, DcaPresentationsUseTheirAntigen) {
  std::vector<dca::Presentation> ps{{0.5, 0, kA, 1, 0}, {0.5, 1, kB, 1, 0}};  // context 0
  const auto rows = compute_fpfn(ps, small_truth(), 0.6, 1.0, 1.0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].fn, 1u);
  EXPECT_EQ(rows[0].tn, 1u);
}

}  // namespace
}  // namespace dcabot::analysis
