// The shipped example stream through the library, against a small independent
// re-implementation of the deterministic mode (round robin, fixed thresholds)
// written straight from the text with the default weights spelt out.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "dcabot/common/rng.hpp"
#include "dcabot/dca/replay.hpp"

namespace dcabot::dca {
namespace {

const std::vector<double> kExampleThresholds{15, 18, 21, 25, 28, 32, 35, 38, 42, 45};

struct RefCell {
  double a{0}, b{0}, c{0};  // classic: csm, semi, mature; dDCA: csm, k, unused
  std::vector<AntigenType> held;
};

/// Returns "t_s cell antigen context" lines in presentation order.
std::vector<std::string> reference(const std::vector<StreamRow>& rows, bool ddca) {
  std::vector<RefCell> cells(kExampleThresholds.size());
  std::vector<std::string> out;
  std::size_t next = 0;
  for (const StreamRow& row : rows) {
    if (row.antigen) {
      for (int i = 0; i < row.copies; ++i)
        cells[next++ % cells.size()].held.push_back(*row.antigen);
    }
    const double p = row.signals.pamp, d = row.signals.danger, s = row.signals.safe;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      RefCell& cell = cells[i];
      if (ddca) {
        cell.a += p + d + s;
        cell.b += p + d - 2 * s;
      } else {
        cell.a += (2 * p + d + 2 * s) / 5;
        cell.b += s;
        cell.c += (2 * p + d - 3 * s) / 6;
      }
      if (cell.a > kExampleThresholds[i]) {
        const int context = ddca ? (cell.b > 0) : (cell.c > cell.b);
        for (AntigenType type : cell.held) {
          out.push_back(std::to_string(row.t_s) + " " + std::to_string(i) + " " +
                        std::to_string(type) + " " + std::to_string(context));
        }
        cell = RefCell{};
      }
    }
  }
  return out;
}

std::vector<std::string> lines(const std::vector<Presentation>& ps) {
  std::vector<std::string> out;
  for (const Presentation& p : ps) {
    out.push_back(std::to_string(p.t_s) + " " + std::to_string(p.cell) + " " +
                  std::to_string(p.antigen) + " " + std::to_string(p.context));
  }
  return out;
}

std::vector<StreamRow> example() {
  return read_stream(std::string(DCABOT_SOURCE_DIR) + "/dca/examples/stream.csv");
}

Params example_params(Variant variant) {
  Params p;  // as dca/examples/dca.yaml
  p.variant = variant;
  p.cells = static_cast<int>(kExampleThresholds.size());
  p.thresholds = kExampleThresholds;
  p.assignment = Assignment::round_robin;
  return p;
}

TEST(Replay, ExampleStreamMatchesIndependentClassic) {
  const auto rows = example();
  const ReplayResult result = replay(example_params(Variant::classic), 0, rows);
  const auto expected = reference(rows, false);
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(lines(result.presentations), expected);
  EXPECT_EQ(result.cycles, rows.size());
  std::uint64_t copies = 0;
  for (const StreamRow& row : rows) copies += row.antigen ? static_cast<unsigned>(row.copies) : 0;
  EXPECT_EQ(result.copies, copies);
  // The MCAV table agrees with counting the reference's lines.
  std::map<AntigenType, std::pair<std::uint64_t, std::uint64_t>> counts;
  for (const Presentation& p : result.presentations) {
    ++counts[p.antigen].first;
    counts[p.antigen].second += static_cast<std::uint64_t>(p.context);
  }
  ASSERT_EQ(result.mcav.entries().size(), counts.size());
  for (const auto& [type, entry] : result.mcav.entries()) {
    EXPECT_EQ(entry.presentations, counts[type].first);
    EXPECT_EQ(entry.mature, counts[type].second);
  }
}

TEST(Replay, ExampleStreamMatchesIndependentDdca) {
  const auto rows = example();
  const ReplayResult result = replay(example_params(Variant::deterministic), 0, rows);
  const auto expected = reference(rows, true);
  EXPECT_GT(expected.size(), 1000u);
  EXPECT_EQ(lines(result.presentations), expected);
}

// The stream's labels (make_stream.py): only the places by the short pink
// cylinder are anomalous; the tall one's high safe signal keeps its types normal.
TEST(Replay, ExampleStreamClassifiesTheShortCylinderPlaces) {
  const auto rows = example();
  const std::set<AntigenType> anomalous{746, 760, 883};
  Params defaults;  // random assignment, thresholds in 15..45
  for (const Params& p : {example_params(Variant::classic), defaults}) {
    const ReplayResult result = replay(p, derive_seed(2007, "dca"), rows);
    EXPECT_EQ(result.mcav.entries().size(), 14u);
    for (const auto& [type, entry] : result.mcav.entries()) {
      EXPECT_EQ(result.mcav.anomalous(type, 0.6), anomalous.count(type) == 1) << type;
    }
    EXPECT_EQ(result.mcav.entries().at(443).mcav(), 0.0) << "tall cylinder";
    EXPECT_EQ(result.mcav.entries().at(334).mcav(), 0.0) << "tall cylinder";
  }
}

TEST(Replay, EmptyStream) {
  const ReplayResult result = replay(Params{}, 1, {});
  EXPECT_EQ(result.cycles, 0u);
  EXPECT_TRUE(result.presentations.empty());
}

TEST(Replay, StreamedHandsOnEveryCyclesPresentationsAndKeepsNone) {
  const auto rows = example();
  const ReplayResult whole = replay(example_params(Variant::classic), 0, rows);
  std::vector<Presentation> streamed;
  std::size_t calls = 0;
  const ReplayResult r =
      replay(example_params(Variant::classic), 0, rows, [&](const std::vector<Presentation>& c) {
        ++calls;
        for (const Presentation& p : c) EXPECT_LE(p.t_s, rows.back().t_s);
        streamed.insert(streamed.end(), c.begin(), c.end());
      });
  EXPECT_EQ(calls, rows.size() + 1);  // one per row, one for the end
  EXPECT_TRUE(r.presentations.empty());
  EXPECT_EQ(r.presented, whole.presentations.size());
  EXPECT_EQ(r.presented, whole.presented);
  EXPECT_EQ(lines(streamed), lines(whole.presentations));
  EXPECT_EQ(mcav_csv(r.mcav), mcav_csv(whole.mcav));
  // The CSV lines are presentations_csv's, piece by piece.
  std::string csv(kPresentationsHeader);
  for (const Presentation& p : streamed) csv += presentation_line(p);
  EXPECT_EQ(csv, presentations_csv(whole.presentations));
}

}  // namespace
}  // namespace dcabot::dca
