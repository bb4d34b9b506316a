// The standard-library archives (common/schema_validate.hpp, schema_replay.hpp,
// schema_keys.hpp) on a small struct whose every answer is written out by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dcabot/common/schema_keys.hpp"
#include "dcabot/common/schema_replay.hpp"

namespace toy {

using dcabot::schema::Replay;

struct Inner {
  double length_m{1};
  int count{2};
};

template <class A>
void visit(A& a, Inner& s) {
  a(s.length_m, "length_m", {.unit = "m", .range = {0, 10}});
  a(s.count, "count", {.range = {1, 5}, .replay = Replay::stream});
}

struct Outer {
  Inner inner{};
  std::vector<double> values{1, 2};
  std::string name{"x"};
  double added{7};
  double grouped{0.5};
  std::vector<Inner> items{};
  int layout{4};
};

template <class A>
void visit(A& a, Outer& s) {
  a(s.inner, "inner", {.replay = Replay::sensors});
  a(s.values, "values", {.range = {0, 100}, .size = {1, 3}});
  a(s.name, "name", {.size = {1, 8}});
  a(s.added, "added", {.range = {0, 10}, .since = 2});
  a.group("group", {}, [&](auto& g) { g(s.grouped, "fraction", {.range = {0, 1, false, true}}); });
  a(s.items, "items", {.size = {0, 4}});
  a(s.layout, "layout", {.replay = Replay::sweep});
  a.check(s.values.size() < 3 || s.values[2] > s.values[1], "values[2]", "must increase");
}

// Every kind of call but a plain field, for the archive base's forwarding.
enum class Colour { red, blue };
inline constexpr dcabot::schema::Choice<Colour> kColours[] = {{"red", Colour::red},
                                                              {"blue", Colour::blue}};
inline constexpr int kSizes[] = {1, 2, 4};

struct Calls {
  Colour colour{Colour::blue};
  int size{2};
  std::string file{"f.yaml"};
  Inner section{};
  std::string section_file{"s.yaml"};
  double grouped{0.25};
};

template <class A>
void visit(A& a, Calls& s) {
  a.choice(s.colour, "colour", kColours, {});
  a.one_of(s.size, "size", kSizes, {});
  a.path(s.file, "file", {});
  a.file_or_section(s.section, s.section_file, "section", {});
  a.group("group", {}, [&](auto& g) { g(s.grouped, "fraction", {}); });
  a.check(false, "never", "only validating archives look");
  a.check_with([]() -> std::optional<dcabot::schema::Problem> { return {{"x", "y"}}; });
}

}  // namespace toy

namespace dcabot::schema {
namespace {

using ::testing::ElementsAre;

/// An archive with nothing but operator(): the base gives it the rest.
struct Seen : ArchiveBase<Seen> {
  std::vector<std::string> keys;
  template <class T>
  void operator()(T&, const char* key, const Field&) {
    keys.push_back(std::string(key) + (Section<T> ? " (section)" : ""));
  }
};

// choice, one_of and path reach operator() as fields, file_or_section as its
// section, a group's fields as the struct's own; the rules are ignored.
TEST(SchemaArchiveBase, ForwardsEveryCallToTheFieldOperator) {
  toy::Calls calls;
  Seen seen;
  visit(seen, calls);
  EXPECT_THAT(seen.keys, ElementsAre("colour", "size", "file", "section (section)", "fraction"));
}

std::string rejection(const toy::Outer& o) {
  try {
    validate(o, "outer");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SchemaValidate, RangesSizesAndRulesAreChecked) {
  toy::Outer o;
  EXPECT_EQ(rejection(o), "accepted");
  o.inner.length_m = 11;
  EXPECT_EQ(rejection(o), "outer.inner.length_m: expected a number in 0..10 m, got 11");
  o.inner.length_m = std::nan("");
  EXPECT_EQ(rejection(o), "outer.inner.length_m: expected a number in 0..10 m, got nan");
  o = {};
  o.inner.count = 0;
  EXPECT_EQ(rejection(o), "outer.inner.count: expected an integer in 1..5, got 0");
  o = {};
  o.values = {1, 2, 3, 4};
  EXPECT_EQ(rejection(o), "outer.values: expected 1..3 items, got 4");
  o.values = {1, 200};
  EXPECT_EQ(rejection(o), "outer.values[1]: expected a number in 0..100, got 200");
  o.values = {1, 5, 2};
  EXPECT_EQ(rejection(o), "outer.values[2]: must increase");
  o = {};
  o.grouped = 1;
  EXPECT_EQ(rejection(o), "outer.group.fraction: expected a number in 0..1 (1 excluded), got 1");
  o = {};
  o.name = "";
  EXPECT_EQ(rejection(o), "outer.name: expected 1..8 characters, got 0");
  o = {};
  o.items = {toy::Inner{}, toy::Inner{20, 2}};
  EXPECT_EQ(rejection(o), "outer.items[1].length_m: expected a number in 0..10 m, got 20");
}

TEST(SchemaReplay, StreamResetsStreamKeysSensorsAlsoSensorKeys) {
  toy::Outer o;
  o.inner = {3, 4};
  o.values = {9};
  o.layout = 8;
  toy::Outer stream = o;
  reset_for_replay(stream, Replay::stream);
  EXPECT_EQ(stream.inner.length_m, 3);  // sensors level: a stream replay may not vary it
  EXPECT_EQ(stream.inner.count, 2);     // stream level: back to its default
  EXPECT_EQ(stream.layout, 0);          // sweep level: no run's property, cleared
  EXPECT_EQ(stream.values, std::vector<double>{9});
  toy::Outer sensors = o;
  reset_for_replay(sensors, Replay::sensors);
  EXPECT_EQ(sensors.inner.length_m, 1);
  EXPECT_EQ(sensors.inner.count, 2);
  toy::Outer world = o;
  reset_for_replay(world, Replay::world);
  EXPECT_EQ(world.inner.count, 4);
  EXPECT_EQ(world.layout, 8);
}

TEST(SchemaReplay, NewKeysAtTheirDefaultAreLeftOut) {
  toy::Outer o;
  EXPECT_THAT(new_keys_at_default(o), ElementsAre("added"));
  o.added = 8;
  EXPECT_TRUE(new_keys_at_default(o).empty());
}

TEST(SchemaKeys, EveryKeyDepthFirst) {
  std::vector<std::string> paths;
  for (const auto& k : keys_of<toy::Outer>()) paths.push_back(k.path);
  EXPECT_THAT(paths, ElementsAre("inner", "inner.length_m", "inner.count", "values", "name",
                                 "added", "group", "group.fraction", "items", "layout"));
  const auto keys = keys_of<toy::Outer>();
  EXPECT_EQ(keys[2].level, Replay::stream);
  EXPECT_EQ(keys[1].level, Replay::sensors);  // inherited from its section
  EXPECT_EQ(keys[1].kind, Kind::number);
  EXPECT_EQ(keys[2].kind, Kind::integer);
  EXPECT_EQ(keys[3].kind, Kind::numbers);
  EXPECT_EQ(keys[8].kind, Kind::list);
}

TEST(SchemaText, RangesAreWrittenAsDeclared) {
  EXPECT_EQ(range_text({0.1, 2}, "m"), "0.1..2 m");
  EXPECT_EQ(range_text({0, 1, false, true}), "0..1 (1 excluded)");
  EXPECT_EQ(range_text({0, 1e9, true}), "0..1e9 (0 excluded)");
  EXPECT_EQ(range_text({1, 100000}), "1..100000");
  EXPECT_EQ(number_text(1e308), "1e308");
  EXPECT_EQ(number_text(1e-5), "1e-5");
  EXPECT_EQ(number_text(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(number_text(0.25), "0.25");
  EXPECT_EQ(range_text({0}), "at least 0");
  EXPECT_EQ(range_text({}), "any");
  EXPECT_EQ(expected("a number", {.unit = "s", .range = {0.01, 86400}}),
            "a number in 0.01..86400 s");
}

TEST(SchemaText, NearMissesAreSuggested) {
  EXPECT_EQ(edit_distance("cels", "cells"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(nearest("cels", {"variant", "cells", "weights"}), "cells");
  EXPECT_EQ(nearest("colour", {"variant", "cells"}), "");
}

}  // namespace
}  // namespace dcabot::schema
