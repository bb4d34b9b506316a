// The mapping archives (schema_mapping.hpp) against hand-written text: flow
// sections, an absent optional section as `none  # note`, a flattened
// optional section, a name -> entry map, fixed decimals and hexadecimal; and
// each refusal at file:line:column with its key.
#include "dcabot/common/schema_mapping.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

namespace dcabot::schema {
namespace {

struct Point {
  int x{0};
  double y_m{0};
  bool operator==(const Point&) const = default;
};

template <class A>
void visit(A& a, Point& p) {
  a(p.x, "x", {.range = {0, 9}});
  a(p.y_m, "y_m", {.unit = "m", .decimals = 2});
}

struct Extra {
  std::string label;
  std::uint64_t hash{0};
  bool operator==(const Extra&) const = default;
};

template <class A>
void visit(A& a, Extra& e) {
  a(e.label, "label", {});
  a(e.hash, "hash", {.hex = true});
}

struct Doc {
  std::uint64_t count{0};
  std::optional<double> rate;
  Point at;
  std::optional<Point> goal;
  std::optional<Extra> extra;
  Entries<Point> points;
  bool operator==(const Doc&) const = default;
};

std::string no_dots(const std::string& name) {
  return name.find('.') == std::string::npos ? "" : "no dots";
}

template <class A>
void visit(A& a, Doc& d) {
  a(d.count, "count", {});
  a(d.rate, "rate", {.range = {0, 1}, .decimals = 3});
  a(d.at, "at", {.flow = true});
  a(d.goal, "goal", {.flow = true, .note = "not set"});
  a(d.extra, "extra", {.if_set = true});
  a.entries(d.points, "points", {}, no_dots);
  a.check(d.count >= d.points.size(), "count", "fewer than the points");
}

std::string written(Doc d) {
  MapWriter out;
  visit(out, d);
  return out.text;
}

Doc read(const std::string& text) {
  const MapText map(text, "d.txt");
  MapReader in(map);
  Doc d;
  in.read(d);
  return d;
}

std::string refusal(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

const std::string kText =
    "count: 2\nrate: undefined\nat: {x: 3, y_m: 0.50}\ngoal: none  # not set\n"
    "points:\n  a: {x: 1, y_m: -1.25}\n  b: {x: 9, y_m: 0.00}\n";

TEST(SchemaMapping, WritesFlowSectionsNoneAndEntriesInVisitOrder) {
  Doc d{2, std::nullopt, {3, 0.5}, std::nullopt, std::nullopt, {{"a", {1, -1.25}}, {"b", {9, 0}}}};
  EXPECT_EQ(written(d), kText);
  d.rate = 0.25;
  d.goal = Point{0, 2};
  d.extra = Extra{"e", 0xabc};
  EXPECT_EQ(written(d),
            "count: 2\nrate: 0.250\nat: {x: 3, y_m: 0.50}\ngoal: {x: 0, y_m: 2.00}\nlabel: e\n"
            "hash: 0000000000000abc\npoints:\n  a: {x: 1, y_m: -1.25}\n  b: {x: 9, y_m: 0.00}\n");
  EXPECT_EQ(read(written(d)), d);
}

TEST(SchemaMapping, ReadsHandWrittenTextInAnyOrderWithComments) {
  const Doc d = read(
      "# a comment\nat: {y_m: 0.5, x: 3}\npoints:\n  a: {x: 1, y_m: -1.25}\n"
      "count: 1\nrate: 0.125\ngoal: none\nhash: ff\nlabel: two words\n");
  EXPECT_EQ(d.count, 1U);
  EXPECT_EQ(d.rate, 0.125);
  EXPECT_EQ(d.at, (Point{3, 0.5}));
  EXPECT_FALSE(d.goal);
  ASSERT_TRUE(d.extra);
  EXPECT_EQ(*d.extra, (Extra{"two words", 255}));
  ASSERT_EQ(d.points.size(), 1U);
  EXPECT_EQ(d.points[0].first, "a");
}

TEST(SchemaMapping, RefusesNamingLineColumnAndKey) {
  EXPECT_EQ(refusal(kText), "(accepted)");
  EXPECT_EQ(refusal("count: 2\n"), "d.txt:2:1: rate: missing");
  EXPECT_EQ(refusal("count 2\n"), "d.txt:1:1: expected 'key: value', got 'count 2'");
  EXPECT_EQ(refusal("count: 2\ncount: 3\n"), "d.txt:2:1: count: given twice");
  EXPECT_EQ(refusal("colour: red\n" + kText), "d.txt:1:1: colour: unknown key");
  EXPECT_EQ(refusal("count: -2\n"), "d.txt:1:8: count: expected an integer, got '-2'");
  EXPECT_EQ(refusal("count: 2\nrate: 2\n"), "d.txt:2:7: rate: expected a number in 0..1, got 2");
  EXPECT_EQ(refusal("count: 2\nrate: 1\nat: {x: 3, z: 1}\n"), "d.txt:3:12: at.z: unknown key");
  EXPECT_EQ(refusal("count: 2\nrate: 1\nat: {x: 10, y_m: 0}\n"),
            "d.txt:3:9: at.x: expected an integer in 0..9, got 10");
  EXPECT_EQ(refusal("count: 2\nrate: 1\nat: {x: 1}\n"), "d.txt:3:5: at.y_m: missing");
  EXPECT_EQ(refusal("count: 2\nrate: 1\nat: 7\n"), "d.txt:3:5: at: expected {key: value, ...}");
  EXPECT_EQ(refusal("label: e\n" + kText), "d.txt:6:1: hash: missing (it has label)");
  EXPECT_EQ(refusal("hash: 0x1\nlabel: e\n" + kText),
            "d.txt:1:7: hash: expected a hexadecimal integer, got '0x1'");
  EXPECT_EQ(refusal("count: 2\n  a: {x: 1}\n"),
            "d.txt:2:1: an indented line, but no 'key:' line above it opens a mapping");
  EXPECT_EQ(refusal("count: 3\n" + kText.substr(9) + "  c.d: {x: 1, y_m: 0}\n"),
            "d.txt:8:3: points: 'c.d': no dots");
  EXPECT_EQ(refusal("count: 3\n" + kText.substr(9) + "  c: {x: 1, w: 0}\n"),
            "d.txt:8:13: points: c: w: unknown key");
  EXPECT_EQ(refusal("count: 1\n" + kText.substr(9)), "d.txt:1:8: count: fewer than the points");
}

}  // namespace
}  // namespace dcabot::schema
