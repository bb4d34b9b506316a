// The robots: list and the patrol section: each entry's overrides apply to
// its robot alone, config.yaml keeps the list, a one-robot file is written as
// before, and every bad entry is named at its file:line:column.
#include <gtest/gtest.h>

#include "dcabot/config/fleet.hpp"
#include "dcabot/config/load.hpp"

namespace dcabot::config {
namespace {

const std::filesystem::path kRoot = DCABOT_SOURCE_DIR;

constexpr const char* kTwo =
    "patrol: {sharing: mcav}\n"
    "robots:\n"
    "  - {name: scout, start: {x_m: 0.6, y_m: 0.6, heading_deg: 45}}\n"
    "  - name: guard\n"
    "    start: {x_m: 2.4, y_m: 2.4, heading_deg: 225}\n"
    "    robot: {localisation: {method: mcl}}\n"
    "    sensors: {noise: false}\n";

std::string rejection(const std::string& yaml) {
  try {
    parse_config(yaml, "exp.yaml", kRoot);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Fleet, OneRobotWritesNoPatrolAndNoRobots) {
  const std::string yaml = to_yaml(parse_config("", "exp.yaml", kRoot));
  EXPECT_EQ(yaml.find("patrol"), std::string::npos);
  EXPECT_EQ(yaml.find("robots"), std::string::npos);
  EXPECT_TRUE(fleet_robots(parse_config("", "exp.yaml", kRoot)).empty());
}

TEST(Fleet, AnEntrysOverridesApplyToItsRobotAlone) {
  const Config c = parse_config(kTwo, "exp.yaml", kRoot);
  const std::vector<FleetRobot> robots = fleet_robots(c);
  ASSERT_EQ(robots.size(), 2U);
  EXPECT_EQ(robots[0].name, "scout");
  EXPECT_EQ(robots[0].robot.localisation.method, LocalisationMethod::dead_reckoning);
  EXPECT_TRUE(robots[0].sensors.noise);
  EXPECT_EQ(robots[1].robot.localisation.method, LocalisationMethod::mcl);
  EXPECT_FALSE(robots[1].sensors.noise);
  const Config guard = robot_config(c, robots[1]);
  EXPECT_EQ(guard.scenario.start.x_m, 2.4);
  EXPECT_EQ(guard.scenario.start.heading_deg, 225);
  EXPECT_EQ(guard.robot.localisation.method, LocalisationMethod::mcl);
  EXPECT_TRUE(guard.robots.empty());
  EXPECT_EQ(guard.patrol.sharing, Sharing::mcav);
}

TEST(Fleet, ConfigYamlKeepsTheListAndReadsBackTheSame) {
  const Config c = parse_config(kTwo, "exp.yaml", kRoot);
  const std::string yaml = to_yaml(c);
  EXPECT_NE(yaml.find("robots:\n  - {name: scout, start: {x_m: 0.6"), std::string::npos) << yaml;
  const Config again = parse_config(yaml, "config.yaml", kRoot);
  ASSERT_EQ(again.robots.size(), 2U);
  EXPECT_EQ(again.robots[1].robot.localisation.method, LocalisationMethod::mcl);
  EXPECT_EQ(to_yaml(again), yaml);
}

TEST(Fleet, PatrolRobotsTakesTheFirstEntries) {
  const Config c =
      parse_config(std::string(kTwo) + "experiment: {name: x}\n" + "sweep: {pairing: auto}\n",
                   "exp.yaml", kRoot, {"patrol.robots=1"});
  ASSERT_EQ(fleet_robots(c).size(), 1U);
  EXPECT_EQ(fleet_robots(c)[0].name, "scout");
  EXPECT_EQ(rejection(std::string(kTwo) + "\n"),
            "accepted");  // the text itself is fine
  EXPECT_NE(rejection("patrol: {robots: 3}\n" + std::string(kTwo).substr(24))
                .find("patrol.robots: 3 robots asked for, the robots: list has 2"),
            std::string::npos);
}

TEST(Fleet, BadEntriesAreNamedWhereTheyAreWritten) {
  EXPECT_EQ(rejection("robots:\n  - {name: a, start: {x_m: 0.6, y_m: 0.6}, colour: red}\n"),
            "exp.yaml:2:44: robots[0].colour: unknown key");
  EXPECT_EQ(
      rejection("robots:\n  - {name: a, start: {x_m: 0.6, y_m: 0.6},\n"
                "     robot: {localisation: {method: gps}}}\n"),
      "exp.yaml:3:37: robots[0].robot.localisation.method: expected one of dead_reckoning, mcl, "
      "got gps");
  EXPECT_EQ(rejection("robots:\n  - {name: a, start: {x_m: 0.6, y_m: 0.6}}\n"
                      "  - {name: a, start: {x_m: 2.0, y_m: 2.0}}\n"),
            "exp.yaml:3:12: robots[1].name: 'a' names two robots");
  EXPECT_EQ(rejection("robots:\n  - {name: a, start: {x_m: 0.6, y_m: 0.6}}\n"
                      "  - {name: b, start: {x_m: 0.8, y_m: 0.6}}\n"),
            "exp.yaml:3:22: robots[1].start: 0.200 m from a's start: two robots need 0.500 m "
            "to turn");
  EXPECT_NE(rejection("robots:\n  - {name: a, start: {x_m: 0.05, y_m: 0.6}}\n")
                .find("exp.yaml:2:22: robots[0].start: start pose (0.05, 0.6) puts the robot"),
            std::string::npos);
  EXPECT_EQ(rejection("robots: []\n"),
            "exp.yaml:1:9: robots: expected a list of robots ({name, start, ...}), got a list");
}

}  // namespace
}  // namespace dcabot::config
