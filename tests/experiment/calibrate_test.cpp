// dcabot calibrate: the statistic, and writing the factor into a YAML file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "dcabot/common/error.hpp"
#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/experiment/calibrate.hpp"

namespace dcabot::experiment {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = DCABOT_SOURCE_DIR;

fs::path temp_yaml(const std::string& text) {
  const fs::path file =
      fs::temp_directory_path() / ("dcabot_calibrate_" + std::to_string(::getpid()) + ".yaml");
  write_file_atomic(file, text);
  return file;
}

TEST(Calibrate, ScaleMapsThe95thPercentileToPamp100) {
  const config::Config c = config::load_config(kRoot / "experiments.yaml");
  const Calibration cal = calibrate(c, 3.0);
  EXPECT_EQ(cal.frames, 30);           // 10 Hz camera
  ASSERT_GT(cal.frames_with_pink, 0);  // the start pose faces cylinder A
  EXPECT_LE(cal.median_area_px, cal.p95_area_px);
  EXPECT_LE(cal.p95_area_px, cal.max_area_px);
  EXPECT_DOUBLE_EQ(cal.pamp_scale, 100.0 / cal.p95_area_px);
}

TEST(Calibrate, WritesTheFactorKeepingCommentsAndRejectsWhatItCannotEdit) {
  const fs::path file =
      temp_yaml("# mine\nscenario: " + (kRoot / "scenarios/oates2007.yaml").string() +
                "\nrobot:\n  vision:\n    pamp_scale: 0.5   # old\n");
  write_pamp_scale(file, 0.00123);
  EXPECT_EQ(read_file(file), "# mine\nscenario: " + (kRoot / "scenarios/oates2007.yaml").string() +
                                 "\nrobot:\n  vision:\n    pamp_scale: 0.00123   # old\n");
  EXPECT_DOUBLE_EQ(config::load_config(file).robot.vision.pamp_scale, 0.00123);

  const fs::path bare = temp_yaml("experiment: {seed: 1}\n");
  write_pamp_scale(bare, 0.25);
  EXPECT_DOUBLE_EQ(config::load_config(bare).robot.vision.pamp_scale, 0.25);

  const fs::path robot_only = temp_yaml("robot:\n  controller: {rate_hz: 10}\n");
  EXPECT_THROW(write_pamp_scale(robot_only, 0.25), InputError);
  fs::remove(file);
}

TEST(Calibrate, WritesTheFactorWhereTheLoaderReadItInFlowStyle) {
  // Issue 24: a flow-style file was "missing" pamp_scale, and a comment naming
  // the key was the line a text search would have edited.
  const std::string scenario = (kRoot / "scenarios/oates2007.yaml").string();
  const fs::path flow = temp_yaml("# pamp_scale: 9 was the old factor\nscenario: " + scenario +
                                  "\nrobot: {vision: {pamp_scale: 0.5, hue_bins: 30}}  # flow\n");
  write_pamp_scale(flow, 0.00123);
  EXPECT_EQ(read_file(flow),
            "# pamp_scale: 9 was the old factor\nscenario: " + scenario +
                "\nrobot: {vision: {pamp_scale: 0.00123, hue_bins: 30}}  # flow\n");
  const fs::path one_line =
      temp_yaml("{scenario: " + scenario + ", robot: {vision: {pamp_scale: 1e-3}}}\n");
  write_pamp_scale(one_line, 0.25);
  EXPECT_EQ(read_file(one_line),
            "{scenario: " + scenario + ", robot: {vision: {pamp_scale: 0.25}}}\n");
  // A quoted value is not a number to replace in place: exit 2, at its line and column.
  const fs::path quoted = temp_yaml("robot:\n  vision:\n    pamp_scale: \"0.5\"\n");
  try {
    write_pamp_scale(quoted, 0.25);
    FAIL() << "a quoted pamp_scale was edited";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:17: robot.vision.pamp_scale: the value there is not"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(quoted), "robot:\n  vision:\n    pamp_scale: \"0.5\"\n");  // untouched
  // One flow mapping without a robot section: a block appended would break it.
  const std::string flow_doc = "{scenario: " + scenario + "}\n";
  const fs::path no_robot = temp_yaml(flow_doc);
  EXPECT_THROW(write_pamp_scale(no_robot, 0.25), InputError);
  EXPECT_EQ(read_file(no_robot), flow_doc);
  fs::remove(quoted);
}

}  // namespace
}  // namespace dcabot::experiment
