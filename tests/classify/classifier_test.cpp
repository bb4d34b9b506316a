// The classifier interface: the DCA kinds behind it are the DCA, and the
// deciding kinds present every copy with their verdict.
#include "dcabot/classify/classifier.hpp"

#include <gtest/gtest.h>

#include "dcabot/classify/threshold.hpp"
#include "stream.hpp"

namespace dcabot::classify {
namespace {

TEST(DcaClassifier, PresentsExactlyWhatTheDcaPresents) {
  dca::Params params;
  params.cells = 20;
  params.migration_median = 15;
  auto classifier = make_dca(params, 42);
  dca::Dca direct(params, 42);
  std::vector<dca::Presentation> via, raw;
  for (const CycleInput& in : test::known_stream()) {
    classifier->cycle(in, via);
    const dca::AntigenInput antigen{in.antigen, in.copies, in.origin};
    direct.cycle(in.t_s, in.signals, &antigen, raw);
  }
  ASSERT_EQ(via.size(), raw.size());
  ASSERT_GT(via.size(), 0U);
  for (std::size_t i = 0; i < via.size(); ++i) {
    EXPECT_EQ(via[i].cell, raw[i].cell);
    EXPECT_EQ(via[i].antigen, raw[i].antigen);
    EXPECT_EQ(via[i].origin, raw[i].origin);
    EXPECT_EQ(via[i].context, raw[i].context);
  }
}

TEST(DcaClassifier, FindsTheShortPinkObjectOnTheKnownStream) {
  dca::Params params;
  params.cells = 50;
  params.migration_median = 30;
  for (const dca::Variant v : {dca::Variant::classic, dca::Variant::deterministic}) {
    params.variant = v;
    auto classifier = make_dca(params, 7);
    const auto m = test::mcavs(*classifier, test::known_stream());
    EXPECT_GT(m.at(1), 0.6) << "variant " << static_cast<int>(v);
    EXPECT_LE(m.at(2), 0.6);
    EXPECT_LE(m.at(3), 0.6);
  }
}

/// Says "anomalous" on every n-th cycle.
class EveryNth final : public Decider {
 public:
  explicit EveryNth(int n) : n_(n) {}
  bool anomalous(const dca::Signals&) override { return count_++ % n_ == 0; }

 private:
  int n_, count_{0};
};

TEST(DecidingClassifier, PresentsEachCycleCopiesWithItsVerdict) {
  auto c = make_deciding(std::make_unique<EveryNth>(2));
  std::vector<dca::Presentation> out;
  c->cycle({0.1, {}, 7, 3, 0}, out);  // anomalous: 3 copies
  c->cycle({0.2, {}, 7, 1, 1}, out);  // normal: 1 copy
  c->cycle({0.3, {}, 8, 0, 2}, out);  // anomalous, but no antigen: nothing presented
  c->cycle({0.4, {}, 8, 2, 3}, out);  // normal (the decider still counted cycle 3)
  ASSERT_EQ(out.size(), 6U);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[static_cast<std::size_t>(i)].context, 1);
  EXPECT_EQ(out[3].context, 0);
  EXPECT_EQ(out[3].origin, 1U);
  EXPECT_EQ(out[4].antigen, 8U);
  EXPECT_EQ(out[5].context, 0);
  for (const auto& p : out) EXPECT_EQ(p.cell, kNoCell);
  // The MCAV of type 7 is the copy-weighted fraction of its cycles said anomalous: 3 / 4.
  dca::McavTable table;
  for (const auto& p : out) table.add(p);
  EXPECT_DOUBLE_EQ(table.entries().at(7).mcav(), 0.75);
  EXPECT_DOUBLE_EQ(table.entries().at(8).mcav(), 0.0);
}

TEST(Threshold, AnomalousWhenPampAtLeastAndSafeBelow) {
  auto t = make_threshold({.pamp_min = 20, .safe_max = 30});
  EXPECT_TRUE(t->anomalous({20, 0, 29.9}));
  EXPECT_FALSE(t->anomalous({19.99, 100, 0}));
  EXPECT_FALSE(t->anomalous({100, 0, 30}));
  auto c = make_deciding(make_threshold({.pamp_min = 20, .safe_max = 20}));
  const auto m = test::mcavs(*c, test::known_stream());
  EXPECT_EQ(m.at(1), 1.0);
  EXPECT_EQ(m.at(2), 0.0);
  EXPECT_EQ(m.at(3), 0.0);
}

}  // namespace
}  // namespace dcabot::classify
