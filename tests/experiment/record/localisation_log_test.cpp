// localisation.csv and run.done's error figures, against hand computation.
#include "dcabot/record/localisation_log.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../folders.hpp"
#include "dcabot/common/files.hpp"

namespace dcabot::experiment {
namespace {

TEST(LocalisationLog, HeadingErrorWrapsIntoPlusMinus180) {
  EXPECT_DOUBLE_EQ(heading_error_deg(10, 350), 20);
  EXPECT_DOUBLE_EQ(heading_error_deg(350, 10), -20);
  EXPECT_DOUBLE_EQ(heading_error_deg(90, -270), 0);  // unwrapped truth
  EXPECT_DOUBLE_EQ(heading_error_deg(180, 0), 180);
  EXPECT_DOUBLE_EQ(heading_error_deg(0, 180), 180);  // -180 is written +180
}

TEST(LocalisationLog, RmseMaxAndFinalByHand) {
  PoseErrorSum sum;
  sum.add(0.03, 1.0);
  sum.add(0.04, -2.0);
  const PoseErrors e = sum.result();
  EXPECT_EQ(e.cycles, 2u);
  EXPECT_DOUBLE_EQ(e.position_rmse_m, std::sqrt((0.0009 + 0.0016) / 2));
  EXPECT_DOUBLE_EQ(e.position_max_m, 0.04);
  EXPECT_DOUBLE_EQ(e.heading_rmse_deg, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(e.final_position_m, 0.04);
  EXPECT_DOUBLE_EQ(e.final_heading_deg, -2.0);
  EXPECT_EQ(PoseErrorSum().result().cycles, 0u);
}

TEST(LocalisationLog, OneRowPerSecondOfTheBelievedAndTheDeadReckonedErrors) {
  const auto dir = testing::temp_dir("localisation_log", "rows");
  std::filesystem::create_directories(dir);
  LocalisationLog log(dir);
  for (int k = 1; k <= 25; ++k) {  // 10 Hz for 2.5 s; the estimate 3-4-5 off, dead reckoning 1 m
    robot::CycleRecord r;
    r.t_s = 0.1 * k;
    r.est_x_m = 1.3, r.est_y_m = 1.4, r.est_heading_deg = 359;
    r.x_m = 2.0, r.y_m = 1.0, r.heading_deg = 10;
    log.cycle({1.0, 1.0, 0.0}, r);
  }
  log.commit();
  EXPECT_EQ(read_file(dir / kLocalisationFile),
            std::string(kLocalisationHeader) +
                "\n1.000,0.50000,-1.000,0.50000,1.00000,10.000\n"
                "2.000,0.50000,-1.000,0.50000,1.00000,10.000\n");
  const LocalisationErrors e = log.errors();
  EXPECT_EQ(e.estimate.cycles, 25u);
  EXPECT_NEAR(e.estimate.position_rmse_m, 0.5, 1e-12);
  EXPECT_NEAR(e.dead_reckoning.heading_rmse_deg, 10, 1e-12);
  EXPECT_EQ(localisation_done_lines("mcl", e),
            "localisation_method: mcl\n"
            "localisation: {position_rmse_m: 0.50000, position_max_m: 0.50000, heading_rmse_deg: "
            "1.000, final_position_error_m: 0.50000, final_heading_error_deg: -1.000}\n"
            "dead_reckoning: {position_rmse_m: 1.00000, position_max_m: 1.00000, "
            "heading_rmse_deg: 10.000, final_position_error_m: 1.00000, final_heading_error_deg: "
            "10.000}\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dcabot::experiment
