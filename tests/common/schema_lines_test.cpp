// The flat `key: value` archives (schema_lines.hpp) against hand-written
// text: the order and spelling of every key, exact numbers, keys written only
// when set, and each refusal naming the file, the kind of file and the key.
#include "dcabot/common/schema_lines.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace dcabot::schema {
namespace {

struct Inner {
  int count{0};
  std::uint64_t seed{0};
};

template <class A>
void visit(A& a, Inner& s) {
  a(s.count, "count", {.range = {0, 10}});
  a(s.seed, "seed", {});
}

struct Sample {
  std::string name;
  double period_s{0.1};
  Inner inner;
  bool flag{false};
  std::uint64_t extra{0};
};

template <class A>
void visit(A& a, Sample& s) {
  a(s.name, "name", {});
  a(s.period_s, "period_s", {.unit = "s", .range = {0, kUnbounded, true}});
  a(s.inner, "inner", {});
  a(s.flag, "flag", {.if_set = true});
  a(s.extra, "extra", {.omit = !s.flag});  // there only with flag: true
  a.check(s.period_s < 100, "period_s", "must be below 100");
}

std::string written(Sample s) {
  LineWriter out;
  visit(out, s);
  return out.text;
}

Sample read(const std::string& text) {
  Sample s;
  const LineFields lines(text, "x.bin", "test header");
  LineReader in(lines);
  visit(in, s);
  return s;
}

std::string refusal(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SchemaLines, WritesEveryKeyInVisitOrderAndNestedKeysFlat) {
  Sample s{.name = "pen", .period_s = 0.1, .inner = {3, 18446744073709551615ULL}, .extra = 7};
  EXPECT_EQ(written(s), "name: pen\nperiod_s: 0.1\ncount: 3\nseed: 18446744073709551615\n");
  s.flag = true;
  EXPECT_EQ(written(s),
            "name: pen\nperiod_s: 0.1\ncount: 3\nseed: 18446744073709551615\nflag: true\n"
            "extra: 7\n");
}

TEST(SchemaLines, ReadsBackWhatItWroteExactly) {
  const Sample s{
      .name = "", .period_s = 0.30000000000000004, .inner = {10, 42}, .flag = true, .extra = 9};
  const Sample back = read(written(s));
  EXPECT_EQ(back.name, "");
  EXPECT_EQ(back.period_s, 0.30000000000000004);  // the shortest exact text, not rounded
  EXPECT_EQ(back.inner.count, 10);
  EXPECT_EQ(back.inner.seed, 42U);
  EXPECT_TRUE(back.flag);
  EXPECT_EQ(back.extra, 9U);
  const Sample plain = read("name: a\nperiod_s: 1\ncount: 0\nseed: 0\n");
  EXPECT_FALSE(plain.flag);  // absent if_set keys read as their defaults
  EXPECT_EQ(plain.extra, 0U);
}

TEST(SchemaLines, EachRefusalNamesTheFileAndTheKey) {
  const std::string ok = "name: a\nperiod_s: 1\ncount: 2\nseed: 5\n";
  EXPECT_EQ(refusal("name: a\nperiod_s: 1\nseed: 5\n"),
            "x.bin: test header: header has no 'count'");
  EXPECT_EQ(refusal("name: a\nperiod_s: 0\ncount: 2\nseed: 5\n"),
            "x.bin: test header: period_s: expected a number above 0 s, got 0");
  EXPECT_EQ(refusal("name: a\nperiod_s: 1\ncount: 11\nseed: 5\n"),
            "x.bin: test header: count: expected an integer in 0..10, got 11");
  EXPECT_EQ(refusal("name: a\nperiod_s: 1\ncount: 2\nseed: -5\n"),
            "x.bin: test header: seed: not an integer: -5");
  EXPECT_EQ(refusal(ok + "flag: yes\n"),
            "x.bin: test header: flag: expected true or false, got yes");
  EXPECT_EQ(refusal(ok + "flag: true\n"), "x.bin: test header: header has no 'extra'");
  EXPECT_EQ(read(ok + "extra: 3\n").extra, 0U);  // not read without flag: true
  EXPECT_EQ(refusal("name: a\nperiod_s: 100\ncount: 2\nseed: 5\n"),
            "x.bin: test header: period_s: must be below 100");
  EXPECT_EQ(refusal(ok + "no colon here\n"),
            "x.bin: test header: header line without 'key: value'");
  EXPECT_EQ(refusal(ok), "(accepted)");
}

}  // namespace
}  // namespace dcabot::schema
