// dcabot calibrate: the statistic, and writing the factor into a YAML file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "dcabot/common/files.hpp"
#include "dcabot/config/load.hpp"
#include "dcabot/tools/calibrate.hpp"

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

}  // namespace
}  // namespace dcabot::experiment
