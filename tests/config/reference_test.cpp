// The README's configuration reference is the schema's, as `dcabot config
// --reference` prints it: change a key in spec.hpp and this fails until the
// README is regenerated.
#include <gtest/gtest.h>

#include <string>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

constexpr const char* kBegin = "<!-- BEGIN dcabot config --reference -->\n";
constexpr const char* kEnd = "<!-- END dcabot config --reference -->\n";

TEST(Reference, TheReadmeTableIsTheGeneratedOne) {
  const std::string readme = read_file(std::string(DCABOT_SOURCE_DIR) + "/README.md");
  const auto begin = readme.find(kBegin);
  const auto end = readme.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << "README.md has no generated reference";
  ASSERT_NE(end, std::string::npos);
  const std::size_t from = begin + std::string(kBegin).size();
  EXPECT_EQ(readme.substr(from, end - from), reference_markdown())
      << "regenerate it: dcabot config --reference, between the markers in README.md";
}

// The keys a replay may vary, as messages and `dcabot replay --help` list them,
// come from the levels in the schema (robot_spec.hpp, spec.hpp), not a text.
TEST(Reference, ReplayableKeysFollowTheSchemasLevels) {
  EXPECT_EQ(
      keys_at_level(schema::Replay::stream),
      "robot.vision.pamp_scale, robot.antigen.*, dca.*, analysis.*, classifier.*, patrol.sharing, "
      "patrol.mcav_period_s, patrol.radio.*");
  EXPECT_EQ(keys_at_level(schema::Replay::sensors),
            "robot.vision.*, robot.signals.*, robot.localisation.*, robot.pamp.*");
}

TEST(Reference, EveryKeyHasARowWithItsRangeAndLevel) {
  const std::string table = reference_markdown();
  for (const auto& key : config_keys()) {
    if (key.kind == schema::Kind::section || key.path.rfind("scenario.", 0) == 0) continue;
    EXPECT_NE(table.find("| `" + key.path + "` |"), std::string::npos) << key.path;
  }
  for (const auto& key : scenario_keys()) {
    if (key.kind == schema::Kind::section && key.path != "pen" && key.path != "start") continue;
    EXPECT_NE(table.find("| `" + key.path + "` |"), std::string::npos) << key.path;
  }
  EXPECT_NE(
      table.find("| `robot.body.wheel_diameter_m` | number | `0.195` | 0.01..1 | m | world |"),
      std::string::npos);
  EXPECT_NE(
      table.find("| `dca.migration.spread` | number | `0.5` | 0..1 (1 excluded) |  | stream |"),
      std::string::npos);
  EXPECT_NE(table.find("| `cylinders[].x_m` | number | required | -100..100 | m | world |"),
            std::string::npos);
  // A required choice has no default to show.
  EXPECT_NE(table.find("| `events[].action` | name | required | `appear`, `disappear`,"),
            std::string::npos);
}

}  // namespace
}  // namespace dcabot::config
